// mps render: a tiny synthetic frame gives a PNG of the asked size with
// non-background pixels where the particles are and background elsewhere.
#include "mps/app/render.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mps/io/pvd_collection.hpp"
#include "mps/io/vtu_writer.hpp"

namespace mps::app {
namespace {

bool is_background(const Image& img, int x, int y) {
  const auto* p = img.at(x, y);
  return p[0] == kBackground[0] && p[1] == kBackground[1] && p[2] == kBackground[2];
}

/// A 5 x 5 x 5 block of fluid at spacing 0.1 around (1, 2, 3) and one wall particle far away.
VtuFrame block() {
  VtuFrame f;
  f.time = 0.25;
  VtuArray kind, pressure, vel;
  vel.components = 3;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) {
        f.xyz.insert(f.xyz.end(), {1 + 0.1 * (i - 2), 2 + 0.1 * (j - 2), 3 + 0.1 * (k - 2)});
        kind.values.push_back(0);
        pressure.values.push_back(100.0 * j);
        vel.values.insert(vel.values.end(), {double(i), 0.0, 0.0});
      }
  f.xyz.insert(f.xyz.end(), {5.0, 2.0, 3.0});
  kind.values.push_back(1);
  pressure.values.push_back(0);
  vel.values.insert(vel.values.end(), {0.0, 0.0, 0.0});
  f.points = kind.values.size();
  f.arrays["kind"] = kind;
  f.arrays["pressure"] = pressure;
  f.arrays["velocity"] = vel;
  return f;
}

TEST(Render, ParticlesWhereExpected) {
  RenderOptions o;
  o.width = 320;
  o.height = 200;
  o.field = "pressure";
  for (const char* view : {"3d", "xy"}) {
    o.view = view;
    RenderInfo info;
    const Image img = render_frame(block(), o, &info);
    ASSERT_EQ(img.width, 320);
    ASSERT_EQ(img.height, 200);
    ASSERT_EQ(img.rgb.size(), 3u * 320 * 200);
    EXPECT_EQ(info.drawn, 125u);  // walls are not drawn by default
    EXPECT_NEAR(info.spacing, 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(info.vmin, 0);
    EXPECT_DOUBLE_EQ(info.vmax, 400);
    // Every fluid particle's centre pixel is drawn; the wall particle's is not.
    const VtuFrame f = block();
    for (std::size_t i = 0; i + 1 < f.points; ++i) {
      const auto [x, y] = project(info, f.xyz[3 * i], f.xyz[3 * i + 1], f.xyz[3 * i + 2]);
      EXPECT_FALSE(is_background(img, int(x), int(y))) << view << " particle " << i;
    }
    const auto [wx, wy] = project(info, 5.0, 2.0, 3.0);
    EXPECT_TRUE(is_background(img, int(wx), int(wy))) << view;
    EXPECT_TRUE(is_background(img, 1, img.height - 2)) << view;
  }
}

TEST(Render, WallsClipAndFieldErrors) {
  RenderOptions o;
  o.width = 200;
  o.height = 120;
  o.annotate = false;
  o.walls = true;
  o.view = "xy";
  RenderInfo info;
  Image img = render_frame(block(), o, &info);
  EXPECT_EQ(info.drawn, 126u);
  const auto [wx, wy] = project(info, 5.0, 2.0, 3.0);
  EXPECT_FALSE(is_background(img, int(wx), int(wy)));
  o.clip = {"x<1.05"};  // drops the columns i = 3, 4 and the wall
  img = render_frame(block(), o, &info);
  EXPECT_EQ(info.drawn, 75u);
  o.clip = {"q<1"};
  EXPECT_THROW(render_frame(block(), o), std::invalid_argument);
  o.clip = {};
  o.field = "nope";
  EXPECT_THROW(render_frame(block(), o), std::invalid_argument);
  o.field = "velocity";  // magnitude of a vector array
  render_frame(block(), o, &info);
  EXPECT_DOUBLE_EQ(info.vmax, 4);
}

TEST(Render, PngFileFromRunDirectory) {
  const auto* ti = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mps_app_" + std::string(ti->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A run directory with two frames: --time picks the nearest.
  ParticleSet<3> p(exec::Backend::host, 8);
  for (int i = 0; i < 8; ++i) {
    p.pos.data()[i] = Vec<3>{Real(0.1 * (i & 1)), Real(0.1 * ((i >> 1) & 1)), Real(0.1 * (i >> 2))};
    p.kind.data()[i] = 0;
  }
  PvdCollection pvd(dir.string());
  write_vtu<3>((dir / vtu_frame_name(0)).string(), p, vtu_field_names(), VtuEncoding::binary, 0.0);
  pvd.add(0.0, vtu_frame_name(0));
  write_vtu<3>((dir / vtu_frame_name(1)).string(), p, vtu_field_names(), VtuEncoding::ascii, 0.1);
  pvd.add(0.1, vtu_frame_name(1));
  EXPECT_EQ(pick_frame(dir.string(), 0.07), (dir / vtu_frame_name(1)).string());
  EXPECT_EQ(pick_frame(dir.string(), 0.02), (dir / vtu_frame_name(0)).string());
  EXPECT_EQ(pick_frame(dir.string(), std::nullopt), (dir / vtu_frame_name(1)).string());

  RenderOptions o;
  o.input = dir.string();
  o.out = (dir / "img.png").string();
  o.time = 0.0;
  o.width = 64;
  o.height = 48;
  ASSERT_EQ(render_command(o), 0);

  png_image im{};
  im.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&im, o.out.c_str()));
  EXPECT_EQ(im.width, 64u);
  EXPECT_EQ(im.height, 48u);
  im.format = PNG_FORMAT_RGB;
  std::vector<png_byte> px(PNG_IMAGE_SIZE(im));
  ASSERT_TRUE(png_image_finish_read(&im, nullptr, px.data(), 0, nullptr));
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < px.size(); i += 3)
    drawn += !(px[i] == 255 && px[i + 1] == 255 && px[i + 2] == 255);
  EXPECT_GT(drawn, 50u);

  o.input = (dir / "missing").string();
  EXPECT_EQ(render_command(o), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mps::app
