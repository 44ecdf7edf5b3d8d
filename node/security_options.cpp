#include "security_options.h"

#include "keystore.h"

namespace shoal {

void add_security_options(CLI::App& app, DdsOptions& dds, const std::string& role) {
  app.add_option("--secure", dds.keystore,
                 "DDS-Security with the keystore DIR made by `shoal keys` (docs/security.md)")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  app.add_option(
         "--identity", dds.identity,
         "the keystore identity to use (default: " +
             (role.empty() ? std::string("robot-ID, or robots-ID-ID-... for several") : role) + ")")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [](std::string& v) {
            return keystore::valid_identity(v)
                       ? std::string()
                       : "not an identity name; expected letters, digits, '-' and '_'";
          },
          ""));
  if (!role.empty()) dds.identity = role;
}

void default_identity(DdsOptions& dds, const std::string& fallback) {
  if (dds.identity.empty()) dds.identity = fallback;
}

}  // namespace shoal
