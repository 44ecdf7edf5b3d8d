// How a run ends (SimNode::finish): the leaders' last samples, the agents'
// reports of what they rejected, and report.json.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <set>
#include <thread>

#include "agent_report.h"
#include "sim_node.h"

namespace shoal {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {

std::string utc_now() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}
// Median and 99th percentile (nearest rank) of the control-loop latency samples.
json latency_summary(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {{"samples", v.size()}, {"median", rank(0.5)}, {"p99", rank(0.99)}, {"max", v.back()}};
}

}  // namespace

// Agents send their AgentReport when they see the run finished. Only an agent
// with a robot still live is waited for (one whose robots are all lost has
// stopped, or was killed), and no longer than the loss timeout: a report that
// does not come leaves its agent's rejects out, it does not hold the run.
std::map<std::string, std::uint64_t> SimNode::run_rejects(bool wait) {
  std::set<std::string> agents_of_run, awaited, heard;
  for (const auto& p : processes_) {
    if (p["role"] != "agent") continue;
    agents_of_run.insert(p["participant"].get<std::string>());
    for (RobotId id : p["robots"].get<std::vector<RobotId>>())
      if (scenario_.troop_of(id) && !world_.states()[world_.index_of(id)].lost)
        awaited.insert(p["participant"].get<std::string>());
  }
  std::map<std::string, std::uint64_t> agents;
  const auto deadline = std::chrono::time_point_cast<Clock::duration>(
      Clock::now() + std::chrono::duration<double>(wait ? opt_.loss_timeout_s : 0));
  for (;;) {
    reports_in_->take([&](const msg::AgentReport& m) {
      if (m.run_id().to_string() != opt_.run_id) return;
      // An agent whose robots are lost may still report; one not of the run, or twice, may not.
      const std::string from = m.participant().to_string();
      if (!agents_of_run.count(from) || !heard.insert(from).second) return;
      awaited.erase(from);
      add_agent_report(m, agents, rejects_);
    });
    if (awaited.empty() || Clock::now() > deadline) break;
    wake_.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
  }
  if (!awaited.empty())
    spdlog::warn("{} agent(s) sent no report of their rejected samples within {} s", awaited.size(),
                 opt_.loss_timeout_s);
  auto all = rejects_.by_cause();
  for (const auto& [cause, n] : agents) all[cause] += n;
  return all;
}

void SimNode::finish(EndReason why) {
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  msg::RunStatus st;
  st.tick(world_.tick());
  st.phase(static_cast<std::uint8_t>(run::Phase::finished));
  status_out_->write(st);
  // The leaders' samples of the last ticks, for the phase timeline and the
  // claims: lockstep waits for every one (a loaded machine delivers late);
  // realtime leaders skip ticks, so there is nothing to wait for but a moment.
  const Tick last = world_.tick();
  const Tick from = last > RunRecorder::kLag ? last - RunRecorder::kLag : 0;
  const auto deadline = std::chrono::time_point_cast<Clock::duration>(
      Clock::now() + std::chrono::duration<double>(opt_.loss_timeout_s));
  if (opt_.mode == run::Mode::lockstep && why != EndReason::interrupted && last > 0) {
    for (drain_side_channels(); !samples_in(from, last - 1); drain_side_channels()) {
      if (Clock::now() > deadline) {
        spdlog::warn("the leaders' samples of ticks {}-{} are not all in after {} s", from,
                     last - 1, opt_.loss_timeout_s);
        break;
      }
      wake_.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
    }
  } else {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    drain_side_channels();
  }
  recorder_.flush();

  json report = recorder_.report(world_, hash_, run::to_string(opt_.mode), why);
  const double ticks = static_cast<double>(world_.tick());
  report["wall_clock"] = {
      {"seconds", wall},
      {"startup_seconds", std::chrono::duration<double>(started_ - created_).count()},
      {"ticks_per_second", wall > 0 ? ticks / wall : 0.0},
      {"target_rate_hz", opt_.mode == run::Mode::realtime ? json(opt_.rate_hz) : json(nullptr)},
      {"held_commands", held_},
      {"late_commands", late_},
      {"late_samples", recorder_.late()},
      {"commands_expected", static_cast<std::uint64_t>(ticks) * world_.states().size()}};
  report["wall_clock"]["loop_latency_us"] = latency_summary(latency_us_);
  if (watchdog_) watchdog_->run_over(world_.tick());
  report["wall_clock"]["watchdog"] = watchdog_ ? watchdog_->report() : json(nullptr);
  json robots = json::object();
  for (const auto& [id, p] : robot_process_) robots[std::to_string(id)] = p;
  json rejected = json::object();
  for (const auto& [cause, n] : run_rejects(why != EndReason::interrupted)) rejected[cause] = n;
  report["meta"] = {{"date", utc_now()},
                    {"runner", "dds"},
                    {"run_id", opt_.run_id},
                    {"domain", opt_.dds.domain},
                    {"simulator", {{"pid", getpid()}, {"participant", part_->guid()}}},
                    {"processes", processes_},
                    {"robots", robots},
                    {"rejected_samples", rejected}};
  recorder_.write(opt_.out_dir, world_, report);
  spdlog::info("run over ({}) after {} ticks; report in {}", to_string(why), world_.tick(),
               opt_.out_dir + "/report.json");
  std::printf("done: %s after %llu ticks, %zu/%zu arrived, %llu collisions\n", to_string(why),
              static_cast<unsigned long long>(world_.tick()), world_.arrived_count(),
              world_.states().size(), static_cast<unsigned long long>(world_.metrics().collisions));
  std::fflush(stdout);
}

}  // namespace shoal
