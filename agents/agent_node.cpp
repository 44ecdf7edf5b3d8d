#include "agent_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "agent_report.h"
#include "method/input_book.h"
#include "participant_names.h"
#include "scenario/scenario_loader.h"
#include "scenario_wait.h"
#include "topics.h"
#include "wire_limits.h"
#include "world/recording.h"

namespace shoal {

using Clock = std::chrono::steady_clock;
namespace tp = topics;

struct AgentNode::Robot {
  Robot(const Scenario& s, RobotId id) : brain(s, id), book(s) {}
  TroopBrain brain;
  InputBook book;            ///< samples filed by tick: a peer may publish k before we used k-1
  std::optional<Tick> next;  ///< the tick this robot computes next
  bool retired = false;      ///< lost: it computes nothing more
};

// A troop's partition as this process sees it: its readers and writer, and
// the hosted robots the troop's samples are filed for.
struct AgentNode::TroopLink {
  std::shared_ptr<Reader<msg::RobotState>> states_in;
  std::shared_ptr<Reader<msg::LocalInfo>> local_in;
  std::unique_ptr<Writer<msg::LocalInfo>> local_out;
  std::vector<Robot*> robots;
};

AgentNode::AgentNode(AgentOptions o) : opt_(std::move(o)) {
  if (opt_.robots.empty())
    throw AgentUsageError("no robot to host: give --robot ID or --robots LIST");
  join_domain();
}

void AgentNode::join_domain() {
  DdsOptions d = opt_.dds;
  if (d.name.empty()) d.name = agent_participant_name(opt_.robots);
  part_ = std::make_unique<Participant>(d);
  ++joins_;
  control_.listen(*part_, opt_.run, &wake_);
}

bool AgentNode::rejoin_needed() const {
  return joins_ < kMaxJoins && !part_->dead_handshakes().empty();
}

// Everything this process made goes with the participant, and the peers drop
// it; the new participant's handshakes start afresh, after the others'.
void AgentNode::rejoin() {
  spdlog::warn(rejoin_warning(part_->dead_handshakes(), joins_ + 1));
  troops_.clear();
  robots_.clear();
  groups_in_.reset();
  group_out_.reset();
  command_out_.reset();
  arbitration_in_.reset();
  coordinator_tick_in_.reset();
  arbitration_out_.reset();
  control_.ready_out.reset();
  report_out_.reset();
  control_.status_in.reset();
  control_.scenario_in.reset();
  scenario_.reset();
  parts_.reset();
  part_.reset();
  const double wait_s = rejoin_pause_s();
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(wait_s));
  while (!stop_ && Clock::now() < until) wake_.wait_until(until);
  join_domain();
}

AgentNode::~AgentNode() {
  troops_.clear();
  robots_.clear();
  group_out_.reset();
  command_out_.reset();
  arbitration_out_.reset();
  control_.ready_out.reset();
  report_out_.reset();
  part_.reset();
}

void AgentNode::receive_scenario() {
  ScenarioWait w;
  w.wait_s = opt_.scenario_wait_s;
  w.domain = static_cast<int>(opt_.dds.domain);
  w.run = opt_.run;
  w.give_up = [this] { return rejoin_needed(); };
  scenario_ = wait_for_scenario(*control_.scenario_in, wake_, w, stop_);
  if (!scenario_) return;
  parts_.emplace(scenario_->run_id);
  control_.join(*part_, *parts_, &wake_);
  report_out_ = part_->writer<msg::AgentReport>(tp::kAgentReport, parts_->control(), "run_writer");
  if (!opt_.scenario_file.empty()) {
    const std::string mine = fnv1a64_hex(read_text_file(opt_.scenario_file));
    if (mine != scenario_->hash)
      throw AgentUsageError("--scenario " + opt_.scenario_file + " (hash " + mine +
                            ") is not the scenario the simulator runs (" +
                            scenario_->scenario.name + ", hash " + scenario_->hash + ")");
  }
  spdlog::info("scenario {} ({}), mode {}, run {}", scenario_->scenario.name, scenario_->hash,
               run::to_string(scenario_->mode), scenario_->run_id);
}

void AgentNode::build_robots() {
  const Scenario& s = scenario_->scenario;
  ctx_ = wire_context(s, &rejects_);
  for (RobotId id : opt_.robots) {
    if (!s.troop_of(id))
      throw AgentUsageError("robot " + std::to_string(id) + " is not in scenario " + s.name);
    robots_.push_back(std::make_unique<Robot>(s, id));
    const TroopId t = robots_.back()->brain.troop();
    auto& link = troops_[t];
    if (!link) {
      link = std::make_unique<TroopLink>();
      const std::string troop = parts_->troop(t);
      link->states_in =
          part_->reader<msg::RobotState>(tp::kRobotState, troop, "state_reader", &wake_);
      link->local_in = part_->reader<msg::LocalInfo>(tp::kLocalInfo, troop, "info_reader", &wake_);
      link->local_out = part_->writer<msg::LocalInfo>(tp::kLocalInfo, troop, "info_writer");
    }
    link->robots.push_back(robots_.back().get());
  }
  if (s.troops.size() > 1)
    groups_in_ =
        part_->reader<msg::GroupInfo>(tp::kGroupInfo, parts_->global(), "info_reader", &wake_);
  command_out_ =
      part_->writer<msg::WheelCommand>(tp::kWheelCommand, parts_->actuation(), "command_writer");
  if (has_clusters(s)) {
    arbitration_in_ =
        part_->reader<msg::Arbitration>(tp::kArbitration, parts_->global(), "info_reader", &wake_);
    coordinator_tick_in_ = part_->reader<msg::CoordinatorTick>(
        tp::kCoordinatorTick, parts_->global(), "info_reader", &wake_);
  }
  // Before Ready for a leader and its successor (wiring.h, kStandingLeaders):
  // a writer made mid-run is matched by every process only seconds later.
  if (writes_global_from_start(s, opt_.robots)) make_global_writers();
}

void AgentNode::make_global_writers() {
  if (group_out_) return;
  group_out_ = part_->writer<msg::GroupInfo>(tp::kGroupInfo, parts_->global(), "info_writer");
  if (has_clusters(scenario_->scenario))
    arbitration_out_ =
        part_->writer<msg::Arbitration>(tp::kArbitration, parts_->global(), "info_writer");
}

// What this process must be matched with before it says Ready (wiring.h):
// the simulator's endpoints always; with the run's layout known, every peer
// whose samples a tick waits for and every reader of what it writes.
std::vector<MatchCheck> AgentNode::wiring() const {
  const Scenario& s = scenario_->scenario;
  const Peers& p = opt_.peers;
  const std::size_t c = p.coordinator ? 1 : 0;
  std::vector<MatchCheck> checks = {at_least("command writer", command_out_.get(), 1),
                                    at_least("run status reader", control_.status_in.get(), 1),
                                    at_least("agent report writer", report_out_.get(), 1)};
  for (const auto& [t, link] : troops_) {
    checks.push_back(
        at_least("troop " + std::to_string(t) + " state reader", link->states_in.get(), 1));
    if (p.agents == 0) continue;
    checks.push_back(at_least("troop " + std::to_string(t) + " local info reader",
                              link->local_in.get(), p.troop_hosts));
    checks.push_back(at_least("troop " + std::to_string(t) + " local info writer",
                              link->local_out.get(), p.troop_hosts + 1));
  }
  if (p.agents == 0) return checks;
  if (groups_in_)
    checks.push_back(at_least("group info reader", groups_in_.get(), p.global_writers));
  if (group_out_)
    checks.push_back(
        at_least("group info writer", group_out_.get(), p.agents * (s.troops.size() > 1) + 1 + c));
  if (arbitration_in_) {
    checks.push_back(at_least("arbitration reader", arbitration_in_.get(), p.global_writers + c));
    if (c) checks.push_back(at_least("coordinator tick reader", coordinator_tick_in_.get(), 1));
  }
  if (arbitration_out_)
    checks.push_back(at_least("arbitration writer", arbitration_out_.get(), p.agents + 1 + c));
  return checks;
}

// False when a dead handshake keeps it from being wired: then it joins again.
bool AgentNode::publish_ready() {
  bool dead_handshake = false;
  const auto failing = wait_matched(wiring(), wake_, opt_.scenario_wait_s, stop_,
                                    [&] { return dead_handshake = rejoin_needed(); });
  if (dead_handshake && !stop_) return false;
  if (!failing.empty()) {
    std::string list;
    for (const auto& f : failing) list += (list.empty() ? "" : ", ") + f;
    spdlog::warn("not matched after {} s: {}; Ready anyway", opt_.scenario_wait_s, list);
  }
  msg::Ready m = run::make_ready(part_->guid(), scenario_->run_id, "agent");
  for (RobotId id : opt_.robots) m.robots().push_back(id);
  control_.ready_out->write(m);
  return true;
}

// The simulator waits for this (bounded) before it writes the report; the
// sample must be acknowledged before the participant goes, or it goes with it.
void AgentNode::send_report() {
  report_out_->write(to_agent_report(part_->guid(), scenario_->run_id, rejects_.by_cause()));
  if (report_out_->raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) !=
      ReturnCode_t::RETCODE_OK)
    spdlog::warn("the simulator did not acknowledge this agent's report within 5 s");
}

void AgentNode::drain() {
  std::optional<Tick> status_tick;
  control_.status_in->take([&](const msg::RunStatus& m) {
    if (m.lost().size() > wire::kMaxLost || m.phase() > 3) {
      rejects_.reject("run_status", "out of bounds");
      return;
    }
    for (const auto& l : m.lost())
      if (!std::isfinite(l.at().x()) || !std::isfinite(l.at().y())) {
        rejects_.reject("run_status", "lost robot at a non-finite position");
        return;
      }
    phase_ = static_cast<run::Phase>(m.phase());
    if (phase_ == run::Phase::running) status_tick = std::max(status_tick.value_or(0), m.tick());
    for (const auto& l : m.lost()) {
      lost_at_.emplace(l.robot_id(), l.tick());
      wrecks_.emplace(l.robot_id(), Vec2(l.at().x(), l.at().y()));
      if (l.silent()) silent_.insert(l.robot_id());
    }
    if (const auto c = coordinator_from_wire(m.coordinator());
        c && coordinator_ != CoordinatorState::lost) {
      coordinator_ = *c;
      coordinator_lost_ = m.coordinator_lost();
    }
  });
  // The coordinator's own answers only (the leaders' fallback ones are for the record).
  std::vector<StampedArbitration> answers;
  std::vector<std::pair<Tick, std::size_t>> answered;  // stamp, answers written for it
  if (arbitration_in_) {
    arbitration_in_->take([&](const msg::Arbitration& m) {
      if (auto a = from_msg(m, ctx_); a && a->decided_by == 0) answers.push_back(*a);
    });
    coordinator_tick_in_->take([&](const msg::CoordinatorTick& m) {
      if (const auto mark = from_msg(m, ctx_)) answered.emplace_back(mark->stamp, mark->answers);
    });
  }
  for (auto& r : robots_) {
    if (status_tick) r->book.set_status(*status_tick, lost_at_, wrecks_, silent_);
    r->book.set_coordinator(coordinator_, coordinator_lost_);
    for (const auto& a : answers) r->book.add_arbitration(a.stamp, a.arbitration);
    for (const auto& [t, n] : answered) r->book.add_coordinator_tick(t, n);
  }
  for (auto& entry : troops_) {
    TroopLink* link = entry.second.get();
    link->states_in->take([&](const msg::RobotState& m) {
      const auto st = from_msg(m, ctx_);
      if (!st) return;
      for (Robot* r : link->robots)
        if (!r->next || st->tick >= *r->next) r->book.add(*st);
    });
    link->local_in->take([&](const msg::LocalInfo& m) {
      if (const auto l = from_msg(m, ctx_))
        for (Robot* r : link->robots) r->book.add(*l);
    });
  }
  if (groups_in_)
    groups_in_->take([&](const msg::GroupInfo& m) {
      if (auto g = from_msg(m, ctx_)) {
        const auto shared = std::make_shared<const GroupInfo>(std::move(*g));
        for (auto& r : robots_) r->book.add(shared);
      }
    });
}

bool AgentNode::try_step(Robot& r) {
  if (r.retired) return false;
  const bool lockstep = scenario_->mode == run::Mode::lockstep;
  // Lockstep: the next tick in order. Realtime: the newest one; older ones are stale.
  const auto k =
      lockstep ? (r.next ? r.next : r.book.oldest_state_tick()) : r.book.newest_state_tick();
  if (!k) return false;
  const auto obs = r.book.assemble(r.brain, *k, lockstep);
  if (!obs) return false;
  const RobotState& me =
      *std::find_if(obs->troop.begin(), obs->troop.end(),
                    [&](const RobotState& st) { return st.id == r.brain.self(); });
  if (me.lost) {
    spdlog::warn("robot {} was declared lost by the simulator; it stops computing", me.id);
    r.retired = true;
    return false;
  }
  const Decision d = r.brain.step(*obs);
  if (d.group && !group_out_) {
    spdlog::info("robot {} leads troop {} from tick {}: its GroupInfo writer is made now",
                 r.brain.self(), r.brain.troop(), *k);
    make_global_writers();
  }
  // With no coordinator live, the leader of the smallest troop of each cluster
  // publishes the decision its fallback obeys, for the record (and for a
  // coordinator that starts later to inherit).
  const bool coordinator_live = coordinator_ == CoordinatorState::live ||
                                (coordinator_ == CoordinatorState::lost && *k < coordinator_lost_);
  if (d.group && arbitration_out_ && !coordinator_live && *k > 0 && r.brain.arbitrations())
    for (const Arbitration& a : *r.brain.arbitrations())
      if (a.members().front() == r.brain.troop())
        arbitration_out_->write(to_msg(a, *k - 1, r.brain.troop()));
  if (d.local) troops_.at(r.brain.troop())->local_out->write(to_msg(*d.local));
  if (d.group) group_out_->write(to_msg(*d.group));
  command_out_->write(to_msg(d.command));
  r.next = *k + 1;
  r.book.forget_through(*k);
  return true;
}

Round AgentNode::round() {
  drain();
  if (run_over(phase_, rejects_)) {
    send_report();
    return {false, 0};
  }
  Round done;
  for (auto& r : robots_)
    while (try_step(*r)) done.progressed = true;
  if (std::all_of(robots_.begin(), robots_.end(), [](const auto& r) { return r->retired; })) {
    spdlog::warn("every robot of this agent is lost; exiting");
    done.exit = 1;
  }
  return done;
}

int AgentNode::run() {
  for (;;) {
    receive_scenario();
    if (stop_) return 0;
    if (scenario_) {
      build_robots();
      if (publish_ready()) break;
    }
    rejoin();
  }
  return run_rounds(wake_, stop_, {opt_.idle_timeout_s, opt_.scenario_wait_s, "no progress"},
                    [this] { return round(); });
}

}  // namespace shoal
