// libFuzzer target: the bytes are a run folder's report.json, read as
// `shoal report` reads it. The reader must print a summary or say what is
// wrong (exit code 2); a crash, an escaped exception, a leak or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "report_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out, err;
  const int rc = shoal::read_report(in, "fuzz/report.json", out, err);
  if (rc < 0 || rc > 2) __builtin_trap();
  if (rc == 2 && err.str().empty()) __builtin_trap();  // refused without a word
  return 0;
}
