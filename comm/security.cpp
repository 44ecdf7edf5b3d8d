#include "security.h"

#include <filesystem>

#include "keystore.h"
#include "participant.h"

namespace fs = std::filesystem;

namespace shoal {

namespace {

// file:// and absolute: Fast DDS 2.9 takes a relative path, or a path without
// the scheme, and then fails participant creation with a generic error.
std::string file_uri(const fs::path& dir, const std::string& identity, const char* file) {
  const fs::path p = fs::absolute(identity.empty() ? dir / file : dir / identity / file);
  if (!fs::is_regular_file(p))
    throw DdsError("--secure " + dir.string() + ": " + p.string() +
                   " does not exist; expected a keystore made by `shoal keys` for this run" +
                   (identity.empty() ? "" : ", holding identity " + identity));
  return "file://" + p.lexically_normal().string();
}

void set(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& name,
         const std::string& value) {
  qos.properties().properties().emplace_back(name, value);
}

}  // namespace

void set_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                             const std::string& dir, const std::string& identity) {
  namespace ks = keystore;
  if (!ks::valid_identity(identity))
    throw DdsError("--identity '" + identity +
                   "': expected a keystore identity (letters, digits, '-', '_')");
  if (!fs::is_directory(dir))
    throw DdsError("--secure " + dir + ": not a folder; expected a keystore made by `shoal keys`");
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  set(qos, "dds.sec.auth.plugin", "builtin.PKI-DH");
  set(qos, auth + "identity_ca", file_uri(dir, "", ks::kIdentityCa));
  set(qos, auth + "identity_certificate", file_uri(dir, identity, ks::kCertificate));
  set(qos, auth + "private_key", file_uri(dir, identity, ks::kPrivateKey));
  set(qos, "dds.sec.access.plugin", "builtin.Access-Permissions");
  set(qos, access + "permissions_ca", file_uri(dir, "", ks::kPermissionsCa));
  set(qos, access + "governance", file_uri(dir, "", ks::kGovernance));
  set(qos, access + "permissions", file_uri(dir, identity, ks::kPermissions));
  set(qos, "dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

std::string secure_participant_refused(const std::string& dir, const std::string& identity) {
  return "Fast DDS refused identity " + identity + " of keystore " + dir +
         ": its certificate, key, permissions or governance do not verify (signed by another "
         "CA, expired, edited after signing, or a subject the permissions do not name); expected "
         "a keystore made by `shoal keys` (remake it)";
}

}  // namespace shoal
