// VTU frames, read back with meshio (an independent reader) via read_vtu.py.
#include "mps/io/vtu_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace mps {
namespace {

using nlohmann::json;

template <int D>
ParticleSet<D> sample_particles(std::size_t n) {
  ParticleSet<D> p(exec::Backend::host, n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      p.pos.data()[i][d] = Real(0.1) * Real(i) + Real(d) + Real(0.25);
      p.vel.data()[i][d] = Real(-0.5) * Real(i) + Real(10 * d);
    }
    p.pressure.data()[i] = Real(1000.5) * Real(i) - Real(3);
    p.pnd.data()[i] = Real(6.5) + Real(i) / Real(7);
    p.kind.data()[i] = static_cast<std::uint8_t>(i % 3);
    p.surface.data()[i] = static_cast<std::uint8_t>(i % 2);
    p.id.data()[i] = static_cast<std::int64_t>(1000000000000LL + 7 * i);
  }
  return p;
}

json read_back(const std::string& vtu, const test::TempDir& dir) {
  const std::string out = dir.file("summary.json");
  const std::string cmd = std::string(test::kPython) + " " +
                          test::source_path("tests/io/read_vtu.py") + " " + vtu + " " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return json::parse(test::read_text(out));
}

template <int D>
void check_frame(VtuEncoding enc) {
  if (!test::have_meshio()) GTEST_SKIP() << "/usr/bin/python3 cannot import meshio";
  test::TempDir dir;
  const std::size_t n = 7;
  const ParticleSet<D> p = sample_particles<D>(n);
  const std::string path = dir.file(vtu_frame_name(3));
  write_vtu<D>(path, p, vtu_field_names(), enc, 0.125);
  const json s = read_back(path, dir);

  EXPECT_EQ(s["num_points"], n);
  EXPECT_EQ(s["point_components"], 3);
  EXPECT_EQ(s["cells"]["vertex"], n);
  EXPECT_EQ(s["cells"].size(), 1u);
  EXPECT_DOUBLE_EQ(s["field_data"]["TimeValue"][0].get<double>(), 0.125);
  for (const auto& name : vtu_field_names()) EXPECT_TRUE(s["point_data"].contains(name)) << name;
  EXPECT_EQ(s["point_data"].size(), vtu_field_names().size());
  EXPECT_EQ(s["point_dtypes"]["kind"], "uint8");
  EXPECT_EQ(s["point_dtypes"]["free_surface"], "uint8");
  EXPECT_EQ(s["point_dtypes"]["id"], "int64");
  EXPECT_EQ(s["point_dtypes"]["pressure"], "float64");
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      const double x = d < D ? double(p.pos.data()[i][d]) : 0.0;
      const double u = d < D ? double(p.vel.data()[i][d]) : 0.0;
      EXPECT_EQ(s["points"][i][d].get<double>(), x) << i << "," << d;
      EXPECT_EQ(s["point_data"]["velocity"][i][d].get<double>(), u) << i << "," << d;
    }
    EXPECT_EQ(s["point_data"]["pressure"][i].get<double>(), double(p.pressure.data()[i]));
    EXPECT_EQ(s["point_data"]["pnd"][i].get<double>(), double(p.pnd.data()[i]));
    EXPECT_EQ(s["point_data"]["kind"][i].get<int>(), int(p.kind.data()[i]));
    EXPECT_EQ(s["point_data"]["free_surface"][i].get<int>(), int(p.surface.data()[i]));
    EXPECT_EQ(s["point_data"]["id"][i].get<std::int64_t>(), p.id.data()[i]);
  }
}

TEST(VtuWriter, Binary2d) {
  check_frame<2>(VtuEncoding::binary);
}
TEST(VtuWriter, Ascii2d) {
  check_frame<2>(VtuEncoding::ascii);
}
TEST(VtuWriter, Binary3d) {
  check_frame<3>(VtuEncoding::binary);
}
TEST(VtuWriter, Ascii3d) {
  check_frame<3>(VtuEncoding::ascii);
}

TEST(VtuWriter, SubsetOfFields) {
  if (!test::have_meshio()) GTEST_SKIP() << "/usr/bin/python3 cannot import meshio";
  test::TempDir dir;
  const auto p = sample_particles<2>(4);
  const std::string path = dir.file("f.vtu");
  write_vtu<2>(path, p, {"pressure", "kind"}, VtuEncoding::binary, 0.0);
  const json s = read_back(path, dir);
  EXPECT_EQ(s["point_data"].size(), 2u);
  EXPECT_TRUE(s["point_data"].contains("pressure"));
  EXPECT_TRUE(s["point_data"].contains("kind"));
}

TEST(VtuWriter, HeaderAndErrors) {
  test::TempDir dir;
  const auto p = sample_particles<3>(2);
  const std::string path = dir.file("f.vtu");
  write_vtu<3>(path, p, {"velocity"}, VtuEncoding::binary, 1.5);
  const std::string text = test::read_text(path);
  EXPECT_THAT(text, ::testing::HasSubstr("type=\"UnstructuredGrid\""));
  EXPECT_THAT(text, ::testing::HasSubstr("header_type=\"UInt64\""));
  EXPECT_THAT(text, ::testing::HasSubstr("<AppendedData encoding=\"raw\">"));
  EXPECT_THAT(text, ::testing::HasSubstr("Name=\"TimeValue\""));
  EXPECT_THROW(write_vtu<3>(path, p, {"colour"}, VtuEncoding::binary, 0.0), std::invalid_argument);
  EXPECT_EQ(vtu_frame_name(42), "particles_000042.vtu");
}

}  // namespace
}  // namespace mps
