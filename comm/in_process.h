#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "convert.h"
#include "run_protocol.h"
#include "world/run_recorder.h"
#include "world/world.h"

namespace shoal {

/// A whole lockstep run with no DDS: the same World and TroopBrains, the same
/// InputBook rule for what each robot uses at tick k, and every message passed
/// through the same to_msg / from_msg with the same one-tick delays. Its report
/// equals the multi-process lockstep report outside `wall_clock` and `meta` —
/// the comm layer's strongest test, and the fast path for sweeps.
///
/// With `coordinator`, it also hosts the coordinator's Arbiter as the
/// coordinator process runs it: on each tick's GroupInfo samples, its
/// Arbitrations and its tick mark handed to every robot for the next tick,
/// so the leaders obey it instead of deciding alone.
///
/// With `losses` (`--lose ROBOT@TICK`), each robot is declared lost at its
/// tick as the simulator declares it (run::Loss): before that tick's
/// RunStatus and states go out, and it computes nothing from then on.
class InProcessRun {
 public:
  InProcessRun(const Scenario& s, std::string scenario_hash, bool coordinator = false,
               std::vector<run::Loss> losses = {});
  /// Steps to the end (every robot arrived, or the time limit).
  void run();
  /// The full report, with `wall_clock` and `meta` for the in-process runner.
  nlohmann::json report() const;
  const World& world() const { return world_; }
  const RunRecorder& recorder() const { return recorder_; }
  const RejectCounter& rejects() const { return rejects_; }

 private:
  void tick();

  const Scenario& s_;
  std::string hash_;
  World world_;
  RunRecorder recorder_;
  RejectCounter rejects_;
  WireContext ctx_;
  bool coordinator_;
  std::vector<run::Loss> losses_;
  EndReason end_ = EndReason::time_limit;
  double seconds_ = 0;
};

}  // namespace shoal
