#pragma once
// Fast DDS's shared-memory transport keeps a port's segment
// (/dev/shm/fastrtps_portN) and its mutex (sem.fastrtps_portN_mutex) after
// the port's listener has closed it while other processes still had it open,
// which is how a multi-process run ends: a four-way run whose every process
// exited cleanly left 28 such files. Only the "_el"/"_sl" lock file that
// marks a live listener goes; a killed listener leaves its lock file too,
// unlocked. Writers to a port take no lock file, so only /proc/PID/maps says
// whether a live process still uses one (mapped_files.h). `fastdds shm clean`
// looks at no mappings and at every domain: run at the end of a run, it cut
// live processes of other runs and programs off their peers, so Shoal does
// not use it.
#include <cstddef>
#include <string>

namespace shoal {

/// Removes the segment and mutex of each closed shared-memory port of DDS
/// domain `domain`: ports 7400 + 250 * domain .. + 249, the domain's own under
/// Fast DDS's default port mapping (the profiles in deploy/profiles keep it; a
/// custom profile with other ports or a participant id of 120 or more would
/// not). A port is closed when no live listener holds its lock file, no live
/// process maps its segment or its mutex, and its mutex can be taken (it is
/// held while a process opens or creates the port); it is removed under that
/// mutex. The mappings matter: a process that has written to a port keeps it
/// mapped, with no lock file, for its whole life, and removing it then cuts
/// that process off from the next participant to listen on that port (it
/// writes into the old segment; docs/interop.md "Sharing a domain"). When a
/// Fast DDS process's mappings cannot be read (another user's, without
/// privilege; mapped_files.h) nothing is removed. `dir`: /dev/shm unless
/// testing. Returns the number of ports removed.
std::size_t remove_closed_shm_ports(int domain, const std::string& dir = "/dev/shm");

/// Removes every participant data segment (/dev/shm/fastrtps_<16 hex>) of a
/// dead process, of any domain: one whose "_el" lock file no live process
/// holds, and which no live process maps. Returns the number removed. A
/// kill -9 leaves one per killed participant.
std::size_t remove_dead_shm_segments(const std::string& dir = "/dev/shm");

}  // namespace shoal
