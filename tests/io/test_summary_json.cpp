#include "mps/io/summary_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace mps {
namespace {

TEST(SummaryJson, KeysAndDerivedRates) {
  test::TempDir dir;
  RunSummary s;
  s.case_name = "dam_break";
  s.fluid_particles = 600;
  s.wall_particles = 300;
  s.dummy_particles = 100;
  s.steps = 200;
  s.start_time = 0.0;
  s.end_time = 0.5;
  s.wall_seconds = 4.0;
  s.threads = 2;
  s.backend = "host";
  s.device = "test CPU";
  s.precision = "double";
  s.ppe_iterations = 5000;
  s.kernel_times = {{"ppe_spmv", 3.0, 5000, 5000000}, {"pnd", 1.0, 200, 200000}};
  s.finalize();
  EXPECT_DOUBLE_EQ(s.particle_steps_per_second, 1000.0 * 200 / 4.0);
  EXPECT_DOUBLE_EQ(s.wall_seconds_per_simulated_second, 8.0);
  EXPECT_DOUBLE_EQ(s.ppe_iterations_per_step, 25.0);

  const std::string path = dir.file("summary.json");
  write_summary_json(s, path);
  const auto j = nlohmann::json::parse(test::read_text(path));
  for (const char* key : {"case", "status", "particles", "steps", "simulated_time", "wall_seconds",
                          "threads", "backend", "device", "precision", "particle_steps_per_second",
                          "wall_seconds_per_simulated_second", "ppe", "kernel_times"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["case"], "dam_break");
  EXPECT_EQ(j["particles"]["fluid"], 600);
  EXPECT_EQ(j["particles"]["wall"], 300);
  EXPECT_EQ(j["particles"]["dummy"], 100);
  EXPECT_EQ(j["particles"]["total"], 1000);
  EXPECT_EQ(j["simulated_time"]["end"], 0.5);
  EXPECT_EQ(j["ppe"]["iterations"], 5000);
  EXPECT_EQ(j["ppe"]["iterations_per_step"], 25.0);
  ASSERT_EQ(j["kernel_times"].size(), 2u);
  EXPECT_EQ(j["kernel_times"][0]["label"], "ppe_spmv");
  EXPECT_EQ(j["kernel_times"][0]["calls"], 5000);
  EXPECT_EQ(j["kernel_times"][0]["items"], 5000000);
  EXPECT_DOUBLE_EQ(j["kernel_times"][0]["fraction"].get<double>(), 0.75);
}

TEST(SummaryJson, KernelTimesFromGlobalTimers) {
  exec::Timers::global().reset();
  exec::Timers::global().add("io_test_kernel", 0.5, 10);
  RunSummary s;
  s.finalize();
  ASSERT_EQ(s.kernel_times.size(), 1u);
  EXPECT_EQ(s.kernel_times[0].label, "io_test_kernel");
  EXPECT_EQ(s.particle_steps_per_second, 0.0);  // undefined without wall time: 0, not NaN
  exec::Timers::global().reset();
}

}  // namespace
}  // namespace mps
