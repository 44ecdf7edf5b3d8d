#pragma once
// The DDS side of `shoal monitor`: a participant of its own that writes
// nothing and says no Ready. It learns from built-in discovery which writers
// exist on which (topic, partition) and makes one best-effort, volatile reader
// per pair, feeding MonitorState with what it reads.
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "monitor_state.h"
#include "participant.h"

namespace shoal::monitor {

class DiscoveryListener;
class SampleListener;

class MonitorNode {
 public:
  /// Throws DdsError when the participant cannot be made.
  MonitorNode(const DdsOptions& dds, MonitorState& state);
  ~MonitorNode();
  MonitorNode(const MonitorNode&) = delete;
  MonitorNode& operator=(const MonitorNode&) = delete;

  /// Makes the readers discovery has asked for since the last call: a run's
  /// control partition at once, its other partitions once the run is running.
  /// Call it from one thread, often (DDS entities are not made in listeners).
  void poll();
  /// Readers made on a run's data partitions, and how many of them match every
  /// writer discovered there.
  std::size_t data_readers() const;
  std::size_t data_readers_matched() const;
  /// Writers discovered so far (each counted once, however many partitions).
  std::size_t writers_discovered() const { return writers_discovered_; }
  /// Seconds on the clock MonitorState is stamped with.
  Seconds now() const;

 private:
  struct Wanted {
    std::string topic, type, partition;
  };
  struct Made {
    std::string topic, partition;
    bool control;
    eprosima::fastdds::dds::DataReader* reader;
  };
  friend class DiscoveryListener;
  void join();
  void leave();
  bool wired() const;
  void rejoin_if_a_handshake_died();
  void wanted(Wanted w);
  void make_reader(const Wanted& w);
  eprosima::fastdds::dds::Subscriber* subscriber(const std::string& partition);
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const std::string& type);
  std::size_t writers_on(const std::string& topic, const std::string& partition) const;

  const DdsOptions dds_;
  MonitorState& state_;
  int joins_ = 0;  ///< participants made so far (secure: a dead handshake makes a new one)
  std::atomic<std::size_t> writers_discovered_{0};
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::unique_ptr<DiscoveryListener> discovery_;
  std::unique_ptr<Participant> part_;
  mutable std::mutex m_;
  std::vector<Wanted> pending_;  // discovered, no reader yet
  std::set<std::pair<std::string, std::string>> made_keys_;
  std::vector<Made> made_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::set<std::string> types_;  // registered type names
  std::vector<std::unique_ptr<SampleListener>> listeners_;
};

}  // namespace shoal::monitor
