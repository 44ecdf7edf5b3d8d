// A secure run starts however its processes start: the seven agents of
// bench/scenarios/lockstep-7.yaml (one robot each) all at once, as
// `shoal run --secure` starts them, beside the simulator. Started so, Fast DDS
// 2.9.1 left some agents' handshakes unfinished for good, and 9 of 10 such runs
// failed before the agents joined again with a new participant
// (comm/handshake_watch.h, docs/security.md).
#include <gtest/gtest.h>

#include "run_support.h"

namespace shoal::test {
namespace {

TEST(SecureStart, SevenAgentsStartedAtOnceAllJoinAndTheReportEqualsTheUnsecuredOne) {
  const std::string scenario = source_path("bench/scenarios/lockstep-7.yaml");
  const RunResult plain = shoal_run({scenario});
  const RunResult secure = shoal_run({scenario, "--secure"});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(secure.exit_code, 0) << secure.output << "\nsee " << secure.dir;
  EXPECT_EQ(report_difference(plain.report, secure.report), "");
}

}  // namespace
}  // namespace shoal::test
