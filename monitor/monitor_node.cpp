#include "monitor_node.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "method/messages.h"
#include "run_protocol.h"
#include "topics.h"

namespace shoal::monitor {

using namespace eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace tp = shoal::topics;

namespace {

template <class G>
std::string text(const G& guid) {
  std::ostringstream o;
  o << guid;
  return o.str();
}

std::string mode_name(std::uint8_t m) {
  return m < kTroopModeCount ? to_string(static_cast<TroopMode>(m)) : "unknown";
}
std::string maneuver_name(std::uint8_t m) {
  return m < kManeuverCount ? to_string(static_cast<Maneuver>(m)) : "unknown";
}

// The run's bookkeeping, read from the start: nothing waits for its writers'
// matches (comm/wiring.h lists every count a process waits for).
bool control_topic(const std::string& topic) {
  return topic == tp::kRunStatus || topic == tp::kScenario;
}

}  // namespace

/// Discovery callbacks run on Fast DDS's threads: they only note what they
/// saw; poll() makes the readers.
class DiscoveryListener : public DomainParticipantListener {
 public:
  explicit DiscoveryListener(MonitorNode& node) : node_(node) {}
  void on_participant_discovery(DomainParticipant* p,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (watch_) watch_->on_participant_discovery(p, rtps::ParticipantDiscoveryInfo(info));
    const std::string guid = text(info.info.m_guid.guidPrefix);
    if (guid == self_) return;
    using S = rtps::ParticipantDiscoveryInfo;
    if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
      node_.state_.participant_gone(guid);
      return;
    }
    std::map<std::string, std::string> props;
    for (const auto& kv : info.info.m_properties) props[kv.first()] = kv.second();
    node_.state_.participant(guid, info.info.m_participantName.to_string(), props);
  }
  void onParticipantAuthentication(DomainParticipant* p,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (watch_) watch_->onParticipantAuthentication(p, std::move(info));
  }
  void on_publisher_discovery(DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const auto& w = info.info;
    const std::string guid = text(w.guid());
    if (text(w.guid().guidPrefix) == self_) return;
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      node_.state_.writer_gone(guid);
      std::lock_guard lk(node_.m_);
      writers_.erase(guid);
      return;
    }
    const auto partitions = w.m_qos.m_partition.names();
    const std::string topic = w.topicName().to_string();
    node_.state_.writer(guid, text(w.guid().guidPrefix), topic, partitions);
    {
      std::lock_guard lk(node_.m_);
      if (writers_.emplace(guid, std::pair{topic, partitions}).second) ++node_.writers_discovered_;
    }
    for (const auto& p : partitions) node_.wanted({topic, w.typeName().to_string(), p});
  }
  std::string self_;
  HandshakeWatch* watch_ = nullptr;  ///< the participant's, secure only
  // writer GUID -> (topic, partitions), under node_.m_
  std::map<std::string, std::pair<std::string, std::vector<std::string>>> writers_;

 private:
  MonitorNode& node_;
};

/// One reader's listener: counts every sample for the rates and hands it to
/// the state. Taking in the listener stamps a sample when it arrives, not when
/// the main loop comes round.
class SampleListener : public DataReaderListener {
 public:
  using Take = std::function<void(DataReader*, Seconds)>;
  SampleListener(Take take, std::function<Seconds()> now)
      : take_(std::move(take)), now_(std::move(now)) {}
  void on_data_available(DataReader* r) override { take_(r, now_()); }

 private:
  Take take_;
  std::function<Seconds()> now_;
};

namespace {

// Takes every valid sample of type M waiting on r, counting and handing each.
template <class M, class F>
SampleListener::Take taker(MonitorState& state, const std::string& topic,
                           const std::string& partition, F f) {
  return [&state, topic, partition, f](DataReader* r, Seconds at) {
    M m;
    SampleInfo info;
    while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      state.sample(topic, partition, at);
      f(m, at);
    }
  };
}

}  // namespace

MonitorNode::MonitorNode(const DdsOptions& dds, MonitorState& state) : dds_(dds), state_(state) {
  join();
}

MonitorNode::~MonitorNode() {
  leave();
}

void MonitorNode::join() {
  discovery_ = std::make_unique<DiscoveryListener>(*this);
  // Made disabled, so that the listener is in place before discovery starts
  // and no participant that is already there goes unseen.
  auto* f = DomainParticipantFactory::get_instance();
  DomainParticipantFactoryQos fq;
  f->get_qos(fq);
  fq.entity_factory().autoenable_created_entities = false;
  f->set_qos(fq);
  DdsOptions o = dds_;
  if (o.name.empty()) o.name = "shoal-monitor";
  try {
    part_ = std::make_unique<Participant>(o);
  } catch (...) {
    fq.entity_factory().autoenable_created_entities = true;
    f->set_qos(fq);
    throw;
  }
  fq.entity_factory().autoenable_created_entities = true;
  f->set_qos(fq);
  ++joins_;
  discovery_->self_ = part_->guid();
  discovery_->watch_ = part_->handshake_watch();
  part_->raw()->set_listener(discovery_.get(), StatusMask::none());
  if (part_->raw()->enable() != ReturnCode_t::RETCODE_OK)
    throw DdsError("cannot enable the monitor's participant on domain " + std::to_string(o.domain));
}

// Everything made goes with the participant; what the state learnt stays.
void MonitorNode::leave() {
  // Readers go before their listeners, the participant before the listener.
  if (part_) {
    part_->raw()->set_listener(nullptr);
    part_->raw()->delete_contained_entities();
  }
  part_.reset();
  std::lock_guard lk(m_);
  pending_.clear();
  made_keys_.clear();
  made_.clear();
  subscribers_.clear();
  topics_.clear();
  types_.clear();
  listeners_.clear();
}

// Wired: a run is running and every reader on its data matches every writer
// discovered there. Until then a dead handshake may be what is missing.
bool MonitorNode::wired() const {
  return !state_.started_runs().empty() && data_readers() > 0 &&
         data_readers_matched() == data_readers();
}

// As a secure agent does (comm/handshake_watch.h): a handshake with one of
// Shoal's processes that Fast DDS 2.9.1 left unfinished is only ever done by
// a new participant. Foreign participants (another CA's) are not waited for.
void MonitorNode::rejoin_if_a_handshake_died() {
  if (joins_ >= kMaxJoins) return;
  // Cheap first: an unsecured monitor has no handshakes, and wired() asks
  // every reader for its matches, on every poll.
  const auto dead = part_->dead_shoal_handshakes();
  if (dead.empty() || wired()) return;
  spdlog::warn(rejoin_warning(dead, joins_ + 1));
  leave();
  std::this_thread::sleep_for(std::chrono::duration<double>(rejoin_pause_s()));
  join();
}

Seconds MonitorNode::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void MonitorNode::wanted(Wanted w) {
  const auto rp = split_partition(w.partition);
  if (!rp || !state_.wants(rp->run)) return;
  std::lock_guard lk(m_);
  if (made_keys_.count({w.topic, w.partition})) return;
  pending_.push_back(std::move(w));
}

void MonitorNode::poll() {
  rejoin_if_a_handshake_died();
  std::vector<Wanted> todo;
  {
    std::lock_guard lk(m_);
    todo.swap(pending_);
  }
  const auto started = state_.started_runs();
  std::vector<Wanted> later;
  for (auto& w : todo) {
    const auto rp = split_partition(w.partition);
    {
      std::lock_guard lk(m_);
      if (made_keys_.count({w.topic, w.partition})) continue;
    }
    if (!control_topic(w.topic) && !started.count(rp->run)) {
      later.push_back(std::move(w));
      continue;
    }
    make_reader(w);
  }
  std::lock_guard lk(m_);
  for (auto& w : later) pending_.push_back(std::move(w));
}

Subscriber* MonitorNode::subscriber(const std::string& partition) {
  auto it = subscribers_.find(partition);
  if (it != subscribers_.end()) return it->second;
  SubscriberQos q = SUBSCRIBER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  auto* s = part_->raw()->create_subscriber(q);
  if (!s) throw DdsError("cannot create a subscriber in partition " + partition);
  subscribers_[partition] = s;
  return s;
}

Topic* MonitorNode::topic(const std::string& name, const std::string& type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  auto* t = part_->raw()->create_topic(name, type, TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

void MonitorNode::make_reader(const Wanted& w) {
  const auto rp = split_partition(w.partition);
  const std::string run = rp->run, topic = w.topic, part = w.partition;
  MonitorState& st = state_;
  SampleListener::Take take;
  std::string profile;
  // Only Shoal's own types, by their registered names: a foreign program's
  // topic of the same name but another type is left alone.
  auto want = [&](auto tag, const char* shoal_topic, const char* prof, auto f) {
    using M = typename decltype(tag)::type;
    if (topic != shoal_topic || w.type != TopicType<M>::name) return;
    if (types_.insert(TopicType<M>::name).second &&
        type_support<M>().register_type(part_->raw(), TopicType<M>::name) !=
            ReturnCode_t::RETCODE_OK)
      throw DdsError(std::string("cannot register type ") + TopicType<M>::name);
    take = taker<M>(st, topic, part, f);
    profile = prof;
  };
  using msg::Arbitration, msg::CoordinatorTick, msg::GroupInfo, msg::LocalInfo, msg::Ready,
      msg::RobotState, msg::RunStatus, msg::ScenarioText, msg::WheelCommand;
  const auto none = [](const auto&, Seconds) {};
  want(std::type_identity<RobotState>{}, tp::kRobotState, "state_reader",
       [&st, run](const RobotState& m, Seconds at) {
         st.robot_state(run, m.troop_id(), m.robot_id(), m.tick(), m.arrived(), m.lost(), at);
       });
  want(std::type_identity<WheelCommand>{}, tp::kWheelCommand, "command_reader",
       [&st, run](const WheelCommand& m, Seconds at) {
         st.wheel_command(run, m.robot_id(), m.tick(), at);
       });
  want(std::type_identity<LocalInfo>{}, tp::kLocalInfo, "info_reader",
       [&st, run](const LocalInfo& m, Seconds) {
         st.local_info(run, m.troop_id(), m.leader_id(), mode_name(m.mode()), m.priority(),
                       maneuver_name(m.maneuver()));
       });
  want(std::type_identity<GroupInfo>{}, tp::kGroupInfo, "info_reader",
       [&st, run](const GroupInfo& m, Seconds) {
         st.group_info(run, m.troop_id(), m.leader_id(), mode_name(m.mode()), m.plan_rank());
       });
  want(std::type_identity<Arbitration>{}, tp::kArbitration, "info_reader",
       [&st, run](const Arbitration& m, Seconds) {
         st.arbitration(run, m.cluster_id(), m.priority(), m.active(), m.standby());
       });
  want(std::type_identity<CoordinatorTick>{}, tp::kCoordinatorTick, "info_reader", none);
  want(std::type_identity<Ready>{}, tp::kReady, "run_reader", none);
  want(std::type_identity<RunStatus>{}, tp::kRunStatus, "run_reader",
       [&st, run](const RunStatus& m, Seconds at) { st.run_status(run, m.tick(), m.phase(), at); });
  want(std::type_identity<ScenarioText>{}, tp::kScenario, "run_reader",
       [&st, run](const ScenarioText& m, Seconds) {
         try {
           const auto r = run::from_msg(m);
           if (r.run_id != run) return;  // a Scenario in another run's partition
           std::vector<std::pair<std::uint32_t, std::uint32_t>> troops;
           for (const auto& t : r.scenario.troops)
             troops.emplace_back(t.id, static_cast<std::uint32_t>(t.robots.size()));
           st.scenario(run, r.scenario.name, run::to_string(r.mode), r.rate_hz, troops);
         } catch (const std::exception& e) {
           spdlog::warn("run {}: a Scenario sample that does not validate: {}", run, e.what());
         }
       });
  {
    std::lock_guard lk(m_);
    made_keys_.insert({topic, part});
  }
  if (!take) return;  // not one of Shoal's: its writers are listed, its samples not read
  DataReaderQos q;
  Subscriber* sub = subscriber(part);
  if (sub->get_datareader_qos_from_profile(profile, q) != ReturnCode_t::RETCODE_OK)
    throw DdsError("no data_reader profile '" + profile + "' in the profile file");
  // Best effort: the writers never wait for the monitor, nor resend to it.
  q.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  // The Scenario is written once, before tick 0: a monitor attached later
  // still gets it from the writer's history. Everything else only live.
  q.durability().kind =
      topic == tp::kScenario ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  auto listener = std::make_unique<SampleListener>(std::move(take), [this] { return now(); });
  auto* r = sub->create_datareader(this->topic(topic, w.type), q, listener.get(),
                                   StatusMask::data_available());
  if (!r) throw DdsError("cannot create a reader on " + topic + " in " + part);
  state_.reading(topic, part);
  // Not held while the reader is made: a discovery callback waiting for it
  // while Fast DDS waits for that callback's thread would deadlock.
  std::lock_guard lk(m_);
  made_.push_back({topic, part, control_topic(topic), r});
  listeners_.push_back(std::move(listener));
}

std::size_t MonitorNode::writers_on(const std::string& topic, const std::string& partition) const {
  std::size_t n = 0;
  for (const auto& [g, w] : discovery_->writers_)
    if (w.first == topic)
      for (const auto& p : w.second) n += p == partition;
  return n;
}

std::size_t MonitorNode::data_readers() const {
  std::lock_guard lk(m_);
  std::size_t n = 0;
  for (const auto& r : made_) n += !r.control;
  return n;
}

std::size_t MonitorNode::data_readers_matched() const {
  std::lock_guard lk(m_);
  std::size_t n = 0;
  for (const auto& r : made_) {
    if (r.control) continue;
    SubscriptionMatchedStatus st;
    r.reader->get_subscription_matched_status(st);
    n += static_cast<std::size_t>(st.current_count) >= writers_on(r.topic, r.partition);
  }
  return n;
}

}  // namespace shoal::monitor
