#pragma once
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace shoal {

/// How long a secure participant waits for a DDS-Security handshake with a
/// participant it has discovered before it takes that handshake for dead. On
/// this 2-core machine under load every handshake of a run that completed did
/// so within 1.3 s of discovery; one not done after 60 s never was.
inline constexpr double kHandshakeDeadAfterSeconds = 8.0;

/// How many participants a secure process makes at most: one, and a new one
/// each time a DDS-Security handshake with a peer died before the process was
/// wired; the last one waits its full time as before.
inline constexpr int kMaxJoins = 4;
/// A new participant waits up to this long (uniformly drawn) before it is
/// made: both ends of a dead handshake make one, and must not meet at the
/// same moment again.
inline constexpr double kRejoinJitterSeconds = 3.0;

/// A wait drawn uniformly in [0, kRejoinJitterSeconds).
double rejoin_pause_s();
/// What a process logs when it joins with participant number `next_join`
/// because the handshakes with `peers` (GUID prefixes) are dead.
std::string rejoin_warning(const std::vector<std::string>& peers, int next_join);

/// The participant listener of a secure participant: which discovered
/// participants it has not authenticated yet, and since when.
///
/// Why: Debian's Fast DDS 2.9.1 can leave the PKI-DH handshake between two
/// participants that discover each other at the same moment unfinished for
/// good (neither side ever reports it authorized or refused). A process with
/// such a peer never wires up, and Fast DDS 2.9.1 has no way to start a
/// handshake again but a new participant (docs/security.md). A peer refused
/// (another CA) or unsecured is not waited for.
class HandshakeWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  /// The GUID prefixes of the participants discovered more than `after_s`
  /// ago and still not authenticated; `shoal_only`: only those whose
  /// participant name is one of Shoal's processes' (shoal-*).
  std::vector<std::string> dead(double after_s, bool shoal_only = false) const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    Clock::time_point since;  ///< discovered at
    bool shoal;               ///< named as one of Shoal's processes
  };
  mutable std::mutex m_;
  std::map<std::string, Pending> pending_;  ///< by GUID prefix
};

}  // namespace shoal
