// shoal: the launcher — run, validate, list, report.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

#include "compose_command.h"
#include "keys_command.h"
#include "monitor_command.h"
#include "paths.h"
#include "process_setup.h"
#include "report_reader.h"
#include "run_cli.h"
#include "scenario/scenario_loader.h"
#include "shm_clean_command.h"
#include "sweep_cli.h"

namespace {

int validate(const std::vector<std::string>& files) {
  int rc = 0;
  for (const auto& f : files) {
    const std::string path = shoal::resolve_scenario(f);
    try {
      const shoal::Scenario s = shoal::load_scenario_file(path);
      std::cout << path << ": ok (" << s.name << ", " << s.troops.size() << " troop(s), "
                << s.robot_count() << " robots)\n";
    } catch (const shoal::ScenarioInvalid& e) {
      std::cerr << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

int report(const std::string& dir) {
  std::ifstream f(dir + "/report.json");
  if (!f) {
    std::cerr << "shoal report: no report.json in " << dir << "\n";
    return 2;
  }
  return shoal::read_report(f, dir + "/report.json", std::cout, std::cerr);
}

// The commands' options, filled in by parsing.
struct Options {
  shoal::RunOptions run;
  std::vector<std::string> files;  ///< validate's
  shoal::SweepOptions sweep;
  shoal::MonitorOptions monitor;
  std::string dir;  ///< report's run folder
  shoal::KeysOptions keys;
  shoal::ComposeOptions compose;
  shoal::ShmCleanOptions shm_clean;
};

// The parsed command run, reporting what it does not expect itself.
int run_command(CLI::App& app, Options& o) {
  // Each command reports the errors it expects; this is for the rest (a data
  // file missing from a moved installation, say): a message, never an abort.
  const CLI::App* command = app.get_subcommands().front();
  try {
    const std::string name = command->get_name();
    if (name == "run") return shoal::run_scenario(o.run);
    if (name == "keys") return shoal::keys_command(o.keys);
    if (name == "validate") return validate(o.files);
    if (name == "sweep") return shoal::run_sweep(o.sweep);
    if (name == "list") {
      for (const auto& n : shoal::builtin_scenarios()) std::cout << n << "\n";
      return 0;
    }
    if (name == "report") return report(o.dir);
    if (name == "compose") return shoal::compose_scenario(o.compose);
    if (name == "monitor") return shoal::run_monitor(o.monitor);
    if (name == "shm-clean") return shoal::shm_clean_command(o.shm_clean);
  } catch (const std::exception& e) {
    std::cerr << "shoal " << command->get_name() << ": " << e.what() << "\n";
    return 2;
  }
  return 2;
}

int shoal_main(int argc, char** argv) {
  CLI::App app{"shoal: runs troops of robots as DDS processes and keeps them from congesting"};
  app.require_subcommand(1);
  Options o;
  auto* run = shoal::add_run_command(app, o.run);
  auto* val = app.add_subcommand("validate", "check scenario files without running anything");
  val->add_option("files", o.files, "scenario files or built-in names")->required();
  shoal::add_sweep_command(app, o.sweep);
  shoal::add_monitor_command(app, o.monitor);
  app.add_subcommand("list", "list the built-in scenarios");
  auto* rep = app.add_subcommand("report", "print the summary of a finished run");
  rep->add_option("run_folder", o.dir, "the run folder holding report.json")->required();
  shoal::add_keys_command(app, o.keys);
  shoal::add_compose_command(app, o.compose);
  shoal::add_shm_clean_command(app, o.shm_clean);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::finish_run_options(*run, o.run);
  return run_command(app, o);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return shoal_main(argc, argv);
  } catch (const std::exception& e) {  // setting the command line up failed: not expected
    std::cerr << "shoal: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "shoal: an unknown error\n";
  }
  return 2;
}
