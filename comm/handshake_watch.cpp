#include "handshake_watch.h"

#include <random>
#include <sstream>

namespace shoal {

namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string prefix(const rtps::GUID_t& g) {
  std::ostringstream o;
  o << g.guidPrefix;
  return o.str();
}

}  // namespace

// A secure participant is reported here when its announcement arrives, before
// any handshake; it is reported again (CHANGED) once authenticated, and
// REMOVED or DROPPED when it goes.
void HandshakeWatch::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                              rtps::ParticipantDiscoveryInfo&& info) {
  using S = rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  const std::string who = prefix(info.info.m_guid);
  std::lock_guard lk(m_);
  // A participant without an identity token (an unsecured one) is never
  // handshaken with: it is not waited for.
  if (info.status == S::DISCOVERED_PARTICIPANT && !info.info.identity_token_.class_id().empty())
    pending_.try_emplace(who, Pending{Clock::now(), info.info.m_participantName.to_string().rfind(
                                                        "shoal-", 0) == 0});
  else if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT)
    pending_.erase(who);
}

void HandshakeWatch::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                                 rtps::ParticipantAuthenticationInfo&& info) {
  std::lock_guard lk(m_);
  pending_.erase(prefix(info.guid));
}

std::vector<std::string> HandshakeWatch::dead(double after_s, bool shoal_only) const {
  const auto before = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(after_s));
  std::vector<std::string> out;
  std::lock_guard lk(m_);
  for (const auto& [who, p] : pending_)
    if (p.since < before && (p.shoal || !shoal_only)) out.push_back(who);
  return out;
}

double rejoin_pause_s() {
  thread_local std::mt19937 rng{std::random_device{}()};
  return std::uniform_real_distribution<double>(0, kRejoinJitterSeconds)(rng);
}

std::string rejoin_warning(const std::vector<std::string>& peers, int next_join) {
  std::string who;
  for (const auto& p : peers) who += (who.empty() ? "" : ", ") + p;
  std::ostringstream o;
  o << "the DDS-Security handshake with participant(s) " << who << " is not done "
    << kHandshakeDeadAfterSeconds
    << " s after discovery (Fast DDS 2.9.1 leaves it so for good): joining with a new "
       "participant ("
    << next_join << " of " << kMaxJoins << ")";
  return o.str();
}

}  // namespace shoal
