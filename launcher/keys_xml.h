#pragma once
#include <string>

#include "keys_plan.h"

/// The DDS-Security XML documents of a keystore, before they are signed. The
/// schemas are order-strict (Fast DDS 2.9 rejects an element out of place),
/// so the elements are written in the order of the OMG schemas.
namespace shoal::keys {

/// Governance for every domain: only authenticated participants join,
/// discovery and liveliness are encrypted, and every topic's data and
/// metadata are encrypted and access-controlled. Every participant must hold
/// the same signed file, byte for byte.
std::string governance_xml();

/// The permissions of one identity whose certificate subject is `subject`
/// (RFC 2253 order, as `openssl x509 -nameopt RFC2253` prints it), valid from
/// `not_before` to `not_after` (UTC, YYYY-MM-DDTHH:MM:SS). One allow_rule per
/// grant: Fast DDS pools the partitions of all the criteria of one rule, so
/// two grants in one rule would allow each topic in the other's partition.
std::string permissions_xml(const Identity& id, const std::string& subject,
                            const std::string& not_before, const std::string& not_after);

}  // namespace shoal::keys
