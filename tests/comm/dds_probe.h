#pragma once
// Shared by the comm tests: participant options on this test's own domain, and
// a reader that keeps everything it received.
#include <memory>
#include <string>
#include <vector>

#include "participant.h"
#include "test_domain.h"

namespace shoal::test {

inline DdsOptions options(const std::string& name) {
  DdsOptions o;
  o.domain = static_cast<std::uint32_t>(test_domain_id());
  o.profile_file = std::string(SHOAL_SOURCE_DIR) + "/deploy/profiles/default.xml";
  o.name = name;
  return o;
}

/// A reader and everything it received. The DataReader belongs to the
/// Participant and calls back into Reader and Wakeup until the Participant is
/// destroyed, so a Probe must be declared before the Participant it reads from
/// (destroyed after it).
template <class M>
struct Probe {
  Wakeup wake;
  std::shared_ptr<Reader<M>> reader;
  std::vector<M> got;

  void open(Participant& p, const std::string& topic, const std::string& partition,
            const std::string& profile) {
    reader = p.reader<M>(topic, partition, profile, &wake);
  }
  /// Takes what is waiting; returns how many samples arrived so far in all.
  std::size_t drain() {
    reader->take([&](const M& m) { got.push_back(m); });
    return got.size();
  }
  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus st;
    reader->raw()->get_subscription_matched_status(st);
    return st.current_count;
  }
};

}  // namespace shoal::test
