// shoal-test-secure-stranger ROLE DOMAIN KEYS: a Fast DDS program that is not
// Shoal, with DDS-Security on (PKI-DH, Access-Permissions, AES-GCM-GMAC), for
// the tests that start it beside a run. KEYS is a folder made by
// make_stranger_keys.sh: a CA of its own, identities a and b, signed
// governance (no unauthenticated participants, everything encrypted) and
// permissions. Every participant it discovers it tries to authenticate:
// Shoal's, which have no identity, it must refuse; its partner it must accept.
//   pub: identity a, writes Hello on secure/hello, partition "secure"
//   sub: identity b, reads it, and reads RobotState in every run's troop 1
//        (shoal/*/troop/1), where an unauthenticated writer must not reach it
// It runs until SIGTERM or SIGINT, then prints one line of JSON on stdout
// ({"role":..., "written":N, "read":N, "shoal_read":N, "authorized":N,
// "refused":N}) and exits 0; 1 when the secure participant cannot be made.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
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
#include <string>
#include <thread>

#include "helloPubSubTypes.h"
#include "shoalPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

// Counts the outcome of every authentication this participant attempts.
class Authentications : public fdds::DomainParticipantListener {
 public:
  std::atomic<unsigned long> authorized{0}, refused{0};
  void onParticipantAuthentication(fdds::DomainParticipant*,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT)
      ++authorized;
    else
      ++refused;
  }
};

void secure(fdds::DomainParticipantQos& q, const std::string& keys, const std::string& who) {
  // Fast DDS wants absolute file:// URIs.
  const auto uri = [&](const std::string& f) { return "file://" + keys + "/" + f; };
  auto& p = q.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri("ca.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(who + ".pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(who + ".key"));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("ca.pem"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri("governance.smime"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.smime"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

template <class Support>
fdds::Topic* topic(fdds::DomainParticipant* p, const std::string& name) {
  fdds::TypeSupport ts(new Support());
  ts.register_type(p);
  return p->create_topic(name, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
}

fdds::DataReader* reader(fdds::DomainParticipant* p, fdds::Topic* t, const char* partition) {
  fdds::SubscriberQos q = fdds::SUBSCRIBER_QOS_DEFAULT;
  q.partition().push_back(partition);
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.data_sharing().off();
  return p->create_subscriber(q)->create_datareader(t, rq);
}

template <class M>
unsigned long take_all(fdds::DataReader* r) {
  unsigned long n = 0;
  M m;
  fdds::SampleInfo info;
  while (r && r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) n += info.valid_data;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 || (std::string(argv[1]) != "pub" && std::string(argv[1]) != "sub")) {
    std::fprintf(stderr, "usage: %s pub|sub DOMAIN KEYS_DIR\n", argv[0]);
    return 2;
  }
  const std::string role = argv[1];
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  auto* f = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pq = fdds::PARTICIPANT_QOS_DEFAULT;
  pq.name("secure stranger " + role);
  secure(pq, argv[3], role == "pub" ? "a" : "b");
  Authentications auth;
  fdds::DomainParticipant* p =
      f->create_participant(std::atoi(argv[2]), pq, &auth, fdds::StatusMask::none());
  if (!p) {
    std::fprintf(stderr, "secure stranger: no secure participant with the keys in %s\n", argv[3]);
    return 1;
  }
  unsigned long written = 0, read = 0, shoal_read = 0;
  fdds::Topic* hello = topic<foreign::HelloPubSubType>(p, "secure/hello");
  if (role == "pub") {
    fdds::PublisherQos q = fdds::PUBLISHER_QOS_DEFAULT;
    q.partition().push_back("secure");
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.data_sharing().off();
    fdds::DataWriter* w = p->create_publisher(q)->create_datawriter(hello, wq);
    while (!g_stop) {
      foreign::Hello h;
      h.count(static_cast<std::uint32_t>(written));
      h.text("a secret between two strangers");
      if (w && w->write(&h)) ++written;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } else {
    fdds::DataReader* hello_in = reader(p, hello, "secure");
    fdds::DataReader* state_in = reader(
        p, topic<shoal::msg::RobotStatePubSubType>(p, "shoal/robot_state"), "shoal/*/troop/1");
    while (!g_stop) {
      read += take_all<foreign::Hello>(hello_in);
      shoal_read += take_all<shoal::msg::RobotState>(state_in);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::printf(
      "{\"role\":\"%s\",\"written\":%lu,\"read\":%lu,\"shoal_read\":%lu,\"authorized\":%lu,"
      "\"refused\":%lu}\n",
      role.c_str(), written, read, shoal_read, auth.authorized.load(), auth.refused.load());
  std::fflush(stdout);
  p->delete_contained_entities();
  f->delete_participant(p);
  return 0;
}
