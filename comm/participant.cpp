#include "participant.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/statistics/dds/domain/DomainParticipant.hpp>
#include <fastdds/statistics/dds/publisher/qos/DataWriterQos.hpp>

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>  // program_invocation_short_name (glibc)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "data_dirs.h"
#include "scenario/scenario_bounds.h"
#include "security.h"
#include "shoalTypeObject.h"

namespace shoal {

using namespace eprosima::fastdds::dds;

std::string default_profile_file() {
  if (const char* env = std::getenv("SHOAL_PROFILE"); env && *env) return env;
  return data_file("profiles", "default.xml");
}

std::vector<std::string> discovery_server_command(const std::string& address) {
  const auto colon = address.rfind(':');
  return {"/usr/bin/fast-discovery-server",
          "-i",
          "0",
          "-l",
          address.substr(0, colon),
          "-p",
          address.substr(colon + 1),
          "-x",
          data_file("profiles", "discovery-server.xml")};
}

std::uint32_t resolve_domain(int flag_value, std::uint32_t scenario_domain) {
  if (flag_value >= 0) return static_cast<std::uint32_t>(flag_value);
  if (const char* env = std::getenv("SHOAL_DOMAIN"); env && *env) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (*end != '\0' || v < 0 || v > kMaxDomainId)
      throw DdsError(std::string("SHOAL_DOMAIN=") + env + ": expected an integer in [0, " +
                     std::to_string(kMaxDomainId) + "]");
    return static_cast<std::uint32_t>(v);
  }
  return scenario_domain;
}

// Types generated with -typeobject would register their TypeObjects in every
// message constructor; the build takes those calls out (a locked map walk per
// message, cmake/RunFastddsgen.cmake), so they are registered here, once,
// before a process's first participant: one that discovers a remote endpoint
// before the types are known can crash (Fast DDS 2.9).
void register_types_once() {
  static std::once_flag once;
  std::call_once(once, [] { registershoalTypes(); });
}

Discovery parse_discovery(const std::string& s) {
  if (s == "simple") return Discovery::simple;
  if (s == "server") return Discovery::server;
  throw DdsError("--discovery " + s + ": expected simple or server");
}

std::string default_discovery_address(std::uint32_t domain) {
  return "127.0.0.1:" + std::to_string(11811 + domain);
}

namespace {

// Makes the participant a client of the Discovery Server at "IPv4:PORT" (the
// server started with id 0, whose GUID prefix is Fast DDS's default for it).
void use_discovery_server(DomainParticipantQos& qos, const std::string& address) {
  namespace rtps = eprosima::fastrtps::rtps;
  const auto colon = address.rfind(':');
  rtps::Locator_t at;
  int port = 0;
  try {
    port = colon == std::string::npos ? 0 : std::stoi(address.substr(colon + 1));
  } catch (const std::logic_error&) {
  }
  if (colon == std::string::npos || port <= 0 || port > 65535 ||
      !rtps::IPLocator::setIPv4(at, address.substr(0, colon)))
    throw DdsError("discovery server address '" + address + "': expected IPv4:PORT");
  at.port = static_cast<std::uint32_t>(port);
  rtps::RemoteServerAttributes server;
  rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
  server.metatrafficUnicastLocatorList.push_back(at);
  auto& d = qos.wire_protocol().builtin.discovery_config;
  d.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  d.m_DiscoveryServers.push_back(server);
}

void load_profiles(const std::string& file) {
  static std::mutex m;
  static std::string loaded;
  std::lock_guard lk(m);
  if (loaded == file) return;
  if (!std::filesystem::exists(file))
    throw DdsError("Fast DDS profile file " + file +
                   " does not exist (set --profile or SHOAL_PROFILE)");
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK)
    throw DdsError("Fast DDS profile file " + file +
                   " does not load: see the XML parser's message above");
  loaded = file;
}

// Sets a participant property to `value`. Not marked propagate: Fast DDS 2.9
// sends the three physical data properties in its discovery data whenever the
// participant has them (PDP::set_external_participant_properties_), and a
// propagated one would be sent a second time (tests/comm/test_participant_identity).
void set_property(DomainParticipantQos& qos, const std::string& name, const std::string& value) {
  auto& props = qos.properties().properties();
  for (auto& p : props)
    if (p.name() == name) {
      p.value(value);
      p.propagate(false);
      return;
    }
  props.emplace_back(name, value, false);
}

// Fast DDS fills the physical data properties only for programs compiled
// with FASTDDS_STATISTICS, and then with "host:<default domain>" as the host;
// Shoal sets them itself so that any participant's discovery (Fast DDS
// Monitor, a plain program) says which machine, user and process each one is.
// The process is "<program>:<pid>": the pid alone does not say which of a
// run's programs it is.
void set_physical_data(DomainParticipantQos& qos) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  std::string user;
  if (const passwd* pw = ::getpwuid(::geteuid()); pw && pw->pw_name) user = pw->pw_name;
  if (user.empty()) user = "uid " + std::to_string(::geteuid());
  const std::string process =
      std::string(program_invocation_short_name) + ":" + std::to_string(::getpid());
  set_property(qos, parameter_policy_physical_data_host, host);
  set_property(qos, parameter_policy_physical_data_user, user);
  set_property(qos, parameter_policy_physical_data_process, process);
}

std::vector<std::string> statistics_topics() {
  std::vector<std::string> topics;
  const std::string all = kStatisticsTopics;
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t end = std::min(all.find(';', at), all.size());
    topics.push_back(all.substr(at, end - at));
    at = end + 1;
  }
  return topics;
}

// Creates the statistics writers of kStatisticsTopics. Not through the
// fastdds.statistics property: its writers have Fast DDS's recommended QoS,
// whose 10 instances (2.9's default) keep the discovery events of the first
// 10 entities a participant discovers and drop the rest.
void enable_statistics(DomainParticipant* p) {
  namespace st = eprosima::fastdds::statistics::dds;
  DataWriterQos q = st::STATISTICS_DATAWRITER_QOS;  // reliable, transient local, pull mode
  q.resource_limits().max_instances = 4096;
  q.resource_limits().max_samples_per_instance = q.history().depth;
  q.resource_limits().max_samples = 4096 * q.history().depth;
  auto* sp = st::DomainParticipant::narrow(p);
  for (const std::string& topic : statistics_topics())
    if (!sp || sp->enable_statistics_datawriter(topic, q) != ReturnCode_t::RETCODE_OK)
      throw DdsError("cannot enable the Fast DDS statistics topic " + topic +
                     ": expected a Fast DDS built with FASTDDS_STATISTICS (Debian's is)");
}

// Deletes the statistics writers (those of --statistics and those of the
// fastdds.statistics property; the others are not there and say so) while
// the participant still runs. Deleting it with them deadlocked in Fast DDS
// 2.9 about 1 run in 10: a receive thread, holding its receiver's lock, wrote
// a peer's network latency into the statistics writer, whose lock teardown
// held, while teardown waited for that receiver's lock (gdb, shoal-agent).
void disable_statistics(DomainParticipant* p) {
  auto* sp = eprosima::fastdds::statistics::dds::DomainParticipant::narrow(p);
  if (!sp) return;
  for (const std::string& topic : statistics_topics()) sp->disable_statistics_datawriter(topic);
}

}  // namespace

Participant::Participant(const DdsOptions& o) {
  if (o.domain > kMaxDomainId)
    throw DdsError("domain " + std::to_string(o.domain) + ": expected 0.." +
                   std::to_string(kMaxDomainId));
  register_types_once();
  load_profiles(o.profile_file.empty() ? default_profile_file() : o.profile_file);
  auto* f = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  if (f->get_participant_qos_from_profile(o.participant_profile, qos) != ReturnCode_t::RETCODE_OK)
    throw DdsError("no participant profile '" + o.participant_profile + "' in the profile file");
  if (!o.name.empty()) qos.name(o.name);
  set_physical_data(qos);
  if (o.discovery == Discovery::server)
    use_discovery_server(qos, o.discovery_address.empty() ? default_discovery_address(o.domain)
                                                          : o.discovery_address);
  if (!o.keystore.empty()) {
    set_security_properties(qos, o.keystore, o.identity);
    handshakes_ = std::make_unique<HandshakeWatch>();
  }
  // The listener takes participant events only (discovery, authentication).
  p_ = f->create_participant(o.domain, qos, handshakes_.get(), StatusMask::none());
  if (!p_ && !o.keystore.empty())
    throw DdsError("cannot create a participant on domain " + std::to_string(o.domain) + ": " +
                   secure_participant_refused(o.keystore, o.identity));
  if (!p_) throw DdsError("cannot create a participant on domain " + std::to_string(o.domain));
  const auto& props = qos.properties().properties();
  statistics_ = o.statistics || std::any_of(props.begin(), props.end(), [](const auto& p) {
                  return p.name() == "fastdds.statistics";
                });
  if (!o.statistics) return;
  try {
    enable_statistics(p_);
  } catch (const DdsError&) {
    f->delete_participant(p_);  // the destructor does not run for a constructor that throws
    throw;
  }
}

Participant::~Participant() {
  if (!p_) return;
  // Only where there are some: on a participant without them, asking to
  // disable them crashed (shoal monitor's, Fast DDS 2.9).
  if (statistics_) disable_statistics(p_);
  p_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p_);
}

std::string Participant::guid() const {
  std::ostringstream o;
  o << p_->guid().guidPrefix;
  return o.str();
}

Publisher* Participant::publisher(const std::string& partition) {
  auto it = publishers_.find(partition);
  if (it != publishers_.end()) return it->second;
  PublisherQos q = PUBLISHER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  auto* pub = p_->create_publisher(q);
  if (!pub) throw DdsError("cannot create a publisher in partition " + partition);
  publishers_[partition] = pub;
  return pub;
}

Subscriber* Participant::subscriber(const std::string& partition) {
  auto it = subscribers_.find(partition);
  if (it != subscribers_.end()) return it->second;
  SubscriberQos q = SUBSCRIBER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  auto* sub = p_->create_subscriber(q);
  if (!sub) throw DdsError("cannot create a subscriber in partition " + partition);
  subscribers_[partition] = sub;
  return sub;
}

}  // namespace shoal
