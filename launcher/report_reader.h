#pragma once
#include <istream>
#include <ostream>
#include <string>

namespace shoal {

/// `shoal report`'s reading of a run's report.json, apart from the file so
/// that tests/fuzz can feed it any bytes. `where` names the text in errors.
/// Prints the summary table on `out`; returns 0 when the run succeeded, 1 when
/// it did not, 2 (with a message on `err`) when the text is not a report.
int read_report(std::istream& in, const std::string& where, std::ostream& out, std::ostream& err);

}  // namespace shoal
