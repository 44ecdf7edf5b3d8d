#include "bare_loop_dds.h"

#include "bare_loop.h"

#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

namespace bare {

shoal::DdsOptions dds_options(const Options& o, const std::string& name) {
  shoal::DdsOptions d;
  d.domain = static_cast<std::uint32_t>(o.domain);
  d.profile_file = o.profile;
  d.name = name;
  d.discovery = shoal::parse_discovery(o.discovery);  // resolved by the simulator
  return d;
}

Node::~Node() {
  // Detached before the participant deletes the entities the conditions belong to.
  for (auto* w : writers_) waitset_.detach_condition(w->get_statuscondition());
  for (auto* r : readers_) waitset_.detach_condition(r->get_statuscondition());
}

void Node::watch(dds::StatusCondition& c, const dds::StatusMask& m) {
  c.set_enabled_statuses(m);
  if (waitset_.attach_condition(c) != ReturnCode_t::RETCODE_OK)
    throw shoal::DdsError("cannot attach a status condition to the WaitSet");
}

void Node::matching_done() {
  for (auto* w : writers_) waitset_.detach_condition(w->get_statuscondition());
  for (auto* r : readers_)
    r->get_statuscondition().set_enabled_statuses(dds::StatusMask::data_available());
}

bool Node::wait(double timeout_s) {
  const auto sec = static_cast<std::int32_t>(timeout_s);
  const auto nsec = static_cast<std::uint32_t>((timeout_s - sec) * 1e9);
  return waitset_.wait(active_, eprosima::fastrtps::Duration_t(sec, nsec)) ==
         ReturnCode_t::RETCODE_OK;
}

dds::Publisher* Node::publisher(const std::string& partition) {
  if (auto it = pubs_.find(partition); it != pubs_.end()) return it->second;
  dds::PublisherQos q = dds::PUBLISHER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  auto* p = part_.raw()->create_publisher(q);
  if (!p) throw shoal::DdsError("cannot create a publisher in partition " + partition);
  return pubs_[partition] = p;
}

dds::Subscriber* Node::subscriber(const std::string& partition) {
  if (auto it = subs_.find(partition); it != subs_.end()) return it->second;
  dds::SubscriberQos q = dds::SUBSCRIBER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  auto* s = part_.raw()->create_subscriber(q);
  if (!s) throw shoal::DdsError("cannot create a subscriber in partition " + partition);
  return subs_[partition] = s;
}

int matched(dds::DataReader* r) {
  dds::SubscriptionMatchedStatus s;
  r->get_subscription_matched_status(s);
  return s.current_count;
}

int matched(dds::DataWriter* w) {
  dds::PublicationMatchedStatus s;
  w->get_publication_matched_status(s);
  return s.current_count;
}

}  // namespace bare
