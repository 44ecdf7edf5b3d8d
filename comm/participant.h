#pragma once
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "guarded_type_support.h"
#include "handshake_watch.h"
#include "shoalPubSubTypes.h"
#include "wakeup.h"

namespace shoal {

/// How participants find each other. simple: multicast announcements, every
/// participant to every other (SPDP/SEDP). server: each participant is a
/// client of a Fast DDS Discovery Server at `discovery_address`, which hands
/// it only the endpoints it has a topic in common with.
enum class Discovery { simple, server };

/// Which XML profiles a process uses: the file, and the participant profile in it.
struct DdsOptions {
  std::uint32_t domain = 0;
  std::string profile_file;  ///< empty: $SHOAL_PROFILE, else the default profile shipped
  std::string participant_profile = "shoal_participant";
  std::string name;  ///< participant name, for monitoring tools
  Discovery discovery = Discovery::simple;
  std::string discovery_address;  ///< server mode: IPv4:PORT; empty: the domain's default
  /// Fast DDS statistics writers on (kStatisticsTopics): what Fast DDS Monitor shows.
  bool statistics = false;
  /// DDS-Security: a keystore folder (keystore.h) and the identity in it; empty: unsecured.
  std::string keystore;
  std::string identity;
};

/// The statistics topics --statistics enables, ';'-separated as the participant
/// property fastdds.statistics takes them (fastdds/statistics/topic_names.hpp).
inline constexpr const char* kStatisticsTopics =
    "_fastdds_statistics_history2history_latency;_fastdds_statistics_network_latency;"
    "_fastdds_statistics_publication_throughput;_fastdds_statistics_subscription_throughput;"
    "_fastdds_statistics_discovered_entity;_fastdds_statistics_physical_data";

/// "simple" or "server"; throws DdsError naming the value and what is expected.
Discovery parse_discovery(const std::string& s);
/// The Discovery Server address a run on `domain` uses unless told otherwise:
/// 127.0.0.1, port 11811 + domain, so that runs on different domains never share one.
std::string default_discovery_address(std::uint32_t domain);

/// From this many agent processes on, `--discovery auto` (shoal run, the bare
/// loop) uses a Discovery Server: with simple discovery every participant
/// announces itself and its endpoints to every other one, which a hundred
/// processes on two cores do not get through in time.
inline constexpr std::size_t kServerFromProcesses = 48;
/// The command that starts the Discovery Server for `address` ("IPv4:PORT"):
/// fast-discovery-server with id 0 and the shipped discovery-server.xml (data_dirs.h).
/// Debian's `fastdds discovery` wrapper looks for the tool in the wrong place
/// ("fast-discovery-server tool not found!"), so the server itself is called.
std::vector<std::string> discovery_server_command(const std::string& address);

/// The default profiles file: $SHOAL_PROFILE when set, else the shipped default.xml
/// (data_dirs.h: beside the executable, or $SHOAL_DATA_DIR); DataFileMissing if absent.
std::string default_profile_file();
/// Domain from --domain, else $SHOAL_DOMAIN, else the scenario's.
std::uint32_t resolve_domain(int flag_value, std::uint32_t scenario_domain);

/// Error setting up DDS entities (a profile that does not load, a domain in use...).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class M>
struct TopicType;
#define SHOAL_TOPIC_TYPE(M)                                \
  template <>                                              \
  struct TopicType<msg::M> {                               \
    using Support = GuardedSupport<msg::M##PubSubType>;    \
    static constexpr const char* name = "shoal::msg::" #M; \
  }
SHOAL_TOPIC_TYPE(RobotState);
SHOAL_TOPIC_TYPE(WheelCommand);
SHOAL_TOPIC_TYPE(LocalInfo);
SHOAL_TOPIC_TYPE(GroupInfo);
SHOAL_TOPIC_TYPE(Arbitration);
SHOAL_TOPIC_TYPE(CoordinatorTick);
SHOAL_TOPIC_TYPE(RunStatus);
SHOAL_TOPIC_TYPE(ScenarioText);
SHOAL_TOPIC_TYPE(Ready);
SHOAL_TOPIC_TYPE(AgentReport);
#undef SHOAL_TOPIC_TYPE

template <class M>
class Writer {
 public:
  explicit Writer(eprosima::fastdds::dds::DataWriter* w) : w_(w) {}
  bool write(const M& m) { return w_->write(const_cast<M*>(&m)); }
  /// How many readers this writer is matched with now.
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    w_->get_publication_matched_status(st);
    return st.current_count;
  }
  eprosima::fastdds::dds::DataWriter* raw() const { return w_; }

 private:
  eprosima::fastdds::dds::DataWriter* w_;
};

/// A reader that rings a Wakeup on data and hands samples over in take().
template <class M>
class Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit Reader(Wakeup* wake) : wake_(wake) {}
  void attach(eprosima::fastdds::dds::DataReader* r) { r_ = r; }
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    if (wake_) wake_->ring();
  }
  /// Calls f(sample) for every valid sample waiting, oldest first.
  template <class F>
  std::size_t take(F&& f) {
    std::size_t n = 0;
    M m;
    eprosima::fastdds::dds::SampleInfo info;
    while (r_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      f(m);
      ++n;
    }
    return n;
  }
  /// Calls f(sample, info) for every valid sample waiting, oldest first: for
  /// readers that must know which writer a sample came from.
  template <class F>
  std::size_t take_with_info(F&& f) {
    std::size_t n = 0;
    M m;
    eprosima::fastdds::dds::SampleInfo info;
    while (r_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      f(m, info);
      ++n;
    }
    return n;
  }
  /// How many writers this reader is matched with now.
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus st;
    r_->get_subscription_matched_status(st);
    return st.current_count;
  }
  eprosima::fastdds::dds::DataReader* raw() const { return r_; }

 private:
  Wakeup* wake_;
  eprosima::fastdds::dds::DataReader* r_ = nullptr;
};

/// The TypeSupport of M as Shoal registers it: the types are generated with
/// TypeObjects, but a participant does not announce them (TypeInformation in
/// its endpoint discovery data), because Fast DDS 2.9's Discovery Server
/// segfaults on those announcements and other vendors reject them.
template <class M>
eprosima::fastdds::dds::TypeSupport type_support() {
  eprosima::fastdds::dds::TypeSupport ts(new typename TopicType<M>::Support());
  ts->auto_fill_type_information(false);
  ts->auto_fill_type_object(false);
  return ts;
}

/// Registers Shoal's IDL TypeObjects with Fast DDS, once per process. Call it
/// before any participant exists and before threads build messages.
void register_types_once();

/// One DomainParticipant with Shoal's types registered, and factories for the
/// typed endpoints of every topic. Entities are torn down in the destructor.
class Participant {
 public:
  explicit Participant(const DdsOptions& o);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The GUID prefix, as monitoring tools print it.
  std::string guid() const;
  eprosima::fastdds::dds::DomainParticipant* raw() const { return p_; }
  /// Secure: the peers whose handshake is dead (handshake_watch.h), by GUID
  /// prefix; unsecured: none.
  std::vector<std::string> dead_handshakes() const {
    return handshakes_ ? handshakes_->dead(kHandshakeDeadAfterSeconds) : std::vector<std::string>{};
  }
  /// The same, of Shoal's processes only (named shoal-*): a participant that
  /// needs only the run's processes need not wait for a foreign one (another
  /// CA's, whose handshake fails without Fast DDS saying so).
  std::vector<std::string> dead_shoal_handshakes() const {
    return handshakes_ ? handshakes_->dead(kHandshakeDeadAfterSeconds, true)
                       : std::vector<std::string>{};
  }
  /// Secure: the listener that keeps dead_handshakes(); a listener set in its
  /// place must pass it the participant events. Unsecured: null.
  HandshakeWatch* handshake_watch() const { return handshakes_.get(); }

  /// A writer on `topic` in `partition`, with the QoS of the XML data_writer
  /// profile named `profile`.
  template <class M>
  std::unique_ptr<Writer<M>> writer(const std::string& topic, const std::string& partition,
                                    const std::string& profile) {
    auto* w = publisher(partition)->create_datawriter_with_profile(this->topic<M>(topic), profile);
    if (!w) throw DdsError("cannot create a writer on " + topic + " with profile " + profile);
    return std::make_unique<Writer<M>>(w);
  }
  /// The Participant keeps the reader (its listener) alive as long as the DDS
  /// reader exists, so dropping the returned pointer early is safe; `wake` must
  /// outlive the Participant.
  template <class M>
  std::shared_ptr<Reader<M>> reader(const std::string& topic, const std::string& partition,
                                    const std::string& profile, Wakeup* wake) {
    auto reader = std::make_shared<Reader<M>>(wake);
    auto* r = subscriber(partition)->create_datareader_with_profile(
        this->topic<M>(topic), profile, reader.get(),
        eprosima::fastdds::dds::StatusMask::data_available());
    if (!r) throw DdsError("cannot create a reader on " + topic + " with profile " + profile);
    reader->attach(r);
    listeners_.push_back(reader);
    return reader;
  }

 private:
  template <class M>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    using TT = TopicType<M>;
    auto ts = type_support<M>();
    if (ts.register_type(p_, TT::name) != ReturnCode_t::RETCODE_OK)
      throw DdsError(std::string("cannot register type ") + TT::name);
    auto* t = p_->create_topic(name, TT::name, eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
    if (!t) throw DdsError("cannot create topic " + name);
    topics_[name] = t;
    return t;
  }
  eprosima::fastdds::dds::Publisher* publisher(const std::string& partition);
  eprosima::fastdds::dds::Subscriber* subscriber(const std::string& partition);

  std::unique_ptr<HandshakeWatch> handshakes_;  ///< secure only; outlives p_
  eprosima::fastdds::dds::DomainParticipant* p_ = nullptr;
  bool statistics_ = false;  ///< it has statistics writers (--statistics or the profile's property)
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> subscribers_;
  std::vector<std::shared_ptr<eprosima::fastdds::dds::DataReaderListener>> listeners_;
};

}  // namespace shoal
