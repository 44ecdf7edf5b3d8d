#include "report_reader.h"

#include <nlohmann/json.hpp>

#include "summary.h"

namespace shoal {

int read_report(std::istream& in, const std::string& where, std::ostream& out, std::ostream& err) {
  try {
    const auto r = nlohmann::json::parse(in);
    print_summary(out, r);
    return report_succeeded(r) ? 0 : 1;
  } catch (const std::exception& e) {
    err << "shoal report: " << where << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace shoal
