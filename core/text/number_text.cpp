#include "text/number_text.h"

#include <cstdio>

namespace shoal::text {
namespace {

// printf's text for one double, however long ("%f" of 1e300 is 300 digits).
std::string printed(const char* format, int precision, double x) {
  char b[64];
  const int n = std::snprintf(b, sizeof b, format, precision, x);
  if (n < 0) return {};
  if (static_cast<std::size_t>(n) < sizeof b) return {b, static_cast<std::size_t>(n)};
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), format, precision, x);
  s.pop_back();
  return s;
}

}  // namespace

std::string fixed(double x, int decimals) {
  return printed("%.*f", decimals, x);
}

std::string general(double x, int digits) {
  return printed("%.*g", digits, x);
}

std::string round_trip(double x) {
  return printed("%.*g", 17, x);
}

}  // namespace shoal::text
