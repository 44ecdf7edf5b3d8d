// What a Shoal participant says about itself in discovery, as a plain Fast DDS
// participant (Fast DDS Monitor, any other program) receives it: its name, and
// the physical data properties host, user and process.
#include <gtest/gtest.h>
#include <pwd.h>
#include <unistd.h>

#include <chrono>
#include <fastdds/dds/core/policy/ParameterTypes.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <string>

#include "dds_probe.h"
#include "participant.h"
#include "participant_names.h"
#include "test_domain.h"

namespace shoal {
namespace {

using namespace std::chrono_literals;
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// What discovery told about one remote participant.
struct Seen {
  std::string name;
  std::multimap<std::string, std::string> properties;
};

// A listener of a plain participant: records every participant it discovers.
class Discovered : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    Seen s;
    s.name = info.info.m_participantName.to_string();
    for (const auto& p : info.info.m_properties) s.properties.emplace(p.first(), p.second());
    std::lock_guard lk(m_);
    seen_[s.name] = s;
  }
  bool has(const std::string& name) {
    std::lock_guard lk(m_);
    return seen_.count(name) > 0;
  }
  Seen get(const std::string& name) {
    std::lock_guard lk(m_);
    return seen_.at(name);
  }

 private:
  std::mutex m_;
  std::map<std::string, Seen> seen_;
};

// A participant as a program that is not Shoal makes it: default QoS (no
// profile, no properties of its own), on the test's domain.
struct PlainParticipant {
  Discovered listener;
  dds::DomainParticipant* p = nullptr;
  PlainParticipant() {
    dds::DomainParticipantQos qos;
    qos.name("plain observer");
    p = dds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<dds::DomainId_t>(test::test_domain_id()), qos, &listener);
  }
  ~PlainParticipant() {
    if (p) dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
};

std::string one(const Seen& s, const char* property) {
  EXPECT_EQ(s.properties.count(property), 1u) << property << " announced once";
  auto it = s.properties.find(property);
  return it == s.properties.end() ? std::string() : it->second;
}

TEST(ParticipantIdentity, APlainParticipantSeesTheNameAndPhysicalData) {
  PlainParticipant observer;
  ASSERT_NE(observer.p, nullptr);
  const std::string name = agent_participant_name({4, 5, 6});
  Participant shoal_part(test::options(name));
  ASSERT_TRUE(test::wait_for([&] { return observer.listener.has(name); }, 10000ms))
      << "no participant named '" << name << "' discovered";
  const Seen s = observer.listener.get(name);

  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  EXPECT_EQ(one(s, dds::parameter_policy_physical_data_host), host);
  const passwd* pw = ::getpwuid(::geteuid());
  ASSERT_NE(pw, nullptr);
  EXPECT_EQ(one(s, dds::parameter_policy_physical_data_user), pw->pw_name);
  const std::string process = one(s, dds::parameter_policy_physical_data_process);
  EXPECT_EQ(process, std::string(program_invocation_short_name) + ":" + std::to_string(::getpid()));
}

TEST(ParticipantIdentity, NamesSayTheRoleAndTheRobotsOrTroop) {
  EXPECT_EQ(agent_participant_name({4}), "shoal-agent robot 4");
  EXPECT_EQ(agent_participant_name({6, 4, 5}), "shoal-agent robots 4-6");
  EXPECT_EQ(agent_participant_name({1, 3, 5}), "shoal-agent robots 1,3,5");
  EXPECT_EQ(troop_participant_name(2), "shoal-agent troop 2");
}

}  // namespace
}  // namespace shoal
