#include "shm_clean_command.h"

#include <cstddef>
#include <iostream>

#include "cli_checks.h"
#include "shm_ports.h"

namespace shoal {

CLI::App* add_shm_clean_command(CLI::App& app, ShmCleanOptions& o) {
  auto* c = app.add_subcommand(
      "shm-clean",
      "remove the Fast DDS shared-memory files of dead processes from /dev/shm, and the closed "
      "ports of each --domain; never a file a live process uses (unlike `fastdds shm clean`)");
  c->add_option("--domain", o.domains, "also remove this DDS domain's closed ports (repeatable)")
      ->check(cli::domain_id());
  c->add_flag("--quiet,-q", o.quiet, "print nothing");
  return c;
}

int shm_clean_command(const ShmCleanOptions& o) {
  const std::size_t segments = remove_dead_shm_segments();
  if (!o.quiet)
    std::cout << "shoal shm-clean: removed " << segments
              << " participant segment(s) of dead processes\n";
  for (const int d : o.domains) {
    const std::size_t ports = remove_closed_shm_ports(d);
    if (!o.quiet)
      std::cout << "shoal shm-clean: removed " << ports << " closed port(s) of domain " << d
                << "\n";
  }
  return 0;
}

}  // namespace shoal
