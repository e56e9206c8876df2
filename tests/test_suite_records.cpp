// A suite's run records come back to the bit (the merged summary is the one process's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "suite_records.hpp"

namespace dwmpc::app {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SuiteRecords, RunsComeBackToTheBit) {
  const double awkward[] = {0.1,
                            -0.0,
                            1e-310,
                            1.0 / 3.0,
                            std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::infinity(),
                            std::nan("")};
  SuiteIdentity id;
  id.scenario = "/a b/scenario.toml";
  id.baseline = "centralized.toml";
  id.runs = 5;
  id.seed = 7;
  id.duration = 0.1;
  id.shard = 1;
  id.shards = 2;
  SuiteRun run;
  run.run = 3;
  run.mpc = 1;
  run.seed = 10;
  ClosedLoopResult& r = run.result;
  r.fell = true;
  r.fell_at = awkward[0];
  r.mean_forward_velocity = awkward[1];
  r.velocity_rms_error = awkward[2];
  r.end_effector_rms_error = awkward[6];
  r.max_pitch = awkward[3];
  r.upright_distance = awkward[4];
  r.ticks = 49;
  r.failed_ticks = 2;
  r.deadline_misses = 1;
  r.failed_at_end = true;
  r.verdict.healthy = false;
  r.verdict.problems = "fell (tipped over); arm_joint6 at its torque limit in 99.8 % of samples";
  r.verdict.on_time = false;
  r.verdict.lateness = "2.0 % of ticks\npast the deadline";  // a newline is flattened
  r.subsystems = {"front", "hind"};
  r.base_owners = {"hind"};
  r.slowest_ms.assign(std::begin(awkward), std::end(awkward));
  r.wall_ms = {1.5};
  r.force_residual = {awkward[1], std::nan("")};  // a failed tick's is NaN
  r.node_residual.squared = {0.0, 2.5e-7};
  r.node_residual.ticks = 48;
  r.node_residual.time = {0.0, 0.02};
  r.joints.resize(2);
  r.joints[0].name = "FL hip";
  r.joints[0].at_limit_share = awkward[3];
  r.joints[1].name = "FR_hip";
  r.joints[1].reversals_per_second = awkward[5];
  r.joints[1].alternating_ticks = 37;
  r.max_tilt = awkward[1];
  r.max_tilt_at = 2.5;
  r.end_tilt = awkward[4];
  r.joints[1].alternating_at = awkward[2];
  std::stringstream file;
  writeSuiteHeader(file, id);
  writeSuiteRun(file, run);
  writeSuiteRun(file, run);
  const SuiteShard back = readSuiteShard(file, "test.runs");
  EXPECT_TRUE(back.id.sameSuiteAs(id));
  EXPECT_EQ(back.id.scenario, id.scenario);
  EXPECT_EQ(back.id.shard, 1);
  ASSERT_EQ(back.runs.size(), 2u);
  const ClosedLoopResult& b = back.runs[1].result;
  EXPECT_EQ(back.runs[1].run, 3);
  EXPECT_EQ(back.runs[1].mpc, 1);
  EXPECT_EQ(back.runs[1].seed, 10u);
  EXPECT_TRUE(b.fell);
  for (const auto& [x, y] : {std::pair{b.fell_at, r.fell_at},
                             {b.mean_forward_velocity, r.mean_forward_velocity},
                             {b.velocity_rms_error, r.velocity_rms_error},
                             {b.end_effector_rms_error, r.end_effector_rms_error},
                             {b.max_pitch, r.max_pitch},
                             {b.upright_distance, r.upright_distance},
                             {b.joints[0].at_limit_share, r.joints[0].at_limit_share},
                             {b.joints[1].reversals_per_second, r.joints[1].reversals_per_second},
                             {b.joints[1].alternating_at, r.joints[1].alternating_at},
                             {b.max_tilt, r.max_tilt},
                             {b.max_tilt_at, r.max_tilt_at},
                             {b.end_tilt, r.end_tilt}})
    EXPECT_TRUE(sameBits(x, y)) << x << " came back as " << y;
  EXPECT_EQ(b.joints[1].alternating_ticks, 37);
  ASSERT_EQ(b.slowest_ms.size(), r.slowest_ms.size());
  for (std::size_t k = 0; k < r.slowest_ms.size(); ++k)
    EXPECT_TRUE(sameBits(b.slowest_ms[k], r.slowest_ms[k])) << k;
  ASSERT_EQ(b.force_residual.size(), 2u);
  EXPECT_TRUE(sameBits(b.force_residual[0], r.force_residual[0]));
  EXPECT_TRUE(std::isnan(b.force_residual[1]));
  EXPECT_EQ(b.verdict.problems, r.verdict.problems);
  EXPECT_EQ(b.verdict.lateness, "2.0 % of ticks past the deadline");
  EXPECT_FALSE(b.verdict.healthy);
  EXPECT_FALSE(b.verdict.on_time);
  EXPECT_TRUE(b.failed_at_end);
  EXPECT_EQ(b.subsystems.size(), 2u);
  EXPECT_EQ(b.base_owners.size(), 1u);
  EXPECT_EQ(b.node_residual.squared, r.node_residual.squared);
  EXPECT_EQ(b.node_residual.ticks, 48);
  EXPECT_EQ(b.joints[0].name, "FL hip");
  EXPECT_EQ(b.ticks, 49);
  EXPECT_EQ(b.failed_ticks, 2);
  EXPECT_EQ(b.deadline_misses, 1);
}

TEST(SuiteRecords, AMalformedRecordIsRefusedWithItsLine) {
  std::stringstream file;
  SuiteIdentity id;
  id.baseline = "b";
  writeSuiteHeader(file, id);
  file << "run 0\nmpc 0\nrun_seed 1\nfell zero\nend\n";
  try {
    readSuiteShard(file, "bad.runs");
    FAIL() << "a malformed record was read";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.runs: the record ending at line 15: 'fell' is not a number"), std::string::npos)
        << what;
  }
  std::stringstream not_a_shard("runs.csv\n");
  EXPECT_THROW(readSuiteShard(not_a_shard, "x"), std::runtime_error);
}

}  // namespace
}  // namespace dwmpc::app
