// Once every test of this process has run (and destroyed its participants),
// the closed shared-memory ports of its own domain are removed: Fast DDS
// leaves them in /dev/shm (node/shm_ports.h).
#include <gtest/gtest.h>

#include "shm_ports.h"
#include "test_domain.h"

namespace {

class ShmCleanup : public ::testing::Environment {
 public:
  void TearDown() override { shoal::remove_closed_shm_ports(shoal::test::test_domain_id()); }
};

const auto* const registered = ::testing::AddGlobalTestEnvironment(new ShmCleanup);

}  // namespace
