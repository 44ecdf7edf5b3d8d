#include "keys_openssl.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.h"

namespace fs = std::filesystem;

namespace shoal::keys {
namespace {

const char* kOpenSsl = "/usr/bin/openssl";

std::string tail(const std::string& file, std::size_t n) {
  std::ifstream f(file);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string s = ss.str();
  return s.size() > n ? s.substr(s.size() - n) : s;
}

}  // namespace

OpenSsl::OpenSsl(std::string dir, std::string log) : dir_(std::move(dir)), log_(std::move(log)) {
  if (!fs::exists(kOpenSsl))
    throw KeysError(std::string(kOpenSsl) +
                    " is missing; expected Debian's openssl package (deploy/install-deps.sh)");
}

void OpenSsl::run(const std::string& step, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kOpenSsl};
  argv.insert(argv.end(), args.begin(), args.end());
  // openssl takes the paths relative to the keystore; ChildProcess keeps our cwd.
  for (auto& a : argv)
    if (a.rfind("@", 0) == 0) a = (fs::path(dir_) / a.substr(1)).string();
  ChildProcess p("openssl " + args.front(), argv, log_);
  if (!p.wait_for(60.0)) {
    p.terminate(1.0);
    throw KeysError(step + ": openssl did not finish within 60 s");
  }
  if (p.exit_code() != 0)
    throw KeysError(step + ": openssl " + args.front() + " exited with " +
                    std::to_string(p.exit_code()) + ":\n" + tail(log_, 600));
}

void OpenSsl::make_ca(const std::string& cn, const std::string& key, const std::string& cert) {
  run("the " + cn,
      {"req", "-x509", "-new", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
       "-nodes", "-keyout", "@" + key, "-sha256", "-days", std::to_string(kValidDays), "-subj",
       "/O=Shoal/CN=" + cn, "-out", "@" + cert});
}

void OpenSsl::make_identity(const std::string& cn, const std::string& key, const std::string& cert,
                            const std::string& ca_cert, const std::string& ca_key, long serial) {
  const std::string csr = cert + ".csr";
  run("identity " + cn,
      {"req", "-new", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
       "-keyout", "@" + key, "-subj", "/O=Shoal/CN=" + cn, "-out", "@" + csr});
  run("identity " + cn, {"x509", "-req", "-in", "@" + csr, "-CA", "@" + ca_cert, "-CAkey",
                         "@" + ca_key, "-set_serial", std::to_string(serial), "-days",
                         std::to_string(kValidDays), "-sha256", "-out", "@" + cert});
  fs::remove(fs::path(dir_) / csr);
}

std::string OpenSsl::subject(const std::string& cert) {
  const std::string out = cert + ".subject";
  const fs::path file = fs::path(dir_) / out;
  fs::remove(file);
  run("the subject of " + cert,
      {"x509", "-noout", "-subject", "-nameopt", "RFC2253", "-in", "@" + cert, "-out", "@" + out});
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  fs::remove(file);
  const std::string prefix = "subject=";
  if (line.rfind(prefix, 0) != 0)
    throw KeysError("the subject of " + cert + ": expected 'subject=...' from openssl, got '" +
                    line + "'");
  return line.substr(prefix.size());
}

void OpenSsl::sign(const std::string& in, const std::string& out, const std::string& ca_cert,
                   const std::string& ca_key) {
  run("signing " + in, {"smime", "-sign", "-text", "-in", "@" + in, "-out", "@" + out, "-signer",
                        "@" + ca_cert, "-inkey", "@" + ca_key});
}

}  // namespace shoal::keys
