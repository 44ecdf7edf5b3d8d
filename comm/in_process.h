#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "convert.h"
#include "world/run_recorder.h"
#include "world/world.h"

namespace shoal {

/// A whole lockstep run with no DDS: the same World and TroopBrains, the same
/// InputBook rule for what each robot uses at tick k, and every message passed
/// through the same to_msg / from_msg with the same one-tick delays. Its report
/// equals the multi-process lockstep report outside `wall_clock` and `meta` —
/// the comm layer's strongest test, and the fast path for sweeps.
class InProcessRun {
 public:
  InProcessRun(const Scenario& s, std::string scenario_hash);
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
  EndReason end_ = EndReason::time_limit;
  double seconds_ = 0;
};

}  // namespace shoal
