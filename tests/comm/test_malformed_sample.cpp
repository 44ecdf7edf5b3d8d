// A sample Fast CDR cannot read, from a writer that is not Shoal (a stranger,
// or a faulty peer), is dropped by the reader's type support, and the reader
// goes on with the next sample: before, a boolean byte of 2 threw out of
// take_next_sample into the reader's process (found by tests/fuzz fuzz_wire).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <vector>

#include "convert.h"
#include "dds_probe.h"
#include "participant.h"
#include "test_domain.h"
#include "topics.h"

namespace shoal {
namespace {

using namespace std::chrono_literals;
using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace dds = eprosima::fastdds::dds;

/// A type of Shoal's name whose samples are bytes written as they are: what
/// any program on the domain can put on the wire.
class RawBytes : public dds::TopicDataType {
 public:
  explicit RawBytes(const char* name) {
    setName(name);
    m_typeSize = 1024;
    m_isGetKeyDefined = true;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<std::vector<std::uint8_t>*>(data);
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size());
    };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    handle->value[0] = 1;  // one instance: the key is not what this test is about
    return true;
  }
};

/// m as its writer serializes it, encapsulation first.
std::vector<std::uint8_t> bytes_of(msg::RobotState m) {
  TopicType<msg::RobotState>::Support ts;
  SerializedPayload_t payload(ts.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(ts.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

TEST(MalformedSample, ABooleanByteOf2IsDroppedAndTheNextSampleArrives) {
  const topics::RunPartitions parts("test-run");
  test::Probe<msg::RobotState> states;
  Participant sub(test::options("malformed-sub"));
  states.open(sub, topics::kRobotState, parts.troop(1), "state_reader");

  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipant* raw = factory->create_participant(
      static_cast<dds::DomainId_t>(test::test_domain_id()), dds::PARTICIPANT_QOS_DEFAULT);
  ASSERT_NE(raw, nullptr);
  dds::TypeSupport type(new RawBytes(TopicType<msg::RobotState>::name));
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  ASSERT_EQ(type.register_type(raw), ReturnCode_t::RETCODE_OK);
  dds::Topic* topic = raw->create_topic(topics::kRobotState, TopicType<msg::RobotState>::name,
                                        dds::TOPIC_QOS_DEFAULT);
  dds::PublisherQos pq;
  pq.partition().push_back(parts.troop(1).c_str());
  dds::Publisher* pub = raw->create_publisher(pq);
  dds::DataWriterQos wq;
  wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  wq.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  wq.history().depth = 8;
  dds::DataWriter* writer = pub->create_datawriter(topic, wq);
  ASSERT_NE(writer, nullptr);
  ASSERT_TRUE(test::wait_for([&] { return states.matched_writers() >= 1; }, 5000ms));

  RobotState s;
  s.id = 1;
  s.troop = 1;
  s.tick = 1;
  std::vector<std::uint8_t> bad = bytes_of(to_msg(s));
  bad.at(bad.size() - 2) = 2;  // `arrived`, the second last byte: neither false nor true
  ASSERT_TRUE(writer->write(&bad));
  s.tick = 2;
  std::vector<std::uint8_t> good = bytes_of(to_msg(s));
  ASSERT_TRUE(writer->write(&good));

  // Reliable and in order: once tick 2 is taken, tick 1 has been dealt with.
  ASSERT_TRUE(test::wait_for([&] { return states.drain() >= 1; }, 5000ms));
  ASSERT_EQ(states.got.size(), 1u);
  EXPECT_EQ(states.got[0].tick(), 2u);

  raw->delete_contained_entities();
  factory->delete_participant(raw);
}

}  // namespace
}  // namespace shoal
