// shoal-test-lossy-run: one run across network namespaces on a lossy LAN, for
// the fault matrix (bench/faults.sh), which cannot put `shoal run`'s processes
// on hosts of their own. Leaves a run folder as `shoal run` does, and exits as
// it does: 0 every robot arrived with no collision, 1 otherwise, 2 bad input,
// 3 the run did not start or end. Needs root (ip netns, nft).
#include <CLI/CLI.hpp>
#include <iostream>

#include "lossy_run.h"

int main(int argc, char** argv) {
  shoal::test::LossyRunOptions o;
  CLI::App app{"one Shoal run across network namespaces, each host dropping UDP at random"};
  app.add_option("--scenario", o.scenario_file, "scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "run folder")->required();
  app.add_option("--domain", o.domain, "DDS domain id; also the LAN's subnet 10.42.N.0/24")
      ->required()
      ->check(CLI::Range(1, 232));
  app.add_option("--mode", o.mode, "lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", o.rate, "realtime tick rate (Hz)")->check(CLI::PositiveNumber);
  app.add_option("--loss", o.udp_loss_percent, "% of UDP datagrams each host drops on receipt")
      ->check(CLI::Range(0, 100));
  app.add_option("--loss-timeout", o.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(CLI::PositiveNumber);
  app.add_option("--time-limit", o.time_limit_s, "end the run there (s; default: the scenario's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--profile", o.profile,
                 "Fast DDS XML profiles (default deploy/profiles/udp-lossy.xml)")
      ->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  shoal::test::LossyRunResult r;
  try {
    r = shoal::test::run_on_lossy_lan(o);
  } catch (const std::exception& e) {
    std::cerr << "shoal-test-lossy-run: " << e.what() << "\n";
    return 3;
  }
  for (const auto& [label, code] : r.exit_codes)
    if (code != 0) std::cerr << "shoal-test-lossy-run: " << label << " exited " << code << "\n";
  std::cout << "udp_dropped " << r.udp_dropped << "\n";
  if (!r.error.empty()) {
    std::cerr << "shoal-test-lossy-run: " << r.error << " (logs in " << r.dir << ")\n";
    return 3;
  }
  const auto& s = r.report["summary"];
  return s.value("all_arrived", false) && s.value("collisions", 1) == 0 ? 0 : 1;
}
