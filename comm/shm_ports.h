#pragma once
// Fast DDS's shared-memory transport keeps a port's segment
// (/dev/shm/fastrtps_portN) and its mutex (sem.fastrtps_portN_mutex) after
// the port's listener has closed it while other processes still had it open,
// which is how a multi-process run ends: a four-way run whose every process
// exited cleanly left 28 such files. Only the "_el"/"_sl" lock file that
// marks a live listener goes, and `fastdds shm clean` treats only ports that
// still have one (a killed listener), so the rest pile up run after run.
#include <cstddef>
#include <string>

namespace shoal {

/// Removes the segment and mutex of each closed shared-memory port of DDS
/// domain `domain`: ports 7400 + 250 * domain .. + 249, the domain's own under
/// Fast DDS's default port mapping (the profiles in deploy/profiles keep it; a
/// custom profile with other ports or a participant id of 120 or more would
/// not). A port is closed when it has no lock file and its mutex can be taken
/// (it is held while a listener creates the port); it is removed under that
/// mutex. Call it once every process of the run has exited: another process
/// on the same domain keeps a lock file for each port it listens on. `dir`:
/// /dev/shm unless testing. Returns the number of ports removed.
std::size_t remove_closed_shm_ports(int domain, const std::string& dir = "/dev/shm");

}  // namespace shoal
