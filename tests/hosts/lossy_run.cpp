#include "lossy_run.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "child_process.h"
#include "hand_run.h"
#include "host_lan.h"
#include "lan_run.h"
#include "priority_check.h"
#include "run_support.h"
#include "scenario/scenario_loader.h"

namespace fs = std::filesystem;

namespace shoal::test {
namespace {

// A bound against a hang, not a figure: a lockstep run under loss takes what
// it takes (every lost datagram waits for its repair).
constexpr double kRunBoundS = 1800;

}  // namespace

void write_time_limited(const std::string& file, double seconds, const std::string& out) {
  std::istringstream in(read_file(file));
  std::ostringstream text;
  bool replaced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("time_limit:", 0) == 0) {
      line = "time_limit: " + std::to_string(seconds);
      replaced = true;
    }
    text << line << "\n";
  }
  if (!replaced) throw std::invalid_argument(file + ": no top-level time_limit: line to replace");
  std::ofstream(out) << text.str();
}

LossyRunResult run_on_lossy_lan(const LossyRunOptions& o) {
  LossyRunResult out;
  out.dir = o.out_dir;
  fs::create_directories(o.out_dir);
  HandRun r;
  r.scenario_file = o.out_dir + "/scenario.yaml";
  if (o.time_limit_s > 0)
    write_time_limited(o.scenario_file, o.time_limit_s, r.scenario_file);
  else
    fs::copy_file(o.scenario_file, r.scenario_file, fs::copy_options::overwrite_existing);
  const Scenario scenario = load_scenario_file(r.scenario_file);
  r.out_dir = o.out_dir;
  r.run_id =
      "lossy-" + std::to_string(o.udp_loss_percent) + "-" + o.mode + "-" + std::to_string(o.domain);
  r.domain = o.domain;
  r.profile = o.profile.empty() ? source_path("deploy/profiles/udp-lossy.xml") : o.profile;
  r.loss_timeout_s = o.loss_timeout_s;
  r.mode = o.mode;
  r.rate = o.rate;

  const std::string prefix = "shoal-n" + std::to_string(o.domain);
  HostLan::remove_leftovers(prefix);
  const std::vector<std::string> hosts = run_hosts(scenario);
  std::unique_ptr<HostLan> lan;
  try {
    lan = std::make_unique<HostLan>(prefix, o.domain, hosts);
    for (const auto& h : hosts)
      lan->set_udp_loss(h, o.udp_loss_percent, HostLan::Direction::inbound);
  } catch (const std::exception& e) {
    out.error = std::string("cannot make the lossy LAN: ") + e.what();
    return out;
  }

  std::vector<std::unique_ptr<ChildProcess>> processes;
  LanRunEnd end = run_on_lan(*lan, r, scenario, kRunBoundS, processes);
  out.exit_codes = std::move(end.exit_codes);
  out.error = std::move(end.error);
  for (const auto& h : hosts) out.udp_dropped += lan->udp_dropped(h);
  processes.clear();
  lan.reset();

  if (fs::exists(o.out_dir + "/report.json")) {
    out.report = nlohmann::json::parse(read_file(o.out_dir + "/report.json"));
    // What `shoal run` adds once the simulator is done (launcher/run_command.cpp).
    add_solo_figures(out.report, scenario, read_file(o.out_dir + "/recording.csv"));
    std::ofstream(o.out_dir + "/report.json") << out.report.dump(2) << "\n";
  } else if (out.error.empty()) {
    out.error = "no report.json in " + o.out_dir;
  }
  return out;
}

}  // namespace shoal::test
