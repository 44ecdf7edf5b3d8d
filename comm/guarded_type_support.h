#pragma once
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace shoal {

/// A fastddsgen type support whose deserialize refuses, rather than throws,
/// what Fast CDR cannot read. The generated deserialize catches only a short
/// buffer; a boolean byte other than 0 or 1, or an unknown encapsulation,
/// throws BadParamException out of it, and from there out of Fast DDS's
/// take_next_sample into the reader's process (found by tests/fuzz fuzz_wire).
/// Fast DDS drops a sample whose deserialize returns false.
template <class Generated>
class GuardedSupport : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace shoal
