#pragma once
// Plain Fast DDS endpoints for shoal-bench-bare: no listeners, every reader's
// StatusCondition on one WaitSet. The participant comes from shoal::Participant
// (same XML profile file, participant profile and registered types as Shoal),
// but topics, publishers, subscribers and endpoints are made here, because
// Shoal's factories always install a listener.
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <map>
#include <string>
#include <vector>

#include "participant.h"

namespace bare {

namespace dds = eprosima::fastdds::dds;

/// Writes one sample, or throws: a sample the type cannot serialize (a sequence
/// past its bound) is otherwise dropped without a word, and the loop measured
/// would not be the loop of that shape.
template <class M>
void write_sample(dds::DataWriter* w, M& sample, const char* what) {
  if (!w->write(&sample)) throw shoal::DdsError(std::string("cannot write a ") + what + " sample");
}

class Node {
 public:
  explicit Node(const shoal::DdsOptions& o) : part_(o) {}
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// A writer with the QoS of the XML profile; its publication_matched status
  /// wakes the WaitSet until matching_done().
  template <class M>
  dds::DataWriter* writer(const std::string& topic, const std::string& partition,
                          const std::string& profile) {
    auto* w = publisher(partition)->create_datawriter_with_profile(
        this->topic<M>(topic), profile, nullptr, dds::StatusMask::none());
    if (!w) throw shoal::DdsError("cannot create a writer on " + topic + " / " + profile);
    watch(w->get_statuscondition(), dds::StatusMask::publication_matched());
    writers_.push_back(w);
    return w;
  }
  /// A reader without a listener: data_available (and, until matching_done(),
  /// subscription_matched) wakes the WaitSet.
  template <class M>
  dds::DataReader* reader(const std::string& topic, const std::string& partition,
                          const std::string& profile) {
    auto* r = subscriber(partition)->create_datareader_with_profile(
        this->topic<M>(topic), profile, nullptr, dds::StatusMask::none());
    if (!r) throw shoal::DdsError("cannot create a reader on " + topic + " / " + profile);
    dds::StatusMask m = dds::StatusMask::data_available();
    m << dds::StatusMask::subscription_matched();
    watch(r->get_statuscondition(), m);
    readers_.push_back(r);
    return r;
  }
  /// Stops waking on matched statuses: in the loop only data wakes the WaitSet.
  void matching_done();
  /// Waits until a condition triggers or timeout_s passes; false on timeout.
  bool wait(double timeout_s);
  std::string guid() const { return part_.guid(); }

 private:
  template <class M>
  dds::Topic* topic(const std::string& name) {
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    using TT = shoal::TopicType<M>;
    auto ts = shoal::type_support<M>();  // as Shoal announces its types
    if (ts.register_type(part_.raw(), TT::name) != ReturnCode_t::RETCODE_OK)
      throw shoal::DdsError(std::string("cannot register type ") + TT::name);
    auto* t = part_.raw()->create_topic(name, TT::name, dds::TOPIC_QOS_DEFAULT);
    if (!t) throw shoal::DdsError("cannot create topic " + name);
    return topics_[name] = t;
  }
  void watch(dds::StatusCondition& c, const dds::StatusMask& m);
  dds::Publisher* publisher(const std::string& partition);
  dds::Subscriber* subscriber(const std::string& partition);

  shoal::Participant part_;  // first: destroyed last, after the WaitSet let go
  dds::WaitSet waitset_;
  dds::ConditionSeq active_;
  std::map<std::string, dds::Topic*> topics_;
  std::map<std::string, dds::Publisher*> pubs_;
  std::map<std::string, dds::Subscriber*> subs_;
  std::vector<dds::DataWriter*> writers_;
  std::vector<dds::DataReader*> readers_;
};

/// Calls f(sample) for every valid sample waiting, oldest first; drains the
/// reader, which also resets its data_available status.
template <class M, class F>
std::size_t take(dds::DataReader* r, F&& f) {
  std::size_t n = 0;
  M m;
  dds::SampleInfo info;
  while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    f(m);
    ++n;
  }
  return n;
}

int matched(dds::DataReader* r);
int matched(dds::DataWriter* w);

}  // namespace bare
