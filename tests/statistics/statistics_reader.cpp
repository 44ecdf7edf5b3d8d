// shoal-test-statistics-reader DOMAIN: reads the Fast DDS statistics topics on
// DOMAIN as Fast DDS Monitor does, with the types of the installed
// fastdds/statistics/types.idl (CMakeLists.txt says why under another module
// name), and records which participants discovery announced. A Fast DDS
// program, not Shoal: it links Fast DDS only.
// It runs until SIGTERM or SIGINT, then prints one line of JSON on stdout:
//   {"counts": {TOPIC: samples, ...},
//    "physical": [{"guid", "host", "user", "process"}]     (PHYSICAL_DATA_TOPIC)
//    "discovered": [{"guid", "host", "user", "process"}]   (DISCOVERY_TOPIC, participants)
//    "participants": [{"guid", "name"}],                   (this reader's own discovery)
//    "typed_topics": [TOPIC]}  topics of writers announcing XTypes TypeInformation
// GUIDs are the participants' GUID prefixes as Fast DDS prints them (01.0f.a3...).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/statistics/topic_names.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "statistics_typesPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace st = shoal_stats_idl::fastdds::statistics;
namespace names = eprosima::fastdds::statistics;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

template <std::size_t N>
std::string prefix_text(const std::array<std::uint8_t, N>& bytes) {
  std::string s;
  char b[3];
  for (auto v : bytes) {
    std::snprintf(b, sizeof b, "%02x", v);
    s += (s.empty() ? "" : ".") + std::string(b);
  }
  return s;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

struct Identity {
  std::string guid, host, user, process;
  std::string json() const {
    return "{\"guid\":" + json_string(guid) + ",\"host\":" + json_string(host) +
           ",\"user\":" + json_string(user) + ",\"process\":" + json_string(process) + "}";
  }
};

// Every participant this reader's participant discovers, by GUID prefix.
class Names : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    std::array<std::uint8_t, 12> prefix;
    std::copy(std::begin(info.info.m_guid.guidPrefix.value),
              std::end(info.info.m_guid.guidPrefix.value), prefix.begin());
    std::lock_guard lk(m_);
    names_[prefix_text(prefix)] = info.info.m_participantName.to_string();
  }
  // Writers announcing XTypes TypeInformation: a Fast DDS 2.9 program that
  // has not registered their type that way can crash on it (issue 16).
  void on_publisher_discovery(fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    const auto& w = info.info;
    if (w.has_type_information() && w.type_information().assigned()) {
      std::lock_guard lk(m_);
      typed_.insert(w.topicName().to_string());
    }
  }
  std::map<std::string, std::string> get() {
    std::lock_guard lk(m_);
    return names_;
  }
  std::set<std::string> typed_topics() {
    std::lock_guard lk(m_);
    return typed_;
  }

 private:
  std::mutex m_;
  std::map<std::string, std::string> names_;
  std::set<std::string> typed_;
};

// One statistics topic: its reader, and what to do with each sample.
struct TopicReader {
  std::string topic;
  std::function<bool(fdds::DataReader*)> take_one;  ///< false when nothing was waiting
  fdds::DataReader* reader = nullptr;
  unsigned long count = 0;
};

template <class Support, class M>
TopicReader open(fdds::DomainParticipant* p, fdds::Subscriber* sub, const char* topic,
                 const char* type_name, std::function<void(const M&)> use) {
  // Registered under the name the statistics writers announce; no TypeObject
  // or TypeInformation, as a plain program.
  fdds::TypeSupport ts(new Support());
  ts->auto_fill_type_information(false);
  ts->auto_fill_type_object(false);
  if (p->find_type(type_name).empty() && ts.register_type(p, type_name) != ReturnCode_t::RETCODE_OK)
    return {};
  fdds::Topic* t = p->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  // What the statistics writers offer (reliable, transient local, pull mode):
  // a reliable reader asks for the samples, and late ones get the last ones.
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 10;
  q.resource_limits().max_instances = 4096;  // 2.9's default of 10 drops entities
  q.resource_limits().max_samples_per_instance = 10;
  q.resource_limits().max_samples = 4096 * 10;
  q.data_sharing().off();
  TopicReader r;
  r.topic = topic;
  r.reader = t ? sub->create_datareader(t, q) : nullptr;
  r.take_one = [use](fdds::DataReader* dr) {
    M m;
    fdds::SampleInfo info;
    if (dr->take_next_sample(&m, &info) != ReturnCode_t::RETCODE_OK) return false;
    if (info.valid_data) use(m);
    return true;
  };
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DOMAIN\n", argv[0]);
    return 2;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  Names names_seen;
  fdds::DomainParticipantQos pq = fdds::PARTICIPANT_QOS_DEFAULT;
  pq.name("statistics reader");
  auto* f = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = f->create_participant(std::atoi(argv[1]), pq, &names_seen);
  if (!p) return 1;
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);

  std::vector<Identity> physical, discovered;
  const auto guid = [](const st::detail::GUID_s& g) { return prefix_text(g.guidPrefix().value()); };
  const auto ignore = [](const auto&) {};
  std::vector<TopicReader> readers;
  readers.push_back(open<st::WriterReaderDataPubSubType, st::WriterReaderData>(
      p, sub, names::HISTORY_LATENCY_TOPIC, "eprosima::fastdds::statistics::WriterReaderData",
      ignore));
  readers.push_back(open<st::Locator2LocatorDataPubSubType, st::Locator2LocatorData>(
      p, sub, names::NETWORK_LATENCY_TOPIC, "eprosima::fastdds::statistics::Locator2LocatorData",
      ignore));
  for (const char* topic :
       {names::PUBLICATION_THROUGHPUT_TOPIC, names::SUBSCRIPTION_THROUGHPUT_TOPIC})
    readers.push_back(open<st::EntityDataPubSubType, st::EntityData>(
        p, sub, topic, "eprosima::fastdds::statistics::EntityData", ignore));
  readers.push_back(open<st::DiscoveryTimePubSubType, st::DiscoveryTime>(
      p, sub, names::DISCOVERY_TOPIC, "eprosima::fastdds::statistics::DiscoveryTime",
      [&](const st::DiscoveryTime& d) {
        // Participants' discoveries carry the physical data of the one discovered.
        if (!d.host().empty())
          discovered.push_back({guid(d.remote_entity_guid()), d.host(), d.user(), d.process()});
      }));
  readers.push_back(open<st::PhysicalDataPubSubType, st::PhysicalData>(
      p, sub, names::PHYSICAL_DATA_TOPIC, "eprosima::fastdds::statistics::PhysicalData",
      [&](const st::PhysicalData& d) {
        physical.push_back({guid(d.participant_guid()), d.host(), d.user(), d.process()});
      }));
  for (std::size_t i = 0; i < readers.size(); ++i)
    if (!readers[i].reader) {
      std::fprintf(stderr, "cannot create statistics reader %zu\n", i);
      return 1;
    }

  while (!g_stop) {
    for (auto& r : readers)
      while (r.take_one(r.reader)) ++r.count;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  std::string out = "{\"counts\":{";
  for (std::size_t i = 0; i < readers.size(); ++i)
    out += (i ? "," : "") + json_string(readers[i].topic) + ":" + std::to_string(readers[i].count);
  out += "},\"physical\":[";
  for (std::size_t i = 0; i < physical.size(); ++i) out += (i ? "," : "") + physical[i].json();
  out += "],\"discovered\":[";
  for (std::size_t i = 0; i < discovered.size(); ++i) out += (i ? "," : "") + discovered[i].json();
  out += "],\"participants\":[";
  bool first = true;
  for (const auto& [g, n] : names_seen.get()) {
    out += (first ? "" : ",") + std::string("{\"guid\":") + json_string(g) +
           ",\"name\":" + json_string(n) + "}";
    first = false;
  }
  out += "],\"typed_topics\":[";
  first = true;
  for (const auto& t : names_seen.typed_topics()) {
    out += (first ? "" : ",") + json_string(t);
    first = false;
  }
  out += "]}\n";
  p->delete_contained_entities();
  f->delete_participant(p);
  std::fputs(out.c_str(), stdout);
  return 0;
}
