// shoal-test-intruder: a participant that is not one of a run's processes, for
// the security tests to start beside a run. It uses Shoal's own participant
// code (so it can hold a keystore identity like any Shoal process), and:
//   --mode command:   reads RobotState of troop --troop and RunStatus, and writes a
//                     WheelCommand keyed --robot for every tick it hears (or, hearing
//                     none, one every 20 ms), as a robot's hijacker would;
//   --mode partition: tries a RobotState reader in troop --troop's partition, then
//                     reads its own troop (--own-troop) and moves that reader's
//                     subscriber to troop --troop with set_qos.
// It runs until SIGTERM, then writes one JSON object to --out: what it could
// create, read and write.
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "participant.h"
#include "process_setup.h"
#include "security_options.h"
#include "topics.h"

namespace tp = shoal::topics;
using nlohmann::json;

namespace {

struct Options {
  shoal::DdsOptions dds;
  std::string mode = "command", run, out;
  std::uint32_t robot = 5, troop = 2, own_troop = 1;
};

// Keeps the reader's samples: those of `wanted` troop's robots counted apart.
struct StateCount {
  std::uint64_t all = 0, of_troop = 0;
};

void take_states(shoal::Reader<shoal::msg::RobotState>& r, std::uint32_t troop, StateCount& c) {
  r.take([&](const shoal::msg::RobotState& m) {
    ++c.all;
    if (m.troop_id() == troop) ++c.of_troop;
  });
}

// Whether a dead handshake with one of the run's processes keeps it from the
// run: then it joins again with a new participant, as an agent does
// (comm/handshake_watch.h). Without that a prober beside a loaded secure run
// read nothing in 1 run of 5 to 10.
using GiveUp = std::function<bool()>;

std::optional<json> command_mode(shoal::Participant& p, const Options& o,
                                 const std::atomic<bool>& stop, const GiveUp& give_up) {
  const tp::RunPartitions parts(o.run);
  shoal::Wakeup wake;
  json r;
  auto states = p.reader<shoal::msg::RobotState>(tp::kRobotState, parts.troop(o.troop),
                                                 "state_reader", &wake);
  auto status =
      p.reader<shoal::msg::RunStatus>(tp::kRunStatus, parts.control(), "run_reader", &wake);
  auto out =
      p.writer<shoal::msg::WheelCommand>(tp::kWheelCommand, parts.actuation(), "command_writer");
  StateCount got;
  std::uint64_t status_read = 0, written = 0, tick = 0;
  int matched = 0;
  while (!stop) {
    if (status_read == 0 && give_up()) return std::nullopt;
    bool heard = false;
    status->take([&](const shoal::msg::RunStatus& m) {
      ++status_read;
      tick = m.tick();
      heard = true;
    });
    take_states(*states, o.troop, got);
    matched = std::max(matched, out->matched());
    if (heard || status_read == 0) {
      shoal::msg::WheelCommand c;
      c.robot_id(o.robot);
      c.tick(status_read == 0 ? written : tick);
      c.v_left(0.05);  // a spin on the spot: valid, and not what the robot's agent says
      c.v_right(-0.05);
      if (out->write(c)) ++written;
    }
    wake.wait_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(20));
  }
  r["states_read"] = got.all;
  r["status_read"] = status_read;
  r["commands_written"] = written;
  r["command_readers_matched"] = matched;
  return r;
}

std::optional<json> partition_mode(shoal::Participant& p, const Options& o,
                                   const std::atomic<bool>& stop, const GiveUp& give_up) {
  const tp::RunPartitions parts(o.run);
  shoal::Wakeup wake;
  json r;
  try {
    p.reader<shoal::msg::RobotState>(tp::kRobotState, parts.troop(o.troop), "state_reader", &wake);
    r["foreign_reader_created"] = true;
  } catch (const shoal::DdsError&) {
    r["foreign_reader_created"] = false;
  }
  auto own = p.reader<shoal::msg::RobotState>(tp::kRobotState, parts.troop(o.own_troop),
                                              "state_reader", &wake);
  StateCount before, after;
  // Its own troop's states first: the identity works, the run is on.
  while (!stop && before.all == 0) {
    if (give_up()) return std::nullopt;
    take_states(*own, o.troop, before);
    wake.wait_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(20));
  }
  // Fast DDS 2.9 hands out the reader's subscriber as const only; it is ours to change.
  auto* sub = const_cast<eprosima::fastdds::dds::Subscriber*>(own->raw()->get_subscriber());
  eprosima::fastdds::dds::SubscriberQos q = sub->get_qos();
  q.partition().clear();
  q.partition().push_back(parts.troop(o.troop).c_str());
  r["set_qos_accepted"] = sub->set_qos(q) == ReturnCode_t::RETCODE_OK;
  while (!stop) {
    take_states(*own, o.troop, after);
    wake.wait_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(20));
  }
  r["own_states_before_move"] = before.all;
  r["states_after_move"] = after.all;
  r["foreign_states_after_move"] = after.of_troop;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-test-intruder: a participant beside a run, for the security tests"};
  Options o;
  app.add_option("--mode", o.mode)->check(CLI::IsMember({"command", "partition"}));
  app.add_option("--domain", o.dds.domain)->required();
  app.add_option("--run", o.run)->required();
  app.add_option("--out", o.out)->required();
  app.add_option("--robot", o.robot);
  app.add_option("--troop", o.troop);
  app.add_option("--own-troop", o.own_troop);
  app.add_option("--profile", o.dds.profile_file);
  // Another CA's participant named as one of Shoal's processes: a secure
  // monitor takes its unfinished handshake for a dead one.
  o.dds.name = "intruder";
  app.add_option("--name", o.dds.name, "its participant's name (default intruder)");
  shoal::add_security_options(app, o.dds, "");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::setup_logging("intruder", "warn");
  std::atomic<bool> stop{false};
  const shoal::StopOnSignal on_signal([&] { stop = true; });
  json r;
  try {
    for (int join = 1;; ++join) {
      shoal::Participant p(o.dds);
      r["participant"] = true;
      r["joins"] = join;
      const GiveUp give_up = [&] {
        return join < shoal::kMaxJoins && !p.dead_shoal_handshakes().empty();
      };
      const auto seen = o.mode == "command" ? command_mode(p, o, stop, give_up)
                                            : partition_mode(p, o, stop, give_up);
      if (seen) {
        r.update(*seen);
        break;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(shoal::rejoin_pause_s()));
    }
  } catch (const std::exception& e) {
    r["participant"] = false;
    r["error"] = e.what();
  }
  std::ofstream(o.out) << r.dump() << "\n";
  return 0;
}
