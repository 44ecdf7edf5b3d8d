#include "keys_command.h"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "data_dirs.h"
#include "keys_openssl.h"
#include "keys_xml.h"
#include "keystore.h"
#include "paths.h"
#include "scenario/scenario_loader.h"

namespace fs = std::filesystem;

namespace shoal {
namespace {

namespace ks = keystore;
using keys::KeysError;

std::string utc(std::time_t t) {
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return b;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  if (!(f << text)) throw KeysError("cannot write " + p.string());
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// deploy/profiles/secure.xml with this identity's absolute paths in.
std::string filled_profile(const std::string& keystore, const std::string& identity) {
  std::ifstream f(data_file("profiles", "secure.xml"));
  std::stringstream ss;
  ss << f.rdbuf();
  // The comment names the placeholders too; fill only the URIs.
  std::string s = replace_all(ss.str(), "file://KEYSTORE/IDENTITY/",
                              "file://" + keystore + "/" + identity + "/");
  return replace_all(s, "file://KEYSTORE/", "file://" + keystore + "/");
}

}  // namespace

void make_keystore(const Scenario& s, const keys::Layout& layout, const std::string& dir,
                   std::ostream* progress) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / ks::kIdentityCa))
    throw KeysError("--out " + dir +
                    ": already holds a keystore; expected a new folder (a CA is never replaced "
                    "under the identities it signed)");
  fs::create_directories(fs::path(dir) / "private", ec);
  if (ec) throw KeysError("--out " + dir + ": cannot create it (" + ec.message() + ")");
  const std::string abs = fs::absolute(dir).lexically_normal().string();
  fs::permissions(fs::path(dir) / "private", fs::perms::owner_all, ec);
  keys::OpenSsl ssl(abs, abs + "/private/openssl.log");
  const std::string id_key = "private/identity_ca.key", perm_key = "private/permissions_ca.key";
  ssl.make_ca("Shoal identity CA", id_key, ks::kIdentityCa);
  ssl.make_ca("Shoal permissions CA", perm_key, ks::kPermissionsCa);
  write_file(fs::path(abs) / "governance.xml", keys::governance_xml());
  ssl.sign("governance.xml", ks::kGovernance, ks::kPermissionsCa, perm_key);

  const std::time_t now = std::time(nullptr);
  // An hour back: a host whose clock is a little behind still accepts them.
  const std::string from = utc(now - 3600), to = utc(now + keys::kValidDays * 86400L);
  nlohmann::json list = nlohmann::json::array();
  long serial = 1;
  for (const keys::Identity& id : keys::plan_identities(s, layout)) {
    const fs::path folder = fs::path(abs) / id.name;
    fs::create_directories(folder);
    const std::string at = id.name + "/";
    ssl.make_identity(id.name, at + ks::kPrivateKey, at + ks::kCertificate, ks::kIdentityCa, id_key,
                      ++serial);
    fs::permissions(folder / ks::kPrivateKey, fs::perms::owner_read | fs::perms::owner_write, ec);
    const std::string subject = ssl.subject(at + ks::kCertificate);
    write_file(folder / "permissions.xml", keys::permissions_xml(id, subject, from, to));
    ssl.sign(at + "permissions.xml", at + ks::kPermissions, ks::kPermissionsCa, perm_key);
    write_file(folder / "secure.xml", filled_profile(abs, id.name));
    list.push_back({{"identity", id.name},
                    {"what", id.what},
                    {"subject", subject},
                    {"grants", id.grants.size()}});
    if (progress) *progress << "  " << id.name << ": " << id.what << "\n";
  }
  const nlohmann::json doc = {{"scenario", s.name},
                              {"made", utc(now)},
                              {"valid_until", to},
                              {"statistics", layout.statistics},
                              {"identities", list}};
  write_file(fs::path(abs) / "keystore.json", doc.dump(2) + "\n");
}

std::string keystore_lacks(const std::string& dir, const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if (!fs::is_regular_file(fs::path(dir) / n / ks::kCertificate) ||
        !fs::is_regular_file(fs::path(dir) / n / ks::kPermissions))
      return std::string("--secure ")
          .append(dir)
          .append(": no identity ")
          .append(n)
          .append(" (expected ")
          .append(dir)
          .append("/")
          .append(n)
          .append(
              "/cert.pem and permissions.p7s); make the keystore with `shoal keys` and the run's "
              "--robots-per-agent / --agent-per-troop, or give --secure alone to make one in the "
              "run folder");
  return {};
}

CLI::App* add_keys_command(CLI::App& app, KeysOptions& o) {
  auto* k = app.add_subcommand(
      "keys",
      "make a DDS-Security keystore for a scenario: CAs, signed governance, and one identity "
      "with signed permissions per process a run starts (docs/security.md)");
  k->add_option("scenario", o.scenario, "scenario file or built-in name")->required();
  k->add_option("--out", o.out, "the keystore folder (a new one)")->required();
  k->add_option("--robots-per-agent", o.layout.robots_per_agent,
                "also the identities of agents hosting N robots each, as shoal run makes them")
      ->check(CLI::PositiveNumber);
  k->add_flag("--statistics", o.layout.statistics,
              "grant Fast DDS's statistics topics, for runs with --statistics");
  k->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  return k;
}

int keys_command(const KeysOptions& o) {
  const std::string path = resolve_scenario(o.scenario);
  Scenario s;
  try {
    s = load_scenario_file(path);
  } catch (const ScenarioInvalid& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (fs::exists(fs::path(o.out) / ks::kIdentityCa)) {
    std::cerr << "shoal keys: --out " << o.out
              << ": already holds a keystore; expected a new folder (a CA is never replaced "
                 "under the identities it signed)\n";
    return 2;
  }
  try {
    if (!o.quiet) std::cout << "shoal keys " << s.name << ": keystore " << o.out << "\n";
    make_keystore(s, o.layout, o.out, o.quiet ? nullptr : &std::cout);
  } catch (const KeysError& e) {
    std::cerr << "shoal keys: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace shoal
