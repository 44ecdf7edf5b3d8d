// shoal-test-foreign-fastdds ROLE DOMAIN: a Fast DDS program that is not Shoal,
// with Fast DDS's default QoS and transports (data sharing off), for the tests that start it
// beside a run. Shoal must not crash it, and it must see what it is owed.
//   state-sub: reads RobotState in every run's troop 1 (shoal/*/troop/1)
//   state-pub: writes RobotState in a partition of its own (foreign/troop/1)
//   hello-sub, hello-pub: a type unrelated to Shoal, on topic foreign/hello
// It runs until SIGTERM or SIGINT, then prints one line of JSON on stdout
// ({"role":..., "written":N, "read":N, "ids":[...]}) and exits 0.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <thread>

#include "helloPubSubTypes.h"
#include "shoalPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

struct Counts {
  unsigned long written = 0, read = 0;
  std::set<unsigned long> ids;
};

template <class Support, class M, class Make, class Id>
Counts run(fdds::DomainParticipant* p, const std::string& topic, const std::string& partition,
           bool publish, Make make, Id id) {
  fdds::TypeSupport ts(new Support());
  ts.register_type(p);
  fdds::Topic* t = p->create_topic(topic, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  Counts c;
  if (publish) {
    fdds::PublisherQos q = fdds::PUBLISHER_QOS_DEFAULT;
    q.partition().push_back(partition.c_str());
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.data_sharing().off();  // a crashed writer leaves no /dev/shm file for the test to sweep
    fdds::DataWriter* w = p->create_publisher(q)->create_datawriter(t, wq);
    while (!g_stop) {
      M m = make(c.written);
      if (w->write(&m)) ++c.written;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } else {
    fdds::SubscriberQos q = fdds::SUBSCRIBER_QOS_DEFAULT;
    q.partition().push_back(partition.c_str());
    fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
    rq.data_sharing().off();
    fdds::DataReader* r = p->create_subscriber(q)->create_datareader(t, rq);
    while (!g_stop) {
      M m;
      fdds::SampleInfo info;
      while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) {
          ++c.read;
          c.ids.insert(id(m));
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s state-sub|state-pub|hello-sub|hello-pub DOMAIN\n", argv[0]);
    return 2;
  }
  const std::string role = argv[1];
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  auto* f = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pq = fdds::PARTICIPANT_QOS_DEFAULT;
  pq.name("foreign " + role);
  fdds::DomainParticipant* p = f->create_participant(std::atoi(argv[2]), pq);
  if (!p) return 1;
  Counts c;
  const auto state = [](unsigned long n) {
    shoal::msg::RobotState s;
    s.robot_id(9000);
    s.troop_id(1);
    s.tick(n);
    return s;
  };
  const auto state_id = [](const shoal::msg::RobotState& s) { return s.robot_id(); };
  const auto hello = [](unsigned long n) {
    foreign::Hello h;
    h.count(static_cast<std::uint32_t>(n));
    h.text("hello from a program that is not Shoal");
    return h;
  };
  const auto hello_id = [](const foreign::Hello&) { return 0ul; };
  if (role == "state-sub")
    c = run<shoal::msg::RobotStatePubSubType, shoal::msg::RobotState>(
        p, "shoal/robot_state", "shoal/*/troop/1", false, state, state_id);
  else if (role == "state-pub")
    c = run<shoal::msg::RobotStatePubSubType, shoal::msg::RobotState>(
        p, "shoal/robot_state", "foreign/troop/1", true, state, state_id);
  else if (role == "hello-sub")
    c = run<foreign::HelloPubSubType, foreign::Hello>(p, "foreign/hello", "foreign", false, hello,
                                                      hello_id);
  else if (role == "hello-pub")
    c = run<foreign::HelloPubSubType, foreign::Hello>(p, "foreign/hello", "foreign", true, hello,
                                                      hello_id);
  else
    return 2;
  std::string ids;
  for (unsigned long i : c.ids) ids += (ids.empty() ? "" : ",") + std::to_string(i);
  std::printf("{\"role\":\"%s\",\"written\":%lu,\"read\":%lu,\"ids\":[%s]}\n", role.c_str(),
              c.written, c.read, ids.c_str());
  std::fflush(stdout);
  p->delete_contained_entities();
  f->delete_participant(p);
  return 0;
}
