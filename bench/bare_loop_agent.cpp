// The null agent: hosts a run of robots, reads what Shoal's agents read and
// answers each tick as soon as its troop's states are in, computing nothing.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <map>

#include "bare_loop.h"
#include "bare_loop_dds.h"
#include "participant_names.h"
#include "topics.h"

namespace bare {

namespace msg = shoal::msg;
namespace tp = shoal::topics;
using Clock = std::chrono::steady_clock;

namespace {

// One troop as this process sees it: the states of each tick counted until
// the troop is complete; then every hosted robot answers.
struct TroopBook {
  std::uint32_t troop = 0, size = 0;
  std::vector<std::uint32_t> hosted;
  bool leader_hosted = false;
  dds::DataReader* states = nullptr;
  dds::DataReader* local_in = nullptr;
  dds::DataWriter* local_out = nullptr;
  std::map<std::uint64_t, std::uint32_t> have;
  std::uint64_t next = 0;  // the oldest tick not answered yet
};

struct Endpoint {
  const char* what;
  int have;
  int want;
};

}  // namespace

int run_agent(const Options& o) {
  const Layout l{o.robots, o.troop_size, o.per_process};
  const std::uint32_t proc = l.process_of(o.first);
  Node node(
      dds_options(o, "shoal-bench-bare agent " + shoal::robots_label(l.robots_of_process(proc))));
  const tp::RunPartitions parts(o.run_id);
  const bool many_troops = l.troops() > 1;

  // One reader per topic and partition, shared by the robots hosted here.
  auto* status_in = node.reader<msg::RunStatus>(tp::kRunStatus, parts.control(), "run_reader");
  auto* ready_out = node.writer<msg::Ready>(tp::kReady, parts.control(), "run_writer");
  auto* command_out =
      node.writer<msg::WheelCommand>(tp::kWheelCommand, parts.actuation(), "command_writer");
  dds::DataReader* groups_in = nullptr;
  // Shoal's agents read the other leaders' GroupInfo only when there are others.
  if (many_troops)
    groups_in = node.reader<msg::GroupInfo>(tp::kGroupInfo, parts.global(), "info_reader");
  dds::DataWriter* group_out = nullptr;
  std::map<std::uint32_t, TroopBook> books;
  bool standing = false;
  for (std::uint32_t r : l.robots_of_process(proc)) {
    TroopBook& b = books[l.troop_of(r)];
    b.troop = l.troop_of(r);
    b.size = l.troop_size(b.troop);
    b.hosted.push_back(r);
    b.leader_hosted = b.leader_hosted || l.is_leader(r);
    standing = standing || l.is_standing(r);
  }
  for (auto& [t, b] : books) {
    const std::string part = parts.troop(t);
    b.states = node.reader<msg::RobotState>(tp::kRobotState, part, "state_reader");
    b.local_in = node.reader<msg::LocalInfo>(tp::kLocalInfo, part, "info_reader");
    if (b.leader_hosted)
      b.local_out = node.writer<msg::LocalInfo>(tp::kLocalInfo, part, "info_writer");
  }
  if (standing)
    group_out = node.writer<msg::GroupInfo>(tp::kGroupInfo, parts.global(), "info_writer");

  if (o.notify_fd >= 0) {
    // Lets the simulator start the next batch of agents.
    [[maybe_unused]] const auto n = write(o.notify_fd, "x", 1);
    close(o.notify_fd);
  }
  // Start-up: every endpoint matched with all its peers (the counts follow
  // from the layout), then Ready. The simulator checks the other direction.
  const auto matches = [&] {
    std::vector<Endpoint> e = {{"run_status reader", matched(status_in), 1},
                               {"ready writer", matched(ready_out), 1},
                               {"wheel_command writer", matched(command_out), 1}};
    if (groups_in)
      e.push_back(
          {"group_info reader", matched(groups_in), static_cast<int>(l.standing_processes())});
    if (group_out)
      e.push_back({"group_info writer", matched(group_out),
                   static_cast<int>((many_troops ? l.processes() : 0) + 1)});
    for (auto& [t, b] : books) {
      e.push_back({"robot_state reader", matched(b.states), 1});
      e.push_back({"local_info reader", matched(b.local_in), 1});
      if (b.local_out)
        e.push_back({"local_info writer", matched(b.local_out),
                     static_cast<int>(l.processes_of_troop(t).size() + 1)});
    }
    return e;
  };
  const auto all_matched = [&] {
    for (const auto& e : matches())
      if (e.have < e.want) return false;
    return true;
  };
  const auto started = Clock::now();
  // Twice: the simulator's own start-up timeout runs only once every agent is spawned.
  const std::chrono::duration<double> startup(2 * o.startup_timeout_s);
  while (!all_matched() && !g_stop) {
    if (Clock::now() - started > startup) {
      for (const auto& e : matches())
        if (e.have < e.want)
          spdlog::error("agent {}: {} matched {} of {} after {} s", o.first, e.what, e.have, e.want,
                        startup.count());
      return 1;
    }
    node.wait(1.0);
  }
  node.matching_done();
  msg::Ready ready;
  ready.participant(node.guid());
  ready.pid(static_cast<std::uint32_t>(getpid()));
  ready.run_id(o.run_id);
  ready.role("agent");
  for (std::uint32_t r : l.robots_of_process(proc)) ready.robots().push_back(r);
  write_sample(ready_out, ready, "Ready");

  // The loop. Commands go out as soon as a troop's states of tick k are all
  // in; a newer complete tick supersedes an older incomplete one (realtime).
  const auto answer = [&](TroopBook& b, std::uint64_t k) {
    if (b.leader_hosted) {
      msg::LocalInfo li = make_local(l, b.troop, k);
      write_sample(b.local_out, li, "LocalInfo");
      msg::GroupInfo gi = make_group(l, b.troop, k);
      write_sample(group_out, gi, "GroupInfo");
    }
    for (std::uint32_t r : b.hosted) {
      msg::WheelCommand c = make_command(r, k);
      write_sample(command_out, c, "WheelCommand");
    }
    b.next = k + 1;
    b.have.erase(b.have.begin(), b.have.upper_bound(k));
  };
  auto last_data = Clock::now();
  const std::chrono::duration<double> idle(o.tick_timeout_s + o.startup_timeout_s);
  for (;;) {
    bool over = false;
    take<msg::RunStatus>(status_in, [&](const msg::RunStatus& s) {
      over = over || s.phase() == kFinished || s.phase() == kFailed;
    });
    if (over || g_stop) break;
    bool any = false;
    for (auto& [t, b] : books) {
      take<msg::RobotState>(b.states, [&](const msg::RobotState& s) {
        any = true;
        if (s.tick() < b.next) return;
        if (++b.have[s.tick()] == b.size) answer(b, s.tick());
      });
      take<msg::LocalInfo>(b.local_in, [](const msg::LocalInfo&) {});
    }
    if (groups_in) take<msg::GroupInfo>(groups_in, [](const msg::GroupInfo&) {});
    const auto now = Clock::now();
    if (any) last_data = now;
    if (now - last_data > idle) {
      spdlog::error("agent {}: no state for {} s: the simulator is gone", o.first, idle.count());
      return 1;
    }
    node.wait(1.0);
  }
  // Let the last commands reach the simulator before the writers go away.
  command_out->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  return 0;
}

}  // namespace bare
