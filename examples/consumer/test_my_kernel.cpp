// A user's test suite: gate the kernel on the harness's adversarial generators.
#include <gtest/gtest-spi.h>
#include <wtcheck/cxx/gtest.h>

extern "C" const wtcheck_kernel* my_watertight_v1(void);
extern "C" const wtcheck_kernel* moller_trumbore_v1(void);

TEST(MyWatertight, NoCracksOnSharedEdges) { EXPECT_NO_CRACKS(my_watertight_v1(), "shared_edges", 20000); }
TEST(MyWatertight, NoCracksOnFans) { EXPECT_NO_CRACKS(my_watertight_v1(), "fans", 5000); }
TEST(MyWatertight, NoCracksOnEdgeAimedRays) { EXPECT_NO_CRACKS(my_watertight_v1(), "edge_aimed", 20000); }
TEST(MyWatertight, NoCracksOnClosedMeshes) { EXPECT_NO_CRACKS(my_watertight_v1(), "closed_small", 1000); }

// The gate can fail: Moller-Trumbore's determinant epsilon misses grazing rays.
TEST(Gate, FailsForMollerTrumboreOnGrazingRays) {
  EXPECT_NONFATAL_FAILURE(EXPECT_NO_CRACKS(moller_trumbore_v1(), "grazing", 4000), "false negatives");
  const wtcheck::GateResult r = wtcheck::run_gate(moller_trumbore_v1(), "grazing", 4000);
  EXPECT_TRUE(r.ran);
  EXPECT_GT(r.false_negatives, 0u);
  EXPECT_FALSE(r.failures_dir.empty());
}

TEST(Gate, RefusesAnUnknownGenerator) {
  const wtcheck::GateResult r = wtcheck::run_gate(my_watertight_v1(), "no_such_generator", 10);
  EXPECT_FALSE(r.ran);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.message.find("no_such_generator"), std::string::npos);
}
