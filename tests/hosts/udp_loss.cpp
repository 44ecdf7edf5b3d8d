// HostLan's lossy links: an nftables table of its own in a host's namespace,
// so it goes with the namespace and never touches the machine's own rules.
#include <regex>
#include <stdexcept>

#include "command.h"
#include "host_lan.h"

namespace shoal::test {
namespace {

const std::string kNft = "/usr/sbin/nft";
const std::string kTable = "shoal_loss";

// One rule per hook; `counter` so that a test can tell the rule really dropped.
std::string chain(const std::string& name, const std::string& hook, const std::string& match,
                  int percent) {
  return "add chain inet " + kTable + " " + name + " { type filter hook " + hook +
         " priority 0; policy accept; }; add rule inet " + kTable + " " + name + " " + match +
         " \"eth0\" meta l4proto udp numgen random mod 100 < " + std::to_string(percent) +
         " counter drop; ";
}

}  // namespace

void HostLan::set_udp_loss(const std::string& host, int percent, Direction direction) const {
  if (percent < 0 || percent > 100)
    throw std::invalid_argument("UDP loss on " + host + ": " + std::to_string(percent) +
                                " % is not a percentage in [0, 100]");
  address_of(host);  // throws for a host not on this LAN
  // Replacing the table is one transaction: no moment with two rules.
  std::string script = "add table inet " + kTable + "; delete table inet " + kTable + "; ";
  if (percent > 0) {
    script += "add table inet " + kTable + "; ";
    if (direction != Direction::outbound) script += chain("in", "input", "iifname", percent);
    if (direction != Direction::inbound) script += chain("out", "output", "oifname", percent);
  }
  run_or_throw(on(host, {kNft, script}));
}

long HostLan::udp_dropped(const std::string& host) const {
  const CommandResult listed = run_command(on(host, {kNft, "list", "table", "inet", kTable}));
  if (listed.exit_code != 0) return 0;  // no table: no loss rule was set
  long dropped = 0;
  static const std::regex counter("counter packets ([0-9]+)");
  for (auto it = std::sregex_iterator(listed.output.begin(), listed.output.end(), counter);
       it != std::sregex_iterator(); ++it)
    dropped += std::stol((*it)[1]);
  return dropped;
}

}  // namespace shoal::test
