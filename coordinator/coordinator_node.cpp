#include "coordinator_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "control/drive.h"
#include "scenario_wait.h"
#include "stamp_choice.h"
#include "topics.h"
#include "wire_limits.h"

namespace shoal {

using Clock = std::chrono::steady_clock;
namespace tp = topics;

CoordinatorNode::CoordinatorNode(CoordinatorOptions o) : opt_(std::move(o)) {
  DdsOptions d = opt_.dds;
  if (d.name.empty()) d.name = "shoal-coordinator";
  part_ = std::make_unique<Participant>(d);
  control_.listen(*part_, opt_.run, &wake_);
}

// The run's endpoints, once its Scenario says which run it is.
void CoordinatorNode::join(const std::string& run) {
  const tp::RunPartitions parts(run);
  control_.join(*part_, parts, &wake_);
  groups_in_ = part_->reader<msg::GroupInfo>(tp::kGroupInfo, parts.global(), "info_reader", &wake_);
  // A restarted coordinator hears what its predecessor published (transient local).
  inherited_in_ =
      part_->reader<msg::Arbitration>(tp::kArbitration, parts.global(), "info_reader", &wake_);
  arbitration_out_ =
      part_->writer<msg::Arbitration>(tp::kArbitration, parts.global(), "info_writer");
  tick_out_ =
      part_->writer<msg::CoordinatorTick>(tp::kCoordinatorTick, parts.global(), "info_writer");
}

CoordinatorNode::~CoordinatorNode() {
  tick_out_.reset();
  arbitration_out_.reset();
  control_.ready_out.reset();
  part_.reset();
}

void CoordinatorNode::receive_scenario() {
  scenario_ =
      wait_for_scenario(*control_.scenario_in, wake_,
                        {opt_.scenario_wait_s, static_cast<int>(opt_.dds.domain), opt_.run}, stop_);
  if (!scenario_) return;
  join(scenario_->run_id);
  const Scenario& s = scenario_->scenario;
  ctx_ = wire_context(s, &rejects_);
  arbiter_.emplace(claim_params(s), arbiter_params(s));
  spdlog::info("scenario {} ({}): {} troops, run {}", s.name, scenario_->hash, s.troops.size(),
               scenario_->run_id);
}

void CoordinatorNode::publish_ready() {
  // Wired to every leader's GroupInfo and to every reader of its answers
  // before Ready (wiring.h): the simulator and the agents count on it from tick 0.
  if (const std::size_t n = opt_.agents) {
    // With two troops (coordinator: on) neither the agents nor the simulator read
    // Arbitration, and only the simulator reads the ticks.
    const std::size_t readers = has_clusters(scenario_->scenario) ? n + 1 : 0;
    const auto failing =
        wait_matched({at_least("group info reader", groups_in_.get(), opt_.global_writers),
                      at_least("arbitration writer", arbitration_out_.get(), readers + 1),
                      at_least("tick writer", tick_out_.get(), std::max<std::size_t>(readers, 1))},
                     wake_, opt_.scenario_wait_s, stop_);
    for (const auto& f : failing)
      spdlog::warn("not matched after {} s: {}; Ready anyway", opt_.scenario_wait_s, f);
  }
  control_.ready_out->write(run::make_ready(part_->guid(), scenario_->run_id, "coordinator"));
}

std::vector<TroopId> CoordinatorNode::live_troops(Tick stamp) const {
  return shoal::live_troops(scenario_->scenario, lost_at_, stamp, silent_);
}

void CoordinatorNode::drain() {
  control_.status_in->take([&](const msg::RunStatus& m) {
    if (m.lost().size() > wire::kMaxLost || m.phase() > 3) {
      rejects_.reject("run_status", "out of bounds");
      return;
    }
    phase_ = static_cast<run::Phase>(m.phase());
    status_tick_ = std::max(status_tick_, m.tick());
    for (const auto& l : m.lost()) {
      lost_at_.emplace(l.robot_id(), l.tick());
      if (l.silent()) silent_.insert(l.robot_id());
    }
  });
  groups_in_->take([&](const msg::GroupInfo& m) {
    if (auto g = from_msg(m, ctx_); g && (!next_ || g->tick >= *next_))
      samples_[g->tick][g->troop] = *g;
  });
  // Only before the first tick of its own: what a predecessor decided.
  if (!next_) {
    std::map<std::uint32_t, StampedArbitration> last;
    inherited_in_->take([&](const msg::Arbitration& m) {
      if (auto a = from_msg(m, ctx_)) last[a->arbitration.cluster] = *a;
    });
    if (!last.empty()) {
      std::vector<Arbitration> in_force;
      Tick stamp = 0;
      for (const auto& [c, a] : last) stamp = std::max(stamp, a.stamp);
      for (const auto& [c, a] : last)
        if (a.stamp == stamp) in_force.push_back(a.arbitration);
      spdlog::info("inherited {} arbitration(s) of tick {}", in_force.size(), stamp);
      arbiter_->inherit(in_force);
      next_ = stamp + 1;
    }
  }
}

bool CoordinatorNode::try_step() {
  if (samples_.empty()) return false;
  // A fresh coordinator starts from the newest tick it has heard anything of.
  if (!next_) next_ = samples_.rbegin()->first;
  if (!samples_.count(*next_)) {
    // Ticks it has missed (realtime, or a restart) are gone: go on from the newest.
    if (samples_.rbegin()->first > *next_ + 1) next_ = samples_.rbegin()->first;
    return false;
  }
  StampChoiceInput in{
      {}, *next_, status_tick_, scenario_->mode == run::Mode::realtime, [&](Tick s) {
        return live_troops(s);
      }};
  for (const auto& [stamp, by_troop] : samples_)
    for (const auto& [t, g] : by_troop) in.heard[stamp].insert(t);
  const auto stamp = stamp_to_arbitrate(in);
  if (!stamp) return false;
  if (*stamp != *next_)
    spdlog::info("ticks {}-{} lack a troop's GroupInfo and tick {} is complete: answering {}",
                 *next_, *stamp - 1, *stamp, *stamp);
  next_ = *stamp;
  const auto it = samples_.find(*next_);
  const std::vector<TroopId> live = live_troops(*next_);
  std::vector<GroupInfo> groups;
  for (const auto& [t, g] : it->second) groups.push_back(g);
  if (!arbiter_->update(*next_, groups, live)) return false;  // a live troop's sample missing
  for (const Arbitration& a : arbiter_->current()) arbitration_out_->write(to_msg(a, *next_));
  // Then the mark that this stamp is answered: leaders wait for it, and the
  // simulator tells a live coordinator from a lost one by it.
  msg::CoordinatorTick done;
  done.stamp(*next_);
  done.arbitrations(static_cast<std::uint32_t>(arbiter_->current().size()));
  tick_out_->write(done);
  last_answer_ = done;
  last_answer_at_ = Clock::now();
  samples_.erase(samples_.begin(), std::next(it));
  ++*next_;
  return true;
}

Round CoordinatorNode::round() {
  drain();
  if (run_over(phase_, rejects_)) return {false, 0};
  Round done;
  while (try_step()) done.progressed = true;
  // Nothing new to answer: its last answer again, so that the simulator
  // hears it is alive (simulator/coordinator_silence.h).
  const auto now = Clock::now();
  if (last_answer_ &&
      now - last_answer_at_ > std::chrono::duration<double>(run::kCoordinatorBeaconSeconds)) {
    tick_out_->write(*last_answer_);
    last_answer_at_ = now;
  }
  return done;
}

int CoordinatorNode::run() {
  receive_scenario();
  if (stop_) return 0;
  publish_ready();
  return run_rounds(wake_, stop_, {opt_.idle_timeout_s, opt_.scenario_wait_s, "no new tick"},
                    [this] { return round(); });
}

}  // namespace shoal
