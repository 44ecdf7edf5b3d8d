#include "sim_node.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "coordinator_silence.h"
#include "method/arbitration.h"
#include "topics.h"
#include "wire_limits.h"

namespace shoal {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace tp = topics;
using eprosima::fastdds::dds::SampleInfo;

namespace {
std::chrono::duration<double> seconds(double s) {
  return std::chrono::duration<double>(s);
}
}  // namespace

SimNode::SimNode(SimOptions o, Scenario s, std::string scenario_text)
    : opt_(std::move(o)),
      scenario_(std::move(s)),
      text_(std::move(scenario_text)),
      hash_(fnv1a64_hex(text_)),
      world_(World::from_scenario(scenario_)),
      recorder_(scenario_) {
  ctx_ = wire_context(scenario_, &rejects_);
  if (opt_.mode == run::Mode::realtime)
    watchdog_.emplace(scenario_.command_watchdog, 1.0 / opt_.rate_hz);
  created_ = Clock::now();
  DdsOptions d = opt_.dds;
  if (d.name.empty()) d.name = "shoal-sim";
  part_ = std::make_unique<Participant>(d);
  const tp::RunPartitions parts(opt_.run_id);
  scenario_out_ = part_->writer<msg::ScenarioText>(tp::kScenario, parts.control(), "run_writer");
  status_out_ = part_->writer<msg::RunStatus>(tp::kRunStatus, parts.control(), "run_writer");
  for (const auto& t : scenario_.troops)
    state_out_[t.id] =
        part_->writer<msg::RobotState>(tp::kRobotState, parts.troop(t.id), "state_writer");
  commands_in_ = part_->reader<msg::WheelCommand>(tp::kWheelCommand, parts.actuation(),
                                                  "command_reader", &wake_);
  ready_in_ = part_->reader<msg::Ready>(tp::kReady, parts.control(), "run_reader", &wake_);
  reports_in_ =
      part_->reader<msg::AgentReport>(tp::kAgentReport, parts.control(), "run_reader", &wake_);
  local_in_ =
      part_->reader<msg::LocalInfo>(tp::kLocalInfo, parts.any_troop(), "info_reader", &wake_);
  // Every leader's claim, for the report's claim checks.
  group_in_ = part_->reader<msg::GroupInfo>(tp::kGroupInfo, parts.global(), "info_reader", &wake_);
  if (has_clusters(scenario_))
    arbitration_in_ =
        part_->reader<msg::Arbitration>(tp::kArbitration, parts.global(), "info_reader", &wake_);
  if (opt_.coordinator)
    coordinator_tick_in_ = part_->reader<msg::CoordinatorTick>(tp::kCoordinatorTick, parts.global(),
                                                               "info_reader", &wake_);
}

SimNode::~SimNode() {
  state_out_.clear();
  part_.reset();
}

bool SimNode::wait_for_ready() {
  std::set<RobotId> missing;
  for (RobotId id : scenario_.all_robots()) missing.insert(id);
  bool coordinator_missing = opt_.coordinator;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(seconds(opt_.ready_timeout_s));
  while ((!missing.empty() || coordinator_missing) && !stop_) {
    ready_in_->take_with_info([&](const msg::Ready& m, const SampleInfo& info) {
      if (m.run_id().to_string() != opt_.run_id || m.robots().size() > wire::kMaxReadyRobots)
        return;
      json p{{"participant", m.participant().to_string()},
             {"pid", m.pid()},
             {"role", m.role().to_string()},
             {"robots", m.robots()}};
      processes_.push_back(p);
      if (m.role().to_string() == "coordinator") coordinator_missing = false;
      for (std::uint32_t id : m.robots()) {
        if (!scenario_.troop_of(id)) continue;
        if (!binding_.bind(id, info.sample_identity.writer_guid().guidPrefix)) {
          rejects_.reject(tp::kReady, "a robot another participant announced first");
          continue;
        }
        robot_process_[id] = {{"pid", m.pid()}, {"participant", m.participant().to_string()}};
        missing.erase(id);
      }
    });
    if (missing.empty() && !coordinator_missing) break;
    if (Clock::now() > deadline) {
      std::string list;
      for (RobotId id : missing) list += (list.empty() ? "" : ", ") + std::to_string(id);
      if (!missing.empty())
        spdlog::error("no agent became Ready within {} s for robot(s) {}", opt_.ready_timeout_s,
                      list);
      if (coordinator_missing)
        spdlog::error("no shoal-coordinator became Ready within {} s", opt_.ready_timeout_s);
      return false;
    }
    wake_.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(200)));
  }
  return !stop_ && matched_with_agents(deadline);
}

// An agent is Ready once it hears this simulator; the other way round is
// checked here: every agent process's command writer is matched by our
// reader, and each troop's state writer by every process hosting that troop;
// the GroupInfo and Arbitration writers that exist before Ready (wiring.h).
// A reliable reader drops what comes from a writer it has not matched yet.
bool SimNode::matched_with_agents(Clock::time_point deadline) {
  std::map<TroopId, std::set<std::string>> hosts;  // troop -> participants hosting it
  std::set<std::string> agents, global_writers;
  for (const auto& p : processes_) {
    if (p["role"] != "agent") continue;
    const auto participant = p["participant"].get<std::string>();
    agents.insert(participant);
    const auto robots = p["robots"].get<std::vector<RobotId>>();
    if (writes_global_from_start(scenario_, robots)) global_writers.insert(participant);
    for (RobotId id : robots)
      if (const TroopSpec* t = scenario_.troop_of(id)) hosts[t->id].insert(participant);
  }
  const std::size_t n = agents.size(), g = global_writers.size();
  const std::size_t c = opt_.coordinator ? 1 : 0;
  std::vector<MatchCheck> checks = {at_least("command reader", commands_in_.get(), n),
                                    at_least("local info reader", local_in_.get(), n),
                                    at_least("group info reader", group_in_.get(), g)};
  if (arbitration_in_)
    checks.push_back(at_least("arbitration reader", arbitration_in_.get(), g + c));
  if (coordinator_tick_in_)
    checks.push_back(at_least("coordinator tick reader", coordinator_tick_in_.get(), c));
  for (const auto& [t, h] : hosts)
    checks.push_back(
        at_least("troop " + std::to_string(t) + " state writer", state_out_.at(t).get(), h.size()));
  const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
  const auto failing = wait_matched(checks, wake_, std::max(0.0, left), stop_);
  if (stop_) return false;
  if (failing.empty()) return true;
  std::string list;
  for (const auto& f : failing) list += (list.empty() ? "" : ", ") + f;
  spdlog::error("every agent is Ready, but not all are matched with the simulator within {} s: {}",
                opt_.ready_timeout_s, list);
  return false;
}

RobotState SimNode::tracked(std::size_t i) const {
  const RobotState& now = world_.states()[i];
  auto it = opt_.tracking_delay.find(now.id);
  if (it == opt_.tracking_delay.end() || it->second == 0) return now;
  // The camera reports robot i as it was `delay` ticks ago, stamped now.
  const std::size_t back = std::min<std::size_t>(it->second, history_.size() - 1);
  RobotState old = history_[history_.size() - 1 - back][i];
  old.tick = now.tick;
  old.arrived = now.arrived;
  old.lost = now.lost;
  return old;
}

msg::RunStatus SimNode::status_of_tick() const {
  msg::RunStatus st;
  st.tick(world_.tick());
  st.phase(static_cast<std::uint8_t>(run::Phase::running));
  for (std::size_t i = 0; i < world_.states().size(); ++i)
    if (const auto& lt = world_.tallies()[i].lost_tick) {
      msg::LostRobot l;
      l.robot_id(world_.states()[i].id);
      l.tick(*lt);
      l.at().x(world_.states()[i].pose.x);
      l.at().y(world_.states()[i].pose.y);
      l.silent(silent_.count(i) > 0);
      st.lost().push_back(l);
    }
  st.coordinator(to_wire(coordinator_));
  st.coordinator_lost(coordinator_lost_);
  return st;
}

// The coordinator is lost from tick k on when it falls silent for half the
// loss timeout (coordinator_silence.h): RunStatus(k) again says so, and the
// leaders waiting on it go on with their own fallback (before any robot is lost).
void SimNode::check_coordinator() {
  if (!coordinator_tick_in_) return;
  coordinator_tick_in_->take([&](const msg::CoordinatorTick& m) {
    coordinator_heard_ = Clock::now();
    if (!coordinator_stamp_ || m.stamp() > *coordinator_stamp_) {
      coordinator_stamp_ = m.stamp();
      coordinator_answered_ = coordinator_heard_;
    }
  });
  const Tick k = world_.tick();
  if (coordinator_ != CoordinatorState::live) return;
  CoordinatorSilence c;
  c.tick = k;
  c.answered = coordinator_stamp_;
  c.answered_at = coordinator_answered_;
  c.heard_at = coordinator_heard_;
  c.limit_s = opt_.loss_timeout_s / 2;
  // Silence counts from when the oldest unanswered stamp s became answerable:
  // tick s + 1 went out once every leader had published its GroupInfo of s.
  // Counted from the last answer instead, one slow tick of the swarm (a loaded
  // machine) would make a live coordinator look lost.
  const Tick unanswered = coordinator_stamp_ ? *coordinator_stamp_ + 1 : 0;
  if (auto at = published_at_.find(unanswered + 1); at != published_at_.end())
    c.answerable_at = at->second;
  if (!coordinator_silent(c, Clock::now())) return;
  coordinator_ = CoordinatorState::lost;
  coordinator_lost_ = k;
  spdlog::warn("coordinator lost at tick {}: silent for {} s (newest answer: {})", k,
               opt_.loss_timeout_s / 2,
               coordinator_stamp_ ? "tick " + std::to_string(*coordinator_stamp_) : "none");
  recorder_.coordinator_lost(k);
  status_out_->write(status_of_tick());
}

void SimNode::publish_tick() {
  const msg::RunStatus st = status_of_tick();
  // The loop's clock starts before the first state of the tick goes out.
  published_at_[world_.tick()] = Clock::now();
  if (published_at_.size() > 64) published_at_.erase(published_at_.begin());
  // RunStatus(k) goes first: a leader learns who is lost at k before it uses k.
  status_out_->write(st);
  for (std::size_t i = 0; i < world_.states().size(); ++i) {
    const RobotState s = tracked(i);
    state_out_.at(s.troop)->write(to_msg(s));
  }
}

std::size_t SimNode::take_commands(std::map<std::size_t, WheelCommand>& into) {
  const Tick k = world_.tick();
  std::size_t fresh = 0;
  commands_in_->take_with_info([&](const msg::WheelCommand& m, const SampleInfo& info) {
    const auto c = from_msg(m, ctx_);
    if (!c) return;
    if (!binding_.allows(c->id, info.sample_identity.writer_guid().guidPrefix))
      return rejects_.reject(tp::kWheelCommand,
                             "not from the robot's agent (its Ready's participant)");
    const std::size_t i = world_.index_of(c->id);
    if (world_.states()[i].lost) return;  // a lost robot is no longer heard
    last_heard_[i] = Clock::now();
    if (c->tick < k) ++late_;  // its step is past: it can only be held over
    // Every command counts, late ones too, so a slow tail is not dropped from p99.
    if (auto at = published_at_.find(c->tick); at != published_at_.end())
      latency_us_.push_back(
          std::chrono::duration<double, std::micro>(last_heard_[i] - at->second).count());
    auto it = into.find(i);
    if (c->tick == k && (it == into.end() || it->second.tick != k)) ++fresh;
    if (it == into.end() || it->second.tick <= c->tick) into[i] = *c;
  });
  return fresh;
}

void SimNode::drain_side_channels() {
  local_in_->take([&](const msg::LocalInfo& m) {
    if (const auto l = from_msg(m, ctx_)) recorder_.observe(*l);
  });
  group_in_->take([&](const msg::GroupInfo& m) {
    if (const auto g = from_msg(m, ctx_)) recorder_.observe(*g);
  });
  if (arbitration_in_)
    arbitration_in_->take([&](const msg::Arbitration& m) {
      if (const auto a = from_msg(m, ctx_))
        recorder_.observe(a->arbitration, a->stamp,
                          a->decided_by == 0 ? "coordinator" : "fallback");
    });
}

std::vector<TroopId> SimNode::publishers_at(Tick j) const {
  std::map<RobotId, Tick> lost_at;
  std::set<RobotId> silent;
  for (std::size_t i = 0; i < world_.states().size(); ++i)
    if (const auto& lt = world_.tallies()[i].lost_tick) {
      lost_at[world_.states()[i].id] = *lt;
      if (silent_.count(i)) silent.insert(world_.states()[i].id);
    }
  return live_troops(scenario_, lost_at, j, silent);
}

bool SimNode::samples_in(Tick from, Tick to) const {
  for (Tick j = from; j <= to; ++j)
    if (!recorder_.holds(j, publishers_at(j))) return false;
  return true;
}

// Lockstep steps tick k once every live robot's command of k is in, and the
// leaders' samples of k - kLag too: the recorder takes those in at the next
// record, and the report must not depend on when a sample came.
void SimNode::lockstep_tick() {
  const Tick k = world_.tick();
  publish_tick();
  const auto deadline = Clock::now() + seconds(opt_.loss_timeout_s);
  const Tick lag = RunRecorder::kLag;
  // Robots still to answer k: counted down as their commands come in, so that
  // a wake-up per command costs what the command brings, not a pass over all.
  std::size_t due = 0;
  for (std::size_t i = 0; i < world_.states().size(); ++i) {
    if (world_.states()[i].lost) continue;
    auto it = pending_.find(i);
    if (it == pending_.end() || it->second.tick != k) ++due;
  }
  for (;;) {
    due -= std::min(due, take_commands(pending_));
    drain_side_channels();
    check_coordinator();
    if (stop_ || (due == 0 && (k < lag || samples_in(k - lag, k - lag)))) break;
    if (Clock::now() > deadline) {
      check_coordinator();
      if (due == 0)
        spdlog::warn(
            "the leaders' samples of tick {} are not all in after {} s: the report goes "
            "on without them",
            k - lag, opt_.loss_timeout_s);
      for (std::size_t i = 0; i < world_.states().size(); ++i) {
        if (world_.states()[i].lost) continue;
        if (auto it = pending_.find(i); it != pending_.end() && it->second.tick == k) continue;
        spdlog::warn("robot {} lost at tick {}: no command within {} s", world_.states()[i].id, k,
                     opt_.loss_timeout_s);
        world_.mark_lost(i);
        silent_.insert(i);
      }
      break;
    }
    const Clock::time_point soon = Clock::now() + std::chrono::milliseconds(100);
    wake_.wait_until(deadline < soon ? std::chrono::time_point_cast<Clock::duration>(deadline)
                                     : soon);
  }
  for (const auto& [i, c] : pending_)
    if (c.tick == k) world_.set_command(i, c);
}

void SimNode::realtime_tick(Clock::time_point deadline) {
  const Tick k = world_.tick();
  publish_tick();
  while (Clock::now() < deadline && !stop_) {
    take_commands(pending_);
    drain_side_channels();
    check_coordinator();
    wake_.wait_until(deadline);
  }
  take_commands(pending_);
  const auto now = Clock::now();
  for (std::size_t i = 0; i < world_.states().size(); ++i) {
    if (world_.states()[i].lost) continue;
    auto it = pending_.find(i);
    // The step k -> k+1 applies the newest command stamped <= k; none for k: held.
    const bool have = it != pending_.end() && it->second.tick <= k;
    if (!watchdog_->allows(world_.states()[i].id, k,
                           have ? std::optional<Tick>(it->second.tick) : std::nullopt)) {
      world_.set_command(i, WheelCommand{world_.states()[i].id, k, {}, false});  // stopped
    } else if (have) {
      if (it->second.tick < k) ++held_;
      world_.set_command(i, it->second);
    } else {
      ++held_;
    }
    auto heard = last_heard_.find(i);
    const auto since = heard == last_heard_.end() ? now - started_ : now - heard->second;
    if (since > seconds(opt_.loss_timeout_s)) {
      spdlog::warn("robot {} lost at tick {}: silent for {} s", world_.states()[i].id, k,
                   opt_.loss_timeout_s);
      world_.mark_lost(i);
      silent_.insert(i);
      watchdog_->lost(world_.states()[i].id, k);
    }
  }
}

int SimNode::run() {
  std::filesystem::create_directories(opt_.out_dir);
  scenario_out_->write(
      run::make_scenario_text(scenario_.name, text_, opt_.mode, opt_.rate_hz, opt_.run_id));
  spdlog::info("scenario {} ({} robots, hash {}), {} mode, domain {}", scenario_.name,
               world_.states().size(), hash_, run::to_string(opt_.mode), opt_.dds.domain);
  if (!wait_for_ready()) {
    msg::RunStatus st;
    st.phase(static_cast<std::uint8_t>(run::Phase::failed));
    status_out_->write(st);
    return 3;
  }
  std::printf("ready: %zu robots in %zu processes\n", world_.states().size(), processes_.size());
  std::fflush(stdout);
  started_ = last_progress_ = coordinator_heard_ = coordinator_answered_ = Clock::now();
  if (opt_.coordinator) coordinator_ = CoordinatorState::live;
  const auto period = seconds(1.0 / opt_.rate_hz);
  const Tick limit = static_cast<Tick>(scenario_.time_limit / scenario_.dt);
  auto record = [&] {
    recorder_.record(world_);
    history_.push_back(world_.states());
    if (history_.size() > 64) history_.erase(history_.begin());
  };
  record();
  EndReason why = EndReason::time_limit;
  while (true) {
    if (stop_) {
      why = EndReason::interrupted;
      break;
    }
    if (world_.all_settled()) {
      const bool any_arrived = world_.arrived_count() > 0;
      why = any_arrived ? EndReason::all_settled : EndReason::agents_gone;
      break;
    }
    if (world_.tick() >= limit) {
      why = EndReason::time_limit;
      break;
    }
    declare_losses();
    if (opt_.mode == run::Mode::lockstep)
      lockstep_tick();
    else
      realtime_tick(started_ + std::chrono::duration_cast<Clock::duration>(
                                   period * static_cast<double>(world_.tick() + 1)));
    world_.step();
    record();
    print_marks();
    const auto now = Clock::now();
    if (now - last_progress_ > seconds(opt_.progress_every_s)) {
      last_progress_ = now;
      std::size_t lost = 0;
      for (const auto& s : world_.states()) lost += s.lost;
      std::printf("tick %llu  t=%.1fs  arrived %zu/%zu  lost %zu  collisions %llu\n",
                  static_cast<unsigned long long>(world_.tick()), world_.time(),
                  world_.arrived_count(), world_.states().size(), lost,
                  static_cast<unsigned long long>(world_.metrics().collisions));
      std::fflush(stdout);
    }
  }
  finish(why);
  return 0;
}

// --lose ROBOT@TICK: lost at TICK as a silent robot is (World::mark_lost), but
// before RunStatus(TICK) and RobotState(TICK) go out, so that which tick every
// robot first hears of it does not depend on timing. Its agent sees itself
// lost in RobotState(TICK) and stops computing, as after a timeout loss.
void SimNode::declare_losses() {
  const Tick k = world_.tick();
  for (const run::Loss& l : opt_.losses) {
    const std::size_t i = world_.index_of(l.robot);
    if (l.tick != k || world_.states()[i].lost) continue;
    spdlog::warn("robot {} lost at tick {}: --lose", l.robot, k);
    world_.mark_lost(i);
    if (watchdog_) watchdog_->lost(l.robot, k);
    std::printf("lose: robot %u declared lost at tick %llu\n", static_cast<unsigned>(l.robot),
                static_cast<unsigned long long>(k));
    std::fflush(stdout);
  }
}

void SimNode::print_marks() {
  bool printed = false;
  std::erase_if(opt_.marks_s, [&](double m) {
    if (world_.time() + 1e-9 < m) return false;
    std::printf("mark: %.17g\n", m);
    printed = true;
    return true;
  });
  if (printed) std::fflush(stdout);
}

}  // namespace shoal
