#pragma once
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

/// DDS-Security for a participant: the builtin plugins of Fast DDS (PKI-DH
/// authentication, Access-Permissions, AES-GCM-GMAC), with the files of one
/// identity of a Shoal keystore (keystore.h).
namespace shoal {

/// Sets the dds.sec.* properties of `qos` to identity `identity` of the
/// keystore `dir`. Fast DDS takes only absolute file:// URIs, so the paths are
/// made absolute here. Throws DdsError naming the file that is missing and
/// what the keystore was expected to hold.
void set_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                             const std::string& dir, const std::string& identity);

/// What to say when Fast DDS refused to create a secure participant: it logs
/// only a generic error for an expired certificate, a subject that does not
/// match the permissions, or files signed by another CA.
std::string secure_participant_refused(const std::string& dir, const std::string& identity);

}  // namespace shoal
