#pragma once
// A double as text, the few ways Shoal writes numbers: tables, messages and
// files that must read back the very value. Each is printf's format, so the
// text is the C library's and the same on every platform Shoal builds on.
#include <string>

namespace shoal::text {

/// x with `decimals` digits after the point ("%.*f"): 0.5 with 2 is "0.50".
std::string fixed(double x, int decimals);

/// x in at most `digits` significant digits, the shorter of fixed and
/// exponent notation, trailing zeros dropped ("%.*g"): 0.5 is "0.5", 1e-7 is
/// "1e-07". Six digits, printf's default, suit messages.
std::string general(double x, int digits = 6);

/// x in 17 significant digits ("%.17g"): parsing the text gives x back.
std::string round_trip(double x);

}  // namespace shoal::text
