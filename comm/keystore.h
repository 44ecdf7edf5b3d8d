#pragma once
#include <cstdint>
#include <string>
#include <vector>

/// Where things are in a Shoal keystore (made by `shoal keys`, docs/security.md),
/// and the identity each process of a run uses in it. One identity is one
/// folder: its certificate, private key and signed permissions.
namespace shoal::keystore {

inline constexpr const char* kIdentityCa = "identity_ca.pem";
inline constexpr const char* kPermissionsCa = "permissions_ca.pem";
inline constexpr const char* kGovernance = "governance.p7s";
inline constexpr const char* kCertificate = "cert.pem";
inline constexpr const char* kPrivateKey = "key.pem";
inline constexpr const char* kPermissions = "permissions.p7s";

inline constexpr const char* kSimulator = "simulator";
inline constexpr const char* kCoordinator = "coordinator";
inline constexpr const char* kMonitor = "monitor";

/// An agent's identity: "robot-4" for one robot, "robots-4-5-6" for several
/// (--robots, --robots-per-agent).
std::string robots_identity(const std::vector<std::uint32_t>& robots);
/// The identity of an agent hosting every robot of troop `troop` (--agent-per-troop).
std::string troop_identity(std::uint32_t troop);

/// Whether `name` can name an identity: letters, digits, '-' and '_' (it is a
/// folder name and a certificate's CN).
bool valid_identity(const std::string& name);

}  // namespace shoal::keystore
