#pragma once
// Several "hosts" on one machine: a network namespace per host, each with one
// veth into a Linux bridge that lives in a namespace of its own, all on one
// private /24. Nothing is made in the machine's own namespace, so its network
// is never touched, and removing the namespaces removes every link with them.
#include <string>
#include <vector>

namespace shoal::test {

class HostLan {
 public:
  /// Makes namespace `<prefix>-br` with bridge br0, and `<prefix>-<host>` for
  /// each host with lo up and eth0 at 10.42.<subnet>.<10 + index>/24, a route
  /// for multicast (224.0.0.0/4) through eth0 and eth0's MULTICAST flag
  /// checked: Fast DDS simple discovery announces to 239.255.0.1. Throws
  /// std::runtime_error (what failed, with the tool's output) when it cannot;
  /// what was already made is removed first.
  HostLan(std::string prefix, int subnet, const std::vector<std::string>& hosts);
  ~HostLan();
  HostLan(const HostLan&) = delete;
  HostLan& operator=(const HostLan&) = delete;

  std::string bridge_namespace() const { return prefix_ + "-br"; }
  static constexpr const char* kBridge = "br0";
  std::string namespace_of(const std::string& host) const { return prefix_ + "-" + host; }
  /// The host's IPv4 address on the LAN.
  std::string address_of(const std::string& host) const;
  /// argv run inside the host's namespace: `ip netns exec NS argv...`
  /// (ip execs the program, so the pid started is the program's).
  std::vector<std::string> on(const std::string& host, const std::vector<std::string>& argv) const;
  std::vector<std::string> on_bridge(const std::vector<std::string>& argv) const;

  /// Which of a host's UDP datagrams a lossy link drops: those it receives on
  /// eth0, those it sends, or both (each with the same probability).
  enum class Direction { inbound, outbound, both };
  /// Drops each UDP datagram through `host`'s eth0 in `direction` with
  /// probability percent / 100 (an nftables `numgen random` rule in the
  /// host's namespace: netem is not in this kernel). 0 removes the rule; a
  /// second call replaces it. Throws std::invalid_argument outside [0, 100].
  /// Only UDP: Shoal between hosts is UDP, and ping and ip stay reliable.
  void set_udp_loss(const std::string& host, int percent, Direction direction) const;
  /// UDP datagrams the loss rule dropped so far on that host (0 with none).
  long udp_dropped(const std::string& host) const;

  /// Kills every process left in a namespace named `<prefix>-*` and deletes
  /// those namespaces (their veths and bridge go with them): what a test that
  /// crashed before its teardown left. Returns how many namespaces it removed.
  static int remove_leftovers(const std::string& prefix);

 private:
  void make(const std::vector<std::string>& hosts);

  std::string prefix_;
  int subnet_;
  std::vector<std::string> hosts_;
};

}  // namespace shoal::test
