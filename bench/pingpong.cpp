// shoal-bench-pingpong: the raw Fast DDS round trip that Shoal's control loop is
// compared with (docs/architecture.md "Tests and benchmarks").
//
// Two processes on their own domain, each a shoal::Participant with the same XML
// profiles as Shoal. `ping` (the default role) re-executes itself as `--role pong`,
// then sends a msg::RobotState on bench/ping in partition shoal/troop/1 (profile
// state_writer/state_reader, as the simulator's states); pong answers each one with
// a msg::WheelCommand on bench/pong in shoal/actuation (command_writer/
// command_reader, as the agents' commands). Both sides wait on a Wakeup rung by the
// reader listener and drain with take(), as the simulator and the agents do.
//
// A round trip starts when write() returns and ends when ping takes the reply,
// which is how the simulator times RobotState(k) -> WheelCommand(k). It is measured
// paced (one ping per 1/rate s, the realtime loop's pacing) and back to back.
// Prints one JSON object on stdout. Never asserts on time.
//
// --fanout N (default 1) starts N pong processes, each answering with its own
// robot_id (its own instance, so that no reader history depth drops an answer);
// a round trip then ends when all N answers are in, the shape of a troop's
// states going out and every robot's command coming back.
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "participant.h"
#include "process_setup.h"
#include "robot_state_payload.h"
#include "self_exec.h"
#include "topics.h"

namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;
using namespace std::chrono_literals;

constexpr const char* kPingTopic = "bench/ping";
constexpr const char* kPongTopic = "bench/pong";
constexpr shoal::TroopId kTroop = 1;
// Shoal's partition names, under a run of the ping-pong's own.
shoal::topics::RunPartitions parts() {
  return shoal::topics::RunPartitions("bench-pingpong");
}
constexpr std::uint32_t kRobot = 1;
// The tick of the last ping: pong exits when it sees it.
constexpr std::uint64_t kStopTick = std::numeric_limits<std::uint64_t>::max();

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

struct Options {
  std::string role = "ping";
  int domain = -1;
  std::size_t samples = 400;
  std::size_t warmup = 20;
  double rate_hz = 20;
  double reply_timeout_s = 1;
  double idle_timeout_s = 120;
  std::string profile;
  std::string log_level;
  std::size_t fanout = 1;
  std::uint32_t pong_id = kRobot;  // pong: the robot_id it answers with
};

shoal::DdsOptions dds_options(const Options& o, const std::string& name) {
  shoal::DdsOptions d;
  d.domain = static_cast<std::uint32_t>(o.domain);
  d.profile_file = o.profile;
  d.name = name;
  return d;
}

int run_pong(const Options& o) {
  shoal::Wakeup wake;
  shoal::Participant part(dds_options(o, "shoal-bench-pingpong pong"));
  auto in =
      part.reader<shoal::msg::RobotState>(kPingTopic, parts().troop(kTroop), "state_reader", &wake);
  auto out =
      part.writer<shoal::msg::WheelCommand>(kPongTopic, parts().actuation(), "command_writer");
  auto last = Clock::now();
  const auto idle =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.idle_timeout_s));
  bool done = false;
  while (!done && !g_stop) {
    in->take([&](const shoal::msg::RobotState& s) {
      if (s.tick() == kStopTick) {
        done = true;
        return;
      }
      shoal::msg::WheelCommand c;
      c.robot_id(o.pong_id);
      c.tick(s.tick());
      c.v_left(0.07);
      c.v_right(0.09);
      c.avoiding(false);
      out->write(c);
      last = Clock::now();
    });
    if (done) break;
    if (Clock::now() - last > idle) {
      spdlog::error("pong: no ping for {} s, giving up", o.idle_timeout_s);
      return 1;
    }
    wake.wait_until(Clock::now() + 200ms);
  }
  // Let the last replies reach ping before the writer goes away.
  out->raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  return 0;
}

// Re-executes this binary as the pong role; it dies with its parent.
pid_t spawn_pong(const Options& o, std::uint32_t pong_id) {
  std::vector<std::string> args = {"shoal-bench-pingpong",
                                   "--role",
                                   "pong",
                                   "--domain",
                                   std::to_string(o.domain),
                                   "--idle-timeout",
                                   std::to_string(o.idle_timeout_s),
                                   "--pong-id",
                                   std::to_string(pong_id)};
  if (!o.profile.empty()) args.insert(args.end(), {"--profile", o.profile});
  if (!o.log_level.empty()) args.insert(args.end(), {"--log-level", o.log_level});
  return bare::spawn_self(std::move(args), SIGTERM, "fork failed");
}

// Nearest-rank quantile, as the simulator computes loop_latency_us.
double quantile(const std::vector<double>& sorted, double q) {
  return sorted[std::min(sorted.size() - 1,
                         static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
}

json summary(std::vector<double> v, std::size_t lost, double rate_hz) {
  json j;
  j["rate_hz"] = rate_hz > 0 ? json(rate_hz) : json(nullptr);
  j["samples"] = v.size();
  j["lost"] = lost;
  if (v.empty()) {
    j["median_us"] = j["p99_us"] = j["min_us"] = j["max_us"] = nullptr;
    return j;
  }
  std::sort(v.begin(), v.end());
  j["median_us"] = quantile(v, 0.5);
  j["p99_us"] = quantile(v, 0.99);
  j["min_us"] = v.front();
  j["max_us"] = v.back();
  return j;
}

class Ping {
 public:
  explicit Ping(const Options& o)
      : opt_(o),
        part_(dds_options(o, "shoal-bench-pingpong ping")),
        out_(part_.writer<shoal::msg::RobotState>(kPingTopic, parts().troop(kTroop),
                                                  "state_writer")),
        in_(part_.reader<shoal::msg::WheelCommand>(kPongTopic, parts().actuation(),
                                                   "command_reader", &wake_)) {}

  /// One round trip in µs (until every pong's reply is in), or nothing when
  /// not all replies came within the timeout.
  std::optional<double> round_trip(Clock::duration timeout) {
    const std::uint64_t seq = next_++;
    out_->write(bare::make_state(kRobot, kTroop, seq));
    const auto t0 = Clock::now();
    const auto deadline = t0 + timeout;
    std::vector<bool> answered(opt_.fanout + kRobot, false);
    std::size_t answers = 0;
    for (;;) {
      std::optional<Clock::time_point> got;
      in_->take([&](const shoal::msg::WheelCommand& c) {
        if (c.tick() != seq || c.robot_id() >= answered.size() || answered[c.robot_id()]) return;
        answered[c.robot_id()] = true;
        if (++answers == opt_.fanout) got = Clock::now();
      });
      if (got) return std::chrono::duration<double, std::micro>(*got - t0).count();
      if (Clock::now() >= deadline || g_stop) return std::nullopt;
      wake_.wait_until(deadline);
    }
  }

  /// Pings until pong answers (discovery can take a while in either direction).
  bool connect(Clock::duration within) {
    const auto deadline = Clock::now() + within;
    while (Clock::now() < deadline && !g_stop)
      if (round_trip(200ms)) return true;
    return false;
  }

  json measure(std::size_t n, double rate_hz) {
    const auto timeout = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(opt_.reply_timeout_s));
    for (std::size_t i = 0; i < opt_.warmup && !g_stop; ++i) round_trip(timeout);
    std::vector<double> v;
    std::size_t lost = 0;
    const auto period = rate_hz > 0 ? std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(1.0 / rate_hz))
                                    : Clock::duration::zero();
    auto next = Clock::now();
    for (std::size_t i = 0; i < n && !g_stop; ++i) {
      if (rate_hz > 0) {
        next += period;
        std::this_thread::sleep_until(next);
      }
      if (auto us = round_trip(timeout))
        v.push_back(*us);
      else
        ++lost;
    }
    return summary(std::move(v), lost, rate_hz);
  }

  void finish() {
    out_->write(bare::make_state(kRobot, kTroop, kStopTick));
    out_->raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  }

 private:
  Options opt_;
  shoal::Wakeup wake_;
  shoal::Participant part_;
  std::unique_ptr<shoal::Writer<shoal::msg::RobotState>> out_;
  std::shared_ptr<shoal::Reader<shoal::msg::WheelCommand>> in_;
  std::uint64_t next_ = 0;
};

// Waits for the pong process; kills it when it does not exit in time.
int reap(pid_t pid, std::chrono::seconds within) {
  const auto deadline = Clock::now() + within;
  int status = 0;
  while (Clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(20ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return 137;
}

int run_ping(const Options& o) {
  // Before any DDS thread exists. Pong i answers as robot kRobot + i.
  std::vector<pid_t> pongs;
  for (std::size_t i = 0; i < o.fanout; ++i)
    pongs.push_back(spawn_pong(o, kRobot + static_cast<std::uint32_t>(i)));
  // Every pong has to discover ping and be discovered: more pongs, longer.
  const auto connect_within = 30s + std::chrono::seconds(o.fanout);
  json out;
  int rc = 0;
  {
    Ping ping(o);
    if (!ping.connect(connect_within)) {
      spdlog::error("ping: no reply from all {} pong(s) on domain {} within {} s", o.fanout,
                    o.domain, std::chrono::duration<double>(connect_within).count());
      for (pid_t p : pongs) kill(p, SIGTERM);
      for (pid_t p : pongs) reap(p, 5s);
      return 1;
    }
    out["tool"] = "shoal-bench-pingpong";
    out["domain"] = o.domain;
    out["ping"] = {{"topic", kPingTopic},
                   {"type", "shoal::msg::RobotState"},
                   {"partition", parts().troop(kTroop)},
                   {"profiles", "state_writer / state_reader"}};
    out["pong"] = {{"topic", kPongTopic},
                   {"type", "shoal::msg::WheelCommand"},
                   {"partition", parts().actuation()},
                   {"profiles", "command_writer / command_reader"}};
    out["profile_file"] = o.profile.empty() ? shoal::default_profile_file() : o.profile;
    if (o.fanout > 1) {
      out["fanout"] = o.fanout;
      out["round_trip"] = "ends when all fanout replies are in";
    }
    out["warmup_per_pacing"] = o.warmup;
    out["timing"] = "write() returned -> reply taken, steady_clock; nearest-rank quantiles";
    out["paced"] = ping.measure(o.samples, o.rate_hz);
    out["back_to_back"] = ping.measure(o.samples, 0);
    ping.finish();
  }
  int pong_rc = 0;  // the first failure, if any
  for (pid_t p : pongs)
    if (const int r = reap(p, 10s); r != 0) {
      spdlog::warn("pong {} exited with {}", p, r);
      if (pong_rc == 0) pong_rc = r;
      rc = 1;
    }
  out["pong_exit"] = pong_rc;
  std::cout << out.dump(2) << std::endl;
  return g_stop ? 130 : rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-bench-pingpong: raw Fast DDS round trip (RobotState -> WheelCommand) with\n"
      "Shoal's profiles, paced and back to back; prints JSON on stdout."};
  Options o;
  app.add_option("--role", o.role, "ping (default: spawns pong) or pong")
      ->check(CLI::IsMember({"ping", "pong"}));
  app.add_option("--domain", o.domain, "DDS domain id, own to this run")
      ->required()
      ->check(CLI::Range(0, 232));
  app.add_option("--samples", o.samples, "round trips per pacing (default 400)")
      ->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "round trips discarded before each pacing (default 20)");
  app.add_option("--rate", o.rate_hz, "paced rate (Hz, default 20)")->check(CLI::PositiveNumber);
  app.add_option("--reply-timeout", o.reply_timeout_s, "seconds before a ping counts as lost")
      ->check(CLI::PositiveNumber);
  app.add_option("--idle-timeout", o.idle_timeout_s, "pong: seconds without a ping before exit")
      ->check(CLI::PositiveNumber);
  app.add_option("--profile", o.profile, "Fast DDS XML profiles file (default: Shoal's)")
      ->check(CLI::ExistingFile);
  app.add_option("--log-level", o.log_level, "trace|debug|info|warn|error");
  app.add_option("--fanout", o.fanout, "pong processes; a round trip waits for all (default 1)")
      ->check(CLI::Range(1, 256));
  app.add_option("--pong-id", o.pong_id, "pong: robot_id it answers with (set by ping)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::setup_logging("shoal-bench-" + o.role, o.log_level);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return o.role == "pong" ? run_pong(o) : run_ping(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
