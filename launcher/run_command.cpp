// `shoal run` (run_command.h): the scenario read and checked, the run folder
// made, then the run in-process or as DDS processes (run_processes.h).
#include "run_command.h"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "command_watchdog.h"
#include "faults.h"
#include "in_process.h"
#include "input_errors.h"
#include "participant.h"
#include "paths.h"
#include "priority_check.h"
#include "run_id.h"
#include "run_processes.h"
#include "run_secure.h"
#include "scenario/scenario_loader.h"
#include "summary.h"
#include "tracking_delay.h"
#include "wire_limits.h"
#include "world/recording.h"

namespace fs = std::filesystem;

namespace shoal {
namespace {

std::string run_folder(const RunOptions& o, const std::string& name) {
  if (!o.out.empty()) return o.out;
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  std::string base = "runs/" + name + "-" + stamp;
  std::string dir = base;
  for (int n = 2; fs::exists(dir); ++n) dir = base + "-" + std::to_string(n);
  return dir;
}

// The text with its top-level `key:` line set to `key: value` (appended when absent).
std::string with_top_level(const std::string& text, const std::string& key,
                           const std::string& value) {
  const std::regex line("^" + key + ":.*$", std::regex::multiline);
  if (std::regex_search(text, line)) return std::regex_replace(text, line, key + ": " + value);
  return text + (text.empty() || text.back() == '\n' ? "" : "\n") + key + ": " + value + "\n";
}

// The scenario text as run: with --strategy, --seed or --no-catch-up, the file's key replaced.
std::string scenario_text_for_run(std::string text, const RunOptions& o) {
  if (!o.strategy.empty()) text = with_top_level(text, "strategy", o.strategy);
  if (o.seed) text = with_top_level(text, "seed", std::to_string(*o.seed));
  if (o.no_catch_up) text = with_top_level(text, "catch_up", "false");
  return text;
}

// Adds the priority troop's deviation and delay and every troop's cost (from
// each troop's solo run) and rewrites report.json.
void finish_report(nlohmann::json& report, const Scenario& s, const std::string& dir) {
  add_solo_figures(report, s, read_text_file(dir + "/recording.csv"));
  std::ofstream(dir + "/report.json") << report.dump(2) << "\n";
}

// Prints the summary and gives the exit code for a finished run's report.
int conclude(const nlohmann::json& report, const std::string& dir, bool quiet, bool crashed) {
  if (!quiet) {
    std::cout << "\n";
    print_summary(std::cout, report);
    std::cout << "  report              " << dir << "/report.json\n";
  }
  return report_succeeded(report) && !crashed ? 0 : 1;
}

int run_in_process(const Scenario& s, const std::string& path, const std::string& dir,
                   bool with_coordinator, const std::vector<run::Loss>& losses, bool quiet) {
  if (!quiet)
    std::cout << "shoal run " << s.name << " in-process: " << s.robot_count() << " robots in "
              << s.troops.size() << " troop(s)"
              << (with_coordinator ? ", with the coordinator" : "") << ", no DDS\n  run folder "
              << dir << "\n";
  InProcessRun run(s, fnv1a64_hex(read_text_file(path)), with_coordinator, losses);
  try {
    run.run();
  } catch (const std::exception& e) {
    std::cerr << "shoal run --in-process: the run failed at tick " << run.world().tick() << ": "
              << e.what() << "\n";
    return 1;
  }
  nlohmann::json report = run.report();
  run.recorder().write(dir, run.world(), report);
  finish_report(report, s, dir);
  return conclude(report, dir, quiet, false);
}

// The scenario as run and what the options ask of it, all checked.
struct RunInput {
  Scenario s;
  std::string text;  ///< the scenario file's text with the options' overrides
  std::vector<Fault> faults;
  std::vector<run::Loss> losses;
  std::uint32_t domain = 0;
};

// Reads scenario file `given` and checks it and the options; throws what is wrong.
void read_input(const RunOptions& o, const std::string& given, RunInput& in) {
  if (!o.strategy.empty() && !parse_strategy(o.strategy))
    throw std::invalid_argument("--strategy " + o.strategy +
                                ": expected lorenz, none or keep-right");
  // The overrides first: a new seed draws other random troops, which the
  // checks below (--kill's robots) must see, and which may not fit at all.
  in.text = scenario_text_for_run(read_text_file(given), o);
  in.s = parse_scenario(in.text, given);
  if (in.text.size() > wire::kMaxScenarioText)
    throw std::invalid_argument(given + ": " + std::to_string(in.text.size()) +
                                " bytes; a scenario file must be at most " +
                                std::to_string(wire::kMaxScenarioText) + " bytes");
  const std::string why_not = o.no_coordinator ? " with --no-coordinator" : "";
  const bool coordinator_runs = wants_coordinator(in.s) && !o.no_coordinator;
  in.faults.reserve(o.kills.size() + o.stalls.size());
  for (const auto& k : o.kills)
    in.faults.push_back(parse_fault(k, false, in.s, coordinator_runs, why_not));
  for (const auto& k : o.stalls)
    in.faults.push_back(parse_fault(k, true, in.s, coordinator_runs, why_not));
  in.losses = run::parse_losses(o.losses, in.s);
  if (const auto e = watchdog_range_error(given, in.s.command_watchdog, o.loss_timeout_s);
      !e.empty())
    throw std::invalid_argument(e);
  run::parse_tracking_delays(o.tracking_delays, &in.s);
  in.domain = resolve_domain(o.domain, in.s.domain);
}

// The run folder made and the scenario as run written into it (its path), or
// nullopt after saying why not.
std::optional<std::string> prepare_folder(const std::string& dir, const std::string& text) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::cerr << "shoal run: --out " << dir << ": cannot use it as the run folder ("
              << (ec ? ec.message() : "not a directory") << "); expected a folder path\n";
    return std::nullopt;
  }
  // Every process reads the run folder's copy, so --strategy and --seed reach them all.
  const std::string path = dir + "/scenario.yaml";
  if (!(std::ofstream(path) << text)) {
    std::cerr << "shoal run: cannot write " << path << "; expected a writable run folder\n";
    return std::nullopt;
  }
  return path;
}

}  // namespace

int run_scenario(const RunOptions& o) {
  const std::string given = resolve_scenario(o.scenario.empty() ? default_scenario() : o.scenario);
  RunInput in;
  if (const auto rc = read_input_or_2("run", [&] { read_input(o, given, in); })) return *rc;
  const std::string dir = run_folder(o, in.s.name);
  const auto path = prepare_folder(dir, in.text);
  if (!path) return 2;
  const Scenario s = load_scenario_file(*path);
  // More than two troops (or `coordinator: on`): a coordinator arbitrates clusters.
  const bool with_coordinator = wants_coordinator(s) && !o.no_coordinator;
  if (o.in_process) return run_in_process(s, *path, dir, with_coordinator, in.losses, o.quiet);
  // Every process of the run is told it: their partitions are shoal/<run>/...
  const std::string run_id = o.run.empty() ? new_run_id() : o.run;
  const std::string discovery_address = default_discovery_address(in.domain);
  RunPlan plan = plan_run(s, o, in.domain, run_id,
                          {executable_dir(), *path, dir, discovery_address}, in.faults, in.losses);
  if (o.secure_on)
    if (const std::string why = secure_plan(plan, s, o, dir); !why.empty()) {
      std::cerr << "shoal run: " << why << "\n";
      return 2;
    }

  catch_interrupts();
  if (!o.quiet)
    std::cout << "shoal run " << s.name << ": " << s.robot_count() << " robots in "
              << s.troops.size() << " troop(s), " << o.mode << ", domain " << in.domain << ", run "
              << run_id << (with_coordinator ? ", with shoal-coordinator" : "") << "\n"
              << "  run folder " << dir << "\n";
  RunProcesses processes = spawn_run(plan, dir, discovery_address, o.quiet);
  const double run_clock = supervise_run(processes, in.faults, o.quiet);
  bool crashed = false;
  if (const auto rc = reap_run(
          processes, {dir, in.domain, o.loss_timeout_s, in.faults, in.losses, run_clock}, &crashed))
    return *rc;
  nlohmann::json report;
  try {
    std::ifstream f(dir + "/report.json");
    report = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    std::cerr << "shoal run: cannot read " << dir << "/report.json: " << e.what() << "\n";
    return 1;
  }
  finish_report(report, s, dir);
  return conclude(report, dir, o.quiet, crashed);
}

}  // namespace shoal
