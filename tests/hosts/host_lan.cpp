#include "host_lan.h"

#include <signal.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "command.h"

namespace shoal::test {
namespace {

const std::string kIp = "/usr/sbin/ip";

std::vector<std::string> namespaces() {
  std::vector<std::string> out;
  std::istringstream in(run_command({kIp, "netns", "list"}).output);
  std::string line;
  while (std::getline(in, line)) {
    const std::string name = line.substr(0, line.find(' '));  // "NAME (id: N)"
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

void kill_processes_in(const std::string& ns) {
  std::istringstream pids(run_command({kIp, "netns", "pids", ns}).output);
  for (long pid; pids >> pid;) ::kill(static_cast<pid_t>(pid), SIGKILL);
}

}  // namespace

HostLan::HostLan(std::string prefix, int subnet, const std::vector<std::string>& hosts)
    : prefix_(std::move(prefix)), subnet_(subnet), hosts_(hosts) {
  try {
    make(hosts);
  } catch (...) {
    remove_leftovers(prefix_);
    throw;
  }
}

HostLan::~HostLan() {
  remove_leftovers(prefix_);
}

std::string HostLan::address_of(const std::string& host) const {
  const auto at = std::find(hosts_.begin(), hosts_.end(), host);
  if (at == hosts_.end()) throw std::invalid_argument("no host " + host + " on this LAN");
  return "10.42." + std::to_string(subnet_) + "." + std::to_string(10 + (at - hosts_.begin()));
}

std::vector<std::string> HostLan::on(const std::string& host,
                                     const std::vector<std::string>& argv) const {
  std::vector<std::string> out = {kIp, "netns", "exec", namespace_of(host)};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

std::vector<std::string> HostLan::on_bridge(const std::vector<std::string>& argv) const {
  std::vector<std::string> out = {kIp, "netns", "exec", bridge_namespace()};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

void HostLan::make(const std::vector<std::string>& hosts) {
  const std::string br = bridge_namespace();
  run_or_throw({kIp, "netns", "add", br});
  run_or_throw({kIp, "-n", br, "link", "set", "lo", "up"});
  // No IGMP snooping: with it and no querier on the LAN, the bridge may stop
  // flooding 239.255.0.1 to a port whose membership report it missed.
  run_or_throw({kIp, "-n", br, "link", "add", kBridge, "type", "bridge", "mcast_snooping", "0"});
  run_or_throw({kIp, "-n", br, "link", "set", kBridge, "up"});
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    const std::string ns = namespace_of(hosts[i]);
    const std::string port = "p" + std::to_string(i);  // names are per namespace
    run_or_throw({kIp, "netns", "add", ns});
    run_or_throw({kIp, "-n", ns, "link", "set", "lo", "up"});
    // Made in the bridge's namespace, its peer moved straight into the host's.
    run_or_throw(
        {kIp, "-n", br, "link", "add", port, "type", "veth", "peer", "name", "eth0", "netns", ns});
    run_or_throw({kIp, "-n", br, "link", "set", port, "master", kBridge});
    run_or_throw({kIp, "-n", br, "link", "set", port, "up"});
    run_or_throw({kIp, "-n", ns, "addr", "add", address_of(hosts[i]) + "/24", "dev", "eth0"});
    run_or_throw({kIp, "-n", ns, "link", "set", "eth0", "multicast", "on", "up"});
    // Without a default route a namespace has no way to 239.255.0.1: sendto
    // fails with ENETUNREACH and simple discovery never starts.
    run_or_throw({kIp, "-n", ns, "route", "add", "224.0.0.0/4", "dev", "eth0"});
    const std::string link = run_or_throw({kIp, "-n", ns, "-o", "link", "show", "eth0"});
    if (link.find("MULTICAST") == std::string::npos)
      throw std::runtime_error(ns + ": eth0 has no MULTICAST flag: " + link);
    const std::string route = run_or_throw({kIp, "-n", ns, "route", "get", "239.255.0.1"});
    if (route.find("dev eth0") == std::string::npos)
      throw std::runtime_error(ns + ": 239.255.0.1 is not routed through eth0: " + route);
  }
}

int HostLan::remove_leftovers(const std::string& prefix) {
  int removed = 0;
  for (const std::string& ns : namespaces()) {
    if (ns.rfind(prefix + "-", 0) != 0) continue;
    kill_processes_in(ns);
    if (run_command({kIp, "netns", "del", ns}).exit_code == 0) ++removed;
  }
  return removed;
}

}  // namespace shoal::test
