#include "in_process.h"

#include <chrono>
#include <ctime>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "method/cluster_order.h"
#include "method/input_book.h"
#include "method/troop_brain.h"

namespace shoal {
namespace {

template <class T>
T through_wire(const T& value, const WireContext& ctx) {
  auto back = from_msg(to_msg(value), ctx);
  if (!back) throw std::logic_error("a sample the core produced was rejected at the wire boundary");
  return *back;
}

// Every robot of a troop hears exactly the same samples (its troop's states
// and LocalInfo, every GroupInfo, RunStatus, the coordinator's answers), so
// one book per troop files them once instead of once per robot: with 2000
// robots, filing every state and GroupInfo for every robot cost more than
// all the brains.
struct Agent {
  Agent(const Scenario& s, RobotId id, InputBook& troop_book) : brain(s, id), book(troop_book) {}
  TroopBrain brain;
  InputBook& book;
};

}  // namespace

InProcessRun::InProcessRun(const Scenario& s, std::string scenario_hash, bool coordinator,
                           std::vector<run::Loss> losses)
    : s_(s),
      hash_(std::move(scenario_hash)),
      world_(World::from_scenario(s)),
      recorder_(s),
      coordinator_(coordinator),
      losses_(std::move(losses)) {
  ctx_ = wire_context(s_, &rejects_);
}

void InProcessRun::run() {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<TroopId, InputBook> books;
  for (const TroopSpec& t : s_.troops) books.try_emplace(t.id, s_);
  std::vector<std::unique_ptr<Agent>> agents;
  for (const auto& setup : world_.setups())
    agents.push_back(std::make_unique<Agent>(s_, setup.id, books.at(setup.troop)));
  std::optional<Arbiter> arbiter;
  if (coordinator_) {
    arbiter.emplace(claim_params(s_), arbiter_params(s_));
    for (auto& [t, book] : books) book.set_coordinator(InputBook::Coordinator::live);
  }
  const bool many_troops = s_.troops.size() > 1;
  const Tick limit = static_cast<Tick>(s_.time_limit / s_.dt);
  recorder_.record(world_);
  for (;;) {
    // The same end conditions, in the same order, as the simulator's loop.
    if (world_.all_settled()) {
      end_ = world_.arrived_count() > 0 ? EndReason::all_settled : EndReason::agents_gone;
      break;
    }
    if (world_.tick() >= limit) {
      end_ = EndReason::time_limit;
      break;
    }
    const Tick k = world_.tick();
    // --lose: declared lost before RunStatus(k), as the simulator does.
    for (const run::Loss& l : losses_)
      if (l.tick == k) world_.mark_lost(world_.index_of(l.robot));
    // RunStatus(k), then RobotState(k) into each robot's troop partition.
    std::map<RobotId, Tick> lost_at;
    std::map<RobotId, Vec2> wrecks;
    for (std::size_t i = 0; i < world_.states().size(); ++i)
      if (const auto& lt = world_.tallies()[i].lost_tick) {
        lost_at[world_.states()[i].id] = *lt;
        wrecks[world_.states()[i].id] = world_.states()[i].pose.position();
      }
    std::vector<RobotState> sent;
    for (const auto& st : world_.states()) sent.push_back(through_wire(st, ctx_));
    for (auto& [t, book] : books) book.set_status(k, lost_at, wrecks);
    for (const auto& st : sent) books.at(st.troop).add(st);
    // Every live robot computes tick k from exactly the inputs it would wait for.
    std::vector<LocalInfo> locals;
    std::vector<GroupInfo> groups;
    // A troop's robots with the same needs get the same Observation from its
    // book (InputBook::needs): the followers of a troop share one, assembled
    // once, rather than each copying the whole troop's states.
    std::map<TroopId, std::deque<std::pair<Needs, Observation>>> assembled;
    const auto observation = [&](const Agent& a) -> const Observation* {
      const auto needs = a.book.needs(a.brain, k);
      if (!needs) return nullptr;
      auto& troop = assembled[a.brain.troop()];
      for (const auto& [n, obs] : troop)
        if (n == *needs) return &obs;
      auto obs = a.book.assemble(a.brain, k, true);
      if (!obs) return nullptr;
      return &troop.emplace_back(*needs, std::move(*obs)).second;
    };
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (world_.states()[i].lost) continue;
      Agent& a = *agents[i];
      const Observation* obs = observation(a);
      if (!obs)
        throw std::logic_error("robot " + std::to_string(a.brain.self()) +
                               " lacks an input for tick " + std::to_string(k));
      const Decision d = a.brain.step(*obs);
      // The leaders' own arbitrations (the coordinator's rule, run by each).
      if (!arbiter && d.local && a.brain.arbitrations() && k > 0)
        for (const Arbitration& arb : *a.brain.arbitrations())
          recorder_.observe(arb, k - 1, "fallback");
      if (d.local) locals.push_back(through_wire(*d.local, ctx_));
      if (d.group) groups.push_back(through_wire(*d.group, ctx_));
      world_.set_command(i, through_wire(d.command, ctx_));
    }
    for (auto& [t, book] : books) book.forget_through(k);
    for (const auto& l : locals) books.at(l.troop).add(l);
    if (many_troops) {
      std::vector<std::shared_ptr<const GroupInfo>> shared;
      shared.reserve(groups.size());
      for (const auto& g : groups) shared.push_back(std::make_shared<const GroupInfo>(g));
      for (auto& [t, book] : books)
        for (const auto& g : shared) book.add(g);
    }
    // The coordinator answers tick k's samples; the leaders use its answers at k + 1.
    if (arbiter) {
      if (!arbiter->update(k, groups, live_troops(s_, lost_at, k)))
        throw std::logic_error("the coordinator lacks a live troop's GroupInfo of tick " +
                               std::to_string(k));
      for (const Arbitration& arb : arbiter->current()) {
        const auto back = from_msg(to_msg(arb, k), ctx_);
        if (!back) throw std::logic_error("an Arbitration was rejected at the wire boundary");
        recorder_.observe(back->arbitration, k, "coordinator");
        for (auto& [t, book] : books) book.add_arbitration(k, back->arbitration);
      }
      for (auto& [t, book] : books) book.add_coordinator_tick(k, arbiter->current().size());
    }
    for (const auto& l : locals) recorder_.observe(l);
    for (const auto& g : groups) recorder_.observe(g);
    world_.step();
    recorder_.record(world_);
  }
  recorder_.flush();
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json InProcessRun::report() const {
  nlohmann::json r = recorder_.report(world_, hash_, "lockstep", end_);
  const double ticks = static_cast<double>(world_.tick());
  r["wall_clock"] = {
      {"seconds", seconds_},
      {"ticks_per_second", seconds_ > 0 ? ticks / seconds_ : 0.0},
      {"target_rate_hz", nullptr},
      {"held_commands", 0},
      {"late_commands", 0},
      {"commands_expected", static_cast<std::uint64_t>(ticks) * world_.states().size()},
      {"loop_latency_us", nullptr}};
  char date[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  nlohmann::json rejected = nlohmann::json::object();
  for (const auto& [cause, n] : rejects_.by_cause()) rejected[cause] = n;
  r["meta"] = {{"date", date}, {"runner", "in-process"}, {"rejected_samples", rejected}};
  return r;
}

}  // namespace shoal
