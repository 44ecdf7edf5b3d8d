// The null simulator: starts the null agents, then runs Shoal's tick (RunStatus,
// every RobotState, wait for the commands) with no world to step.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "bare_loop.h"
#include "bare_loop_dds.h"
#include "bare_loop_proc.h"
#include "child_process.h"
#include "topics.h"

namespace bare {

namespace msg = shoal::msg;
namespace tp = shoal::topics;
using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

namespace {

double secs(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Nearest rank, as the simulator computes loop_latency_us.
json latency_summary(std::vector<double> v) {
  if (v.empty()) return {{"median", nullptr}, {"p99", nullptr}, {"samples", 0}};
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {{"median", rank(0.5)}, {"p99", rank(0.99)}, {"max", v.back()}, {"samples", v.size()}};
}

// "--notify-fd" is filled in by Children::spawn_batch.
std::vector<std::string> agent_args(const Options& o, std::uint32_t first) {
  std::vector<std::string> a = {"--role",
                                "agent",
                                "--domain",
                                std::to_string(o.domain),
                                "--robots",
                                std::to_string(o.robots),
                                "--troop-size",
                                std::to_string(o.troop_size),
                                "--per-process",
                                std::to_string(o.per_process),
                                "--first",
                                std::to_string(first),
                                "--run-id",
                                o.run_id,
                                "--tick-timeout",
                                std::to_string(o.tick_timeout_s),
                                "--startup-timeout",
                                std::to_string(o.startup_timeout_s),
                                "--notify-fd",
                                "-1"};
  a.insert(a.end(), {"--discovery", o.discovery});
  if (!o.profile.empty()) a.insert(a.end(), {"--profile", o.profile});
  if (!o.log_level.empty()) a.insert(a.end(), {"--log-level", o.log_level});
  return a;
}

class Sim {
 public:
  Sim(const Options& o, const Layout& l, Children& kids)
      : o_(o), l_(l), kids_(kids), parts_(o.run_id), node_(dds_options(o, "shoal-bench-bare sim")) {
    status_out_ = node_.writer<msg::RunStatus>(tp::kRunStatus, parts_.control(), "run_writer");
    for (std::uint32_t t = 1; t <= l.troops(); ++t)
      state_out_.push_back(
          node_.writer<msg::RobotState>(tp::kRobotState, parts_.troop(t), "state_writer"));
    commands_in_ =
        node_.reader<msg::WheelCommand>(tp::kWheelCommand, parts_.actuation(), "command_reader");
    ready_in_ = node_.reader<msg::Ready>(tp::kReady, parts_.control(), "run_reader");
    // As Shoal's simulator: every troop's LocalInfo (wildcard) and every GroupInfo.
    local_in_ = node_.reader<msg::LocalInfo>(tp::kLocalInfo, parts_.any_troop(), "info_reader");
    group_in_ = node_.reader<msg::GroupInfo>(tp::kGroupInfo, parts_.global(), "info_reader");
  }

  /// Every endpoint matched and every agent Ready; false (logged) otherwise.
  bool start_up() {
    const int p = static_cast<int>(l_.processes());
    std::set<std::uint32_t> ready;
    const auto deadline = Clock::now() + std::chrono::duration<double>(o_.startup_timeout_s);
    for (;;) {
      take<msg::Ready>(ready_in_, [&](const msg::Ready& m) {
        if (m.run_id().to_string() == o_.run_id) ready.insert(m.pid());
      });
      std::vector<std::pair<std::string, std::pair<int, int>>> e = {
          {"run_status writer", {matched(status_out_), p}},
          {"wheel_command reader", {matched(commands_in_), p}},
          {"ready reader", {matched(ready_in_), p}},
          {"local_info reader", {matched(local_in_), static_cast<int>(l_.troops())}},
          {"group_info reader", {matched(group_in_), static_cast<int>(l_.standing_processes())}},
          {"Ready samples", {static_cast<int>(ready.size()), p}}};
      for (std::uint32_t t = 1; t <= l_.troops(); ++t)
        e.push_back(
            {"robot_state writer of troop " + std::to_string(t),
             {matched(state_out_[t - 1]), static_cast<int>(l_.processes_of_troop(t).size())}});
      bool ok = true;
      for (const auto& [what, n] : e) ok = ok && n.first >= n.second;
      if (ok || g_stop) break;
      if (auto gone = kids_.exited_early(); !gone.empty()) {
        spdlog::error("start-up failed: {}", gone);
        return false;
      }
      if (Clock::now() > deadline) {
        for (const auto& [what, n] : e)
          if (n.first < n.second)
            spdlog::error("start-up: {} at {} of {} after {} s", what, n.first, n.second,
                          o_.startup_timeout_s);
        return false;
      }
      node_.wait(0.5);
    }
    node_.matching_done();
    return !g_stop;
  }

  /// T ticks, each complete when every command and every leader's GroupInfo
  /// of it is in. False when one does not come within --tick-timeout.
  bool lockstep() {
    for (std::uint64_t k = 0; k < o_.ticks && !g_stop; ++k) {
      publish(k);
      std::uint32_t commands = 0, groups = 0;
      const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(o_.tick_timeout_s));
      for (;;) {
        drain([&](const msg::WheelCommand& c, Clock::time_point) { commands += c.tick() == k; },
              [&](const msg::GroupInfo& g) { groups += g.tick() == k; });
        if (commands == l_.n && groups == l_.troops()) break;
        if (g_stop) return false;
        if (Clock::now() > deadline) {
          spdlog::error("tick {}: {} of {} commands and {} of {} GroupInfo after {} s", k, commands,
                        l_.n, groups, l_.troops(), o_.tick_timeout_s);
          return false;
        }
        node_.wait(std::max(0.0, secs(deadline - Clock::now())));
      }
    }
    return !g_stop;
  }

  /// T ticks at a fixed period; a command is late when it comes after its
  /// tick's period is over. Stragglers are waited for a moment at the end.
  bool realtime() {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / o_.rate_hz));
    const auto start = Clock::now();
    const auto deadline_of = [&](std::uint64_t k) {
      return start + period * static_cast<Clock::rep>(k + 1);
    };
    const auto on_command = [&](const msg::WheelCommand& c, Clock::time_point at) {
      if (c.tick() >= o_.ticks) return;
      ++received_;
      if (at > deadline_of(c.tick())) ++late_;
    };
    const auto ignore = [](const msg::GroupInfo&) {};
    for (std::uint64_t k = 0; k < o_.ticks && !g_stop; ++k) {
      publish(k);
      for (auto now = Clock::now(); now < deadline_of(k) && !g_stop; now = Clock::now()) {
        node_.wait(secs(deadline_of(k) - now));
        drain(on_command, ignore);
      }
    }
    const auto last = deadline_of(o_.ticks - 1);
    const auto expected = static_cast<std::uint64_t>(l_.n) * o_.ticks;
    const auto grace = Clock::now() + std::chrono::seconds(1);
    for (auto now = Clock::now(); received_ < expected && now < grace; now = Clock::now()) {
      node_.wait(secs(grace - now));
      drain(on_command, ignore);
    }
    end_ = std::max(Clock::now(), last);
    return !g_stop;
  }

  /// Tells the agents the run is over, as Shoal's RunStatus(finished) does.
  void finish(bool ok) {
    msg::RunStatus st = make_status(next_tick_, ok ? kFinished : kFailed);
    write_sample(status_out_, st, "RunStatus");
    status_out_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  }

  std::vector<double>& latency_us() { return latency_us_; }
  std::uint64_t late() const { return late_; }
  std::uint64_t received() const { return received_; }
  std::optional<Clock::time_point> end() const { return end_; }

 private:
  // RunStatus(k) first, then every robot's state, as SimNode::publish_tick.
  // The loop's clock starts before the first write, as there.
  void publish(std::uint64_t k) {
    sent_at_.push_back(Clock::now());
    msg::RunStatus st = make_status(k, kRunning);
    write_sample(status_out_, st, "RunStatus");
    for (std::uint32_t r = 1; r <= l_.n; ++r) {
      msg::RobotState s = make_state(r, l_.troop_of(r), k);
      write_sample(state_out_[l_.troop_of(r) - 1], s, "RobotState");
    }
    next_tick_ = k + 1;
  }

  template <class OnCommand, class OnGroup>
  void drain(OnCommand&& on_command, OnGroup&& on_group) {
    take<msg::WheelCommand>(commands_in_, [&](const msg::WheelCommand& c) {
      const auto at = Clock::now();
      if (c.tick() < sent_at_.size())
        latency_us_.push_back(
            std::chrono::duration<double, std::micro>(at - sent_at_[c.tick()]).count());
      on_command(c, at);
    });
    take<msg::GroupInfo>(group_in_, on_group);
    take<msg::LocalInfo>(local_in_, [](const msg::LocalInfo&) {});
  }

  const Options& o_;
  Layout l_;
  Children& kids_;
  const tp::RunPartitions parts_;
  Node node_;
  dds::DataWriter* status_out_ = nullptr;
  std::vector<dds::DataWriter*> state_out_;
  dds::DataReader *commands_in_ = nullptr, *ready_in_ = nullptr, *local_in_ = nullptr,
                  *group_in_ = nullptr;
  std::vector<Clock::time_point> sent_at_;
  std::vector<double> latency_us_;
  std::uint64_t next_tick_ = 0, late_ = 0, received_ = 0;
  std::optional<Clock::time_point> end_;
};

}  // namespace

int run_sim(const Options& given) {
  Options o = given;
  const Layout l{o.robots, o.troop_size, o.per_process};
  if (o.discovery == "auto")
    o.discovery = l.processes() >= shoal::kServerFromProcesses ? "server" : "simple";
  const bool realtime = o.mode == "realtime";
  const auto t0 = Clock::now();
  // The server first, as shoal run starts it: clients retry until it answers.
  std::unique_ptr<shoal::ChildProcess> server;
  if (o.discovery == "server") {
    const std::string a = shoal::default_discovery_address(static_cast<std::uint32_t>(o.domain));
    server = std::make_unique<shoal::ChildProcess>("fast-discovery-server",
                                                   shoal::discovery_server_command(a), "/dev/null");
  }
  Children kids;
  // Before any DDS thread exists: fork copies only the calling thread.
  for (std::uint32_t p = 0; p < l.processes(); p += o.spawn_batch) {
    std::vector<std::vector<std::string>> batch;
    for (std::uint32_t q = p; q < std::min(l.processes(), p + o.spawn_batch); ++q)
      batch.push_back(agent_args(o, q * l.k + 1));
    if (!kids.spawn_batch(batch, o.startup_timeout_s)) {
      spdlog::error("the agents from robot {} on did not start within {} s", p * l.k + 1,
                    o.startup_timeout_s);
      return 1;
    }
    // An agent that died while starting (Fast DDS aborts on a shared-memory
    // mutex timeout under load) fails the run now, not at the start-up timeout.
    if (auto gone = kids.exited_early(); !gone.empty()) {
      spdlog::error("start-up failed: {}", gone);
      return 1;
    }
    if (g_stop) return 1;
  }
  json out;
  bool ok = false;
  double cpu_at_start = 0, seconds = 0;
  {
    Sim sim(o, l, kids);
    if (!sim.start_up()) {
      sim.finish(false);
      spdlog::error("the null agents did not all start within {} s", o.startup_timeout_s);
      return 1;
    }
    const auto started = Clock::now();
    out["startup_s"] = secs(started - t0);
    cpu_at_start = own_and_reaped_cpu_s() + kids.cpu_s();
    ok = realtime ? sim.realtime() : sim.lockstep();
    seconds = secs(sim.end().value_or(Clock::now()) - started);
    sim.finish(ok);
    out["latency_us"] = latency_summary(std::move(sim.latency_us()));
    const double expected = static_cast<double>(l.n) * static_cast<double>(o.ticks);
    if (realtime) {
      out["late_pct"] = 100.0 * static_cast<double>(sim.late()) / expected;
      out["missing_pct"] = 100.0 * (expected - static_cast<double>(sim.received())) / expected;
    } else {
      out["late_pct"] = nullptr;
    }
  }
  const int failed = kids.reap(10);
  if (server) server->terminate(2.0);  // reaped: its CPU counts below
  if (!ok) {
    spdlog::error("the run failed (see above)");
    return 1;
  }
  const double cpu = own_and_reaped_cpu_s();
  const double ticks = static_cast<double>(o.ticks);
  out["robots"] = l.n;
  out["troop_size"] = l.s;
  out["robots_per_process"] = l.k;
  out["processes"] = l.processes();
  out["mode"] = o.mode;
  out["rate_hz"] = realtime ? json(o.rate_hz) : json(nullptr);
  out["ticks"] = o.ticks;
  out["seconds"] = seconds;
  out["ticks_per_second"] = seconds > 0 ? ticks / seconds : 0.0;
  out["cpu_s_per_tick"] = cpu / ticks;
  // Without start-up (discovery) and exit: what the loop itself costs.
  out["cpu_s_per_tick_loop"] = (cpu - cpu_at_start) / ticks;
  out["domain"] = o.domain;
  out["discovery"] = o.discovery;
  out["profile_file"] = o.profile.empty() ? shoal::default_profile_file() : o.profile;
  msg::GroupInfo g = make_group(l, 1, 0);
  msg::GroupInfoPubSubType g_type;
  out["group_info_bytes"] = g_type.getSerializedSizeProvider(&g)();
  out["agent_failures"] = failed;
  std::cout << out.dump() << std::endl;
  if (failed) spdlog::error("{} agent process(es) did not exit cleanly", failed);
  return failed ? 1 : 0;
}

}  // namespace bare
