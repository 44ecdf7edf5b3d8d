#pragma once
// Launches `shoal` as a user would and reads what it leaves in the run folder.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace shoal::test {

struct RunResult {
  int exit_code = -1;
  std::string output;     ///< stdout and stderr of the launcher
  std::string dir;        ///< the run folder
  nlohmann::json report;  ///< report.json, or null when absent
};

/// Runs `shoal <args>` with --domain set to this test's own domain (for `run`)
/// and --out to a fresh folder; returns exit code, output and the parsed report.
RunResult shoal_run(const std::vector<std::string>& args);
/// The run `shoal_run(args)` makes, made once for every test of one ctest
/// invocation that asks for the same args: ctest runs each test in a process of
/// its own, so tests that assert different things on one run of a scenario over
/// DDS would otherwise each make it. The first test to ask runs it while the
/// others wait; a run that does not exit 0 is not kept, so each test that
/// asks makes its own and fails on what it sees. Only for runs a test reads
/// and never changes.
RunResult shared_run(const std::vector<std::string>& args);
/// Runs `shoal <args>` as given (validate, bad flags ...).
RunResult shoal_cmd(const std::vector<std::string>& args);

/// A scenario file written to a fresh temporary folder; returns its path.
std::string write_temp_file(const std::string& name, const std::string& text);
std::string read_file(const std::string& path);
std::string source_path(const std::string& relative);

/// The report without what depends on the machine or the moment.
nlohmann::json deterministic_part(nlohmann::json report);
/// Empty when two reports' deterministic parts are equal; else the first
/// operations of the JSON patch from a to b (a whole report is too long for a
/// CI log to show where two differ).
std::string report_difference(const nlohmann::json& a, const nlohmann::json& b);
/// Empty when two run folders' recording.csv are byte-identical; else the
/// first line where they part.
std::string recording_difference(const std::string& dir_a, const std::string& dir_b);

/// Fast DDS's shared-memory port files of DDS domain `domain` (ports 7400 +
/// 250 * domain on): /dev/shm is the machine's, other tests' files come and go.
std::set<std::string> shm_files_of(int domain);

}  // namespace shoal::test
