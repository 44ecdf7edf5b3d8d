#pragma once
#include <stdexcept>
#include <string>
#include <vector>

/// The OpenSSL command-line tool (/usr/bin/openssl, Debian's openssl package)
/// driven by the launcher: EC prime256v1 keys, X.509 certificates, S/MIME
/// signatures. The CLI rather than libssl: the same commands a user would type
/// to inspect or remake a keystore by hand (docs/security.md), and no crypto
/// code of Shoal's own.
namespace shoal::keys {

class KeysError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Commands run in `dir`, their output appended to `log`. Each throws KeysError
/// saying which step failed and quoting the end of openssl's output.
class OpenSsl {
 public:
  OpenSsl(std::string dir, std::string log);
  /// A self-signed CA certificate `cert` with a new private key `key`, subject /O=Shoal/CN=`cn`.
  void make_ca(const std::string& cn, const std::string& key, const std::string& cert);
  /// A new key `key` and a certificate `cert` for /O=Shoal/CN=`cn`, signed by the CA.
  void make_identity(const std::string& cn, const std::string& key, const std::string& cert,
                     const std::string& ca_cert, const std::string& ca_key, long serial);
  /// The certificate's subject in RFC 2253 order, as DDS-Security permissions must name it.
  std::string subject(const std::string& cert);
  /// `in` signed by the CA into `out` as S/MIME with a text/plain part (smime -sign -text).
  void sign(const std::string& in, const std::string& out, const std::string& ca_cert,
            const std::string& ca_key);

 private:
  void run(const std::string& step, const std::vector<std::string>& args);
  std::string dir_, log_;
};

/// Days every certificate (and the permissions' validity) lasts.
inline constexpr int kValidDays = 3650;

}  // namespace shoal::keys
