#include "mps/io/pvd_collection.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace mps {
namespace {

nlohmann::json parse_with_python(const std::string& pvd, const test::TempDir& dir) {
  const std::string out = dir.file("pvd.json");
  const std::string cmd = std::string(test::kPython) + " " +
                          test::source_path("tests/io/read_vtu.py") + " --pvd " + pvd + " " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(test::read_text(out));
}

TEST(PvdCollection, ListsFramesAndIsValidXml) {
  test::TempDir dir;
  PvdCollection pvd(dir.path().string());
  pvd.add(0.0, "particles_000000.vtu");
  pvd.add(0.1, "particles_000001.vtu");
  pvd.add(1.0 / 3.0, "a&b \"odd\".vtu");
  EXPECT_EQ(pvd.path(), dir.file("particles.pvd"));
  if (!test::have_python()) GTEST_SKIP() << "no /usr/bin/python3";
  const auto j = parse_with_python(pvd.path(), dir);
  ASSERT_EQ(j["entries"].size(), 3u);
  EXPECT_EQ(j["entries"][0]["timestep"].get<double>(), 0.0);
  EXPECT_EQ(j["entries"][1]["timestep"].get<double>(), 0.1);
  EXPECT_EQ(j["entries"][2]["timestep"].get<double>(), 1.0 / 3.0);  // exact text
  EXPECT_EQ(j["entries"][1]["file"], "particles_000001.vtu");
  EXPECT_EQ(j["entries"][2]["file"], "a&b \"odd\".vtu");
}

TEST(PvdCollection, LoadKeepsEntriesUpToTime) {
  test::TempDir dir;
  {
    PvdCollection pvd(dir.path().string());
    for (int i = 0; i < 5; ++i) pvd.add(0.1 * i, "f" + std::to_string(i) + ".vtu");
    pvd.add(0.7, "a&b.vtu");
  }
  const PvdCollection all = PvdCollection::load(dir.path().string(), 1e9);
  ASSERT_EQ(all.entries().size(), 6u);
  EXPECT_EQ(all.entries()[5].file, "a&b.vtu");
  EXPECT_EQ(all.entries()[3].time, 0.1 * 3);

  PvdCollection restart = PvdCollection::load(dir.path().string(), 0.2);
  ASSERT_EQ(restart.entries().size(), 3u);
  EXPECT_EQ(restart.entries().back().file, "f2.vtu");
  restart.add(0.25, "f5.vtu");
  const PvdCollection again = PvdCollection::load(dir.path().string(), 1e9);
  ASSERT_EQ(again.entries().size(), 4u);
  EXPECT_EQ(again.entries().back().time, 0.25);

  // No file yet: an empty collection.
  test::TempDir empty;
  EXPECT_TRUE(PvdCollection::load(empty.path().string(), 1.0).entries().empty());
}

}  // namespace
}  // namespace mps
