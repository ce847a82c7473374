#include "mps/io/stats_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "test_util.hpp"

namespace mps {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

StepStats row(std::int64_t step) {
  StepStats s;
  s.step = step;
  s.time = 0.001 * double(step);
  s.dt = 0.001;
  s.particles = 1234;
  s.ppe_iterations = 17;
  s.ppe_residual = 3.5e-9;
  s.kinetic_energy = 0.25;
  s.max_speed = 1.5;
  return s;
}

TEST(StatsCsv, HeaderAndRows) {
  test::TempDir dir;
  const std::string path = dir.file("stats.csv");
  {
    StatsWriter w(path, {"gradient_fallbacks", "ppe_converged"});
    const double extras[] = {2, 1};
    w.write(row(1), extras);
    w.write(row(2), extras);
    w.flush();
    EXPECT_EQ(lines_of(test::read_text(path)).size(), 3u);  // flushed before destruction
    EXPECT_THROW(w.write(row(3)), std::invalid_argument);   // wrong number of extras
  }
  const auto lines = lines_of(test::read_text(path));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "step,time,dt,particles,ppe_iterations,ppe_residual,kinetic_energy,max_speed,"
            "gradient_fallbacks,ppe_converged");
  EXPECT_EQ(lines[1], "1,0.001,0.001,1234,17,3.5e-09,0.25,1.5,2,1");
  EXPECT_EQ(lines[2].substr(0, 2), "2,");
}

TEST(StatsCsv, ReopenDropsRowsAfterTheRestartStep) {
  test::TempDir dir;
  const std::string path = dir.file("stats.csv");
  {
    StatsWriter w(path, {"surface_particles"});
    for (int i = 1; i <= 10; ++i) {
      const double x[] = {double(i)};
      w.write(row(i), x);
    }
  }
  {
    StatsWriter w = StatsWriter::reopen(path, {"surface_particles"}, 6);
    const double x[] = {70};
    w.write(row(7), x);
  }
  const auto lines = lines_of(test::read_text(path));
  ASSERT_EQ(lines.size(), 1u + 7u);
  EXPECT_EQ(lines[6].substr(0, 2), "6,");
  EXPECT_EQ(lines[7].substr(0, 2), "7,");
  EXPECT_EQ(lines[7].substr(lines[7].rfind(',')), ",70");
  // Different columns: appending would corrupt the table.
  EXPECT_THROW(StatsWriter::reopen(path, {"other"}, 3), std::runtime_error);
  // No file yet: a fresh one.
  StatsWriter fresh = StatsWriter::reopen(dir.file("new.csv"), {}, 5);
  fresh.flush();
  EXPECT_EQ(lines_of(test::read_text(dir.file("new.csv"))).size(), 1u);
}

TEST(StatsCsv, ReopenKeepsTheRowsOfAnEarlierVersionWithFewerColumns) {
  // A run of a version without the last column, resumed by this one.
  test::TempDir dir;
  const std::string path = dir.file("stats.csv");
  {
    StatsWriter w(path, {"surface_particles"});
    for (int i = 1; i <= 4; ++i) {
      const double x[] = {double(i)};
      w.write(row(i), x);
    }
  }
  {
    StatsWriter w = StatsWriter::reopen(path, {"surface_particles", "wall_penetrations"}, 3);
    const double x[] = {40, 1};
    w.write(row(4), x);
  }
  const auto lines = lines_of(test::read_text(path));
  ASSERT_EQ(lines.size(), 1u + 4u);
  EXPECT_EQ(lines[0].substr(lines[0].rfind(',')), ",wall_penetrations");
  for (std::size_t k = 1; k <= 3; ++k) {  // the old rows: the new field empty
    EXPECT_EQ(std::count(lines[k].begin(), lines[k].end(), ','),
              std::count(lines[0].begin(), lines[0].end(), ','));
    EXPECT_EQ(lines[k].back(), ',');
  }
  EXPECT_EQ(lines[4].substr(lines[4].rfind(',')), ",1");
  // A header that is not a prefix at a column boundary is not an earlier version.
  EXPECT_THROW(StatsWriter::reopen(path, {"surface_particles"}, 3), std::runtime_error);
  EXPECT_THROW(StatsWriter::reopen(path, {"surface_particles", "wall_penetrations_x"}, 3),
               std::runtime_error);
}

TEST(StatsCsv, RejectsBadColumnNames) {
  test::TempDir dir;
  EXPECT_THROW(StatsWriter(dir.file("a.csv"), {"a,b"}), std::invalid_argument);
  EXPECT_THROW(StatsWriter(dir.file("a.csv"), {"dt"}), std::invalid_argument);
}

}  // namespace
}  // namespace mps
