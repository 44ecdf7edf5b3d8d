#pragma once
// Fast DDS's shared-memory transport leaves a port's segment
// (/dev/shm/fastrtps_portN) and its mutex (sem.fastrtps_portN_mutex) behind
// when the port closes; only the "_el" lock file that marks a live listener
// goes. `fastdds shm clean` removes only ports whose lock file is still there
// (a killed process), so every run would leave its ports in /dev/shm.
#include <cstddef>
#include <string>

namespace shoal {

/// Removes the segments and mutexes of the closed shared-memory ports of DDS
/// domain `domain` (ports 7400 + 250 * domain .. + 249, the domain's own),
/// leaving any port with a lock file (a listener may be alive). Call it once
/// every process of the run has exited. `dir`: /dev/shm unless testing.
/// Returns the number of ports removed.
std::size_t remove_closed_shm_ports(int domain, const std::string& dir = "/dev/shm");

}  // namespace shoal
