// Faults a run survives (docs/faults.md): a paused agent, whose robot the
// simulator's command watchdog stops until it rejoins or is declared lost,
// and the simulator's own death, which ends every other process of the run.
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "run_support.h"

namespace fs = std::filesystem;
using shoal::test::RunResult;
using shoal::test::shoal_run;
using shoal::test::source_path;

namespace {

const std::string kColumn = source_path("tests/system/scenarios/stall-column.yaml");

// Robot 4's recorded wheel command by tick (recording.csv's v_left, v_right).
std::map<long, std::pair<double, double>> commands_of(const std::string& dir, int robot) {
  std::map<long, std::pair<double, double>> out;
  std::istringstream in(shoal::test::read_file(dir + "/recording.csv"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 11 || std::stoi(f[1]) != robot) continue;
    out[std::stol(f[0])] = {std::stod(f[9]), std::stod(f[10])};
  }
  return out;
}

// A realtime stall of robot 4's agent at 2 s of the run's clock (tick 40).
RunResult stall_robot_4_for(const std::string& seconds) {
  return shoal_run({kColumn, "--mode", "realtime", "--rate", "20", "--stall", "4@2:" + seconds,
                    "--loss-timeout", "3"});
}

// The watchdog's one episode of robot 4, which began after the stall did; the
// robot's recorded command is 0 throughout it.
nlohmann::json the_stop_of_robot_4(const RunResult& r) {
  const auto& w = r.report["wall_clock"]["watchdog"];
  EXPECT_DOUBLE_EQ(w["limit_s"].get<double>(), 0.25) << w.dump();
  const auto& episodes = w["robots"]["4"]["episodes"];
  if (episodes.empty()) return nullptr;
  // Load may stop a live robot for a tick or two as well; the stall's is the longest.
  nlohmann::json longest;
  for (const auto& e : episodes)
    if (longest.is_null() || e["to_tick"].get<long>() - e["from_tick"].get<long>() >
                                 longest["to_tick"].get<long>() - longest["from_tick"].get<long>())
      longest = e;
  EXPECT_GE(longest["from_tick"].get<long>(), 40) << episodes.dump();
  const auto commands = commands_of(r.dir, 4);
  // Set at ticks from..to-1 (to as well when it ends in a loss), recorded a row later.
  const long last = longest["to_tick"].get<long>() - (longest["outcome"] == "lost" ? 0 : 1);
  for (long k = longest["from_tick"].get<long>(); k <= last; ++k) {
    const auto it = commands.find(k + 1);
    if (it == commands.end()) continue;
    EXPECT_EQ(it->second.first, 0.0) << "tick " << k;
    EXPECT_EQ(it->second.second, 0.0) << "tick " << k;
  }
  return longest;
}

void expect_the_others_unhurt(const RunResult& r) {
  const auto& s = r.report["summary"];
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
  for (const auto& b : r.report["robots"]) {
    if (b["id"] != 4) {
      EXPECT_TRUE(b["arrived"].get<bool>()) << b.dump();
    }
  }
}

}  // namespace

// Paused 1 s, below the 3 s loss timeout: stopped from 0.25 s on, then driven
// again on its first fresh command, and it arrives with the others.
TEST(Faults, AnAgentPausedOneSecondIsStoppedByTheWatchdogAndRejoins) {
  const auto r = stall_robot_4_for("1");
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_the_others_unhurt(r);
  EXPECT_TRUE(r.report["summary"]["lost"].empty()) << r.report["summary"].dump();
  const auto stop = the_stop_of_robot_4(r);
  ASSERT_FALSE(stop.is_null()) << r.report["wall_clock"].dump();
  EXPECT_EQ(stop["outcome"], "rejoined") << stop.dump();
  EXPECT_GE(r.report["wall_clock"]["watchdog"]["stops"].get<int>(), 1);
}

// Paused 5 s, past the 3 s loss timeout: stopped, then declared lost, and the
// stop ends so at the loss's tick. Lost is final (docs/faults.md): when the
// agent wakes it sees its robot lost and exits, and the robot stays a wreck.
TEST(Faults, AnAgentPausedFiveSecondsIsStoppedThenDeclaredLost) {
  const auto r = stall_robot_4_for("5");
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;  // a robot did not arrive
  expect_the_others_unhurt(r);
  const auto& lost = r.report["summary"]["lost"];
  ASSERT_EQ(lost.size(), 1u) << lost.dump();
  EXPECT_EQ(lost[0]["id"], 4);
  const auto stop = the_stop_of_robot_4(r);
  ASSERT_FALSE(stop.is_null()) << r.report["wall_clock"].dump();
  EXPECT_EQ(stop["outcome"], "lost") << stop.dump();
  EXPECT_EQ(stop["to_tick"], lost[0]["tick"]);
  // Its agent woke, saw its robot lost and exited 1 on its own; the launcher
  // counts that as the fault's outcome, not as a crash.
  const auto exits = nlohmann::json::parse(shoal::test::read_file(r.dir + "/exits.json"));
  for (const auto& p : exits["processes"])
    if (p["label"] == "shoal-agent 4") {
      EXPECT_EQ(p["exit_code"], 1) << p.dump();
      EXPECT_FALSE(p["stopped_by_launcher"].get<bool>()) << p.dump();
    }
}

namespace {

// Every process whose command line holds `--run ID`, by pid, with its argv.
std::map<int, std::vector<std::string>> processes_of_run(const std::string& id) {
  std::map<int, std::vector<std::string>> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream f(e.path() / "cmdline", std::ios::binary);
    std::vector<std::string> argv;
    for (std::string a; std::getline(f, a, '\0');) argv.push_back(a);
    for (std::size_t i = 0; i + 1 < argv.size(); ++i)
      if (argv[i] == "--run" && argv[i + 1] == id) found[std::stoi(name)] = argv;
  }
  return found;
}

// The /dev/shm files a process has open or mapped.
std::set<std::string> shm_files_of(int pid) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const auto target = fs::read_symlink(fd.path(), ec);
    if (!ec && target.string().rfind("/dev/shm/", 0) == 0) out.insert(target.string());
  }
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  for (std::string line; std::getline(maps, line);)
    if (const auto at = line.find("/dev/shm/"); at != std::string::npos) {
      std::string path = line.substr(at);
      if (const auto d = path.find(" (deleted)"); d != std::string::npos) path.erase(d);
      out.insert(path);
    }
  return out;
}

double option_value(const std::vector<std::string>& argv, const std::string& name) {
  for (std::size_t i = 0; i + 1 < argv.size(); ++i)
    if (argv[i] == name) return std::stod(argv[i + 1]);
  return -1;
}

}  // namespace

// kill -9 of shoal-sim at 2 s of the run's clock: every agent (and the
// coordinator, on four-way) notices no tick comes, says so and exits 1 within
// its silence limit (at most 10 s: asserted on its command line, not timed);
// the launcher says the simulator died and exits 1; no process of the run and
// no /dev/shm file of theirs is left.
TEST(Faults, TheSimulatorsDeathEndsEveryProcessOfTheRun) {
  const std::string run_id = "faults-sim-death-" + std::to_string(::getpid());
  std::map<int, std::vector<std::string>> seen;
  std::set<std::string> shm;
  std::atomic<bool> done{false};
  RunResult r;
  std::thread launcher([&] {
    r = shoal_run({source_path("scenarios/four-way.yaml"), "--kill", "sim@2", "--loss-timeout", "3",
                   "--run", run_id});
    done = true;
  });
  while (!done) {
    for (const auto& [pid, argv] : processes_of_run(run_id)) {
      seen[pid] = argv;  // the newest: a child seen between fork and exec had the launcher's
      for (const auto& f : shm_files_of(pid)) shm.insert(f);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  launcher.join();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(r.report.is_null()) << "the simulator wrote no report";

  // What ran: the simulator, the coordinator and twelve agents, each agent
  // and the coordinator with a silence limit of at most 10 s.
  std::size_t agents = 0, coordinators = 0;
  for (const auto& [pid, argv] : seen) {
    const std::string program = fs::path(argv[0]).filename();
    if (program == "shoal-agent" || program == "shoal-coordinator") {
      (program == "shoal-agent" ? agents : coordinators) += 1;
      const double limit = option_value(argv, "--idle-timeout");
      EXPECT_GT(limit, 0) << program << " has no --idle-timeout";
      EXPECT_LE(limit, 10.0) << program;
    }
  }
  EXPECT_EQ(agents, 12u);
  EXPECT_EQ(coordinators, 1u);
  // None is left once the launcher has returned.
  EXPECT_TRUE(processes_of_run(run_id).empty());
  for (const auto& f : shm) EXPECT_FALSE(fs::exists(f)) << f << " left in /dev/shm";
  EXPECT_FALSE(shm.empty()) << "the run's processes used no /dev/shm file: nothing was checked";

  // How each ended: the simulator by SIGKILL, every other one by itself, exit 1.
  const auto exits = nlohmann::json::parse(shoal::test::read_file(r.dir + "/exits.json"));
  ASSERT_EQ(exits["processes"].size(), 14u) << exits.dump();
  for (const auto& p : exits["processes"]) {
    if (p["role"] == "simulator") {
      EXPECT_EQ(p["signal"], SIGKILL) << p.dump();
      continue;
    }
    EXPECT_EQ(p["exit_code"], 1) << p.dump();
    EXPECT_TRUE(p["signal"].is_null()) << p.dump();
    EXPECT_FALSE(p["stopped_by_launcher"].get<bool>()) << p.dump();
  }
}

// A fault or a watchdog that cannot be is refused before anything starts.
TEST(Faults, ASimulatorStallAndAWatchdogPastTheLossTimeoutAreRefused) {
  const auto stall = shoal::test::shoal_cmd({"run", "one-troop", "--stall", "sim@1:1"});
  EXPECT_EQ(stall.exit_code, 2) << stall.output;
  EXPECT_NE(stall.output.find("--stall sim@1:1: expected ROBOT@SECONDS:DURATION"),
            std::string::npos)
      << stall.output;
  std::string text = shoal::test::read_file(kColumn);
  const auto file =
      shoal::test::write_temp_file("slow-watchdog.yaml", "command_watchdog: 4\n" + text);
  const auto slow = shoal::test::shoal_cmd({"run", file, "--loss-timeout", "3"});
  EXPECT_EQ(slow.exit_code, 2) << slow.output;
  EXPECT_NE(slow.output.find("command_watchdog: 4 s; expected a number in (0, 3) s"),
            std::string::npos)
      << slow.output;
  const auto zero =
      shoal::test::write_temp_file("zero-watchdog.yaml", "command_watchdog: 0\n" + text);
  const auto z = shoal::test::shoal_cmd({"validate", zero});
  EXPECT_NE(z.exit_code, 0) << z.output;
  EXPECT_NE(z.output.find("command_watchdog"), std::string::npos) << z.output;
}

// kill -9 of the priority troop's leader in formation, before any risk
// (paper-head-on's troops see each other from tick 104): its successor 6
// leads from the next tick, troop 1 still splits round troop 2, and every
// survivor arrives without a collision.
TEST(Faults, KillNineOfALeaderInFormationBeforeAnyRiskLeavesTheSurvivorsArriving) {
  const auto r = shoal_run(
      {source_path("scenarios/paper-head-on.yaml"), "--kill", "5@2", "--loss-timeout", "4"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& s = r.report["summary"];
  ASSERT_EQ(s["lost"].size(), 1u) << s.dump();
  EXPECT_EQ(s["lost"][0]["id"], 5);
  EXPECT_GE(s["lost"][0]["tick"].get<long>(), 40);  // 2 s of the run's clock
  EXPECT_EQ(s["arrived"].get<int>(), 6) << s.dump();
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["end"], "all_settled") << s.dump();
}
