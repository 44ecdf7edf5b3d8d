#pragma once
// A packet capture with the standard tool, tshark, and what its RTPS dissector
// reads in it: the names a run announces in discovery, as anyone with
// Wireshark on the LAN would see them.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "child_process.h"

namespace shoal::test {

class WireCapture {
 public:
  /// Starts `tshark -i interface -w file` through `prefix` (e.g. `ip netns
  /// exec NS`), only UDP (`filter`, a capture filter, narrows it further), and
  /// returns once the capture file has its header: the interface is open, so
  /// nothing sent from now on is missed. Throws std::runtime_error when tshark
  /// does not get that far.
  WireCapture(const std::vector<std::string>& prefix, const std::string& interface,
              const std::string& file, const std::string& filter);
  ~WireCapture();
  /// SIGINT, and waits for tshark (and its dumpcap) to flush and exit.
  /// Returns tshark's exit code.
  int stop();
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::unique_ptr<ChildProcess> tshark_;
};

/// Names an RTPS discovery capture carries.
struct DiscoveredNames {
  std::set<std::string> topics;      ///< rtps.param.topicName
  std::set<std::string> types;       ///< rtps.param.typeName
  std::set<std::string> partitions;  ///< rtps.param.partition
  std::size_t packets = 0;           ///< RTPS packets with any of them
  std::string error;                 ///< tshark's output when it failed; else empty
};

/// `tshark -r file -T fields` of those three fields. No `-d udp.port==...`:
/// Wireshark's RTPS heuristic finds RTPS on any UDP port by its magic.
DiscoveredNames decode_discovery(const std::string& file);

}  // namespace shoal::test
