// --set KEY=VALUE overrides.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "case_test_util.hpp"

namespace mps {
namespace {

using test::kMinimal2d;
using ::testing::HasSubstr;

TEST(CaseOverrides, ReplaceFileValues) {
  test::CaseFiles f;
  const Case c =
      f.read(kMinimal2d, {"simulation.end_time=0.2", "simulation.particle_spacing = 0.005",
                          "scheme.gradient=\"standard\""});
  EXPECT_DOUBLE_EQ(c.end_time, 0.2);
  EXPECT_DOUBLE_EQ(c.solver.particle_spacing, 0.005);
  EXPECT_EQ(c.solver.gradient, Gradient::standard);
}

TEST(CaseOverrides, BareWordsAreStrings) {
  test::CaseFiles f;
  const Case c = f.read(kMinimal2d, {"scheme.gradient=standard", "simulation.name=run 7",
                                     "output.directory=2", "ppe.preconditioner=none"});
  EXPECT_EQ(c.solver.gradient, Gradient::standard);
  EXPECT_EQ(c.name, "run 7");
  EXPECT_EQ(c.output.directory, "2");  // a string key takes the text even when it is a number
  EXPECT_EQ(c.solver.preconditioner, Preconditioner::none);
}

TEST(CaseOverrides, KeysAbsentFromTheFileAndArrays) {
  test::CaseFiles f;
  const Case c = f.read(kMinimal2d, {"fluid.density=998", "physics.gravity=[0, -1]",
                                     "output.fields=[\"pressure\"]", "output.format=ascii"});
  EXPECT_DOUBLE_EQ(c.solver.density, 998.0);
  EXPECT_DOUBLE_EQ(c.solver.gravity[1], -1.0);
  EXPECT_EQ(c.output.fields, std::vector<std::string>{"pressure"});
  EXPECT_EQ(c.output.encoding, VtuEncoding::ascii);
}

TEST(CaseOverrides, DimensionOverrideChangesDefaults) {
  test::CaseFiles f;
  const Case c =
      f.read("[simulation]\ndimension = 2\nparticle_spacing = 0.01\n", {"simulation.dimension=3"});
  EXPECT_EQ(c.solver.dimension, 3);
  EXPECT_DOUBLE_EQ(c.solver.re_laplacian, 2.1);
}

TEST(CaseOverrides, GeometryEntriesByIndex) {
  test::CaseFiles f;
  const Case c =
      f.read(kMinimal2d, {"geometry.fluid_box.0.max=[0.4, 0.3]", "geometry.fluid_box.1.min=[1, 1]",
                          "geometry.fluid_box.1.max=[2, 2]", "geometry.container.0.min=[0, 0]",
                          "geometry.container.0.max=[3, 3]"});
  ASSERT_EQ(c.geometry.fluid_boxes.size(), 2u);
  EXPECT_DOUBLE_EQ(c.geometry.fluid_boxes[0].max[0], 0.4);
  EXPECT_DOUBLE_EQ(c.geometry.fluid_boxes[1].max[1], 2.0);
  ASSERT_EQ(c.geometry.containers.size(), 1u);
  EXPECT_DOUBLE_EQ(c.geometry.containers[0].max[0], 3.0);
}

TEST(CaseOverrides, ErrorsNameTheOverride) {
  test::CaseFiles f;
  EXPECT_THAT(f.error(kMinimal2d, {"simulation.end_time=-1"}),
              HasSubstr(f.path() + ": --set simulation.end_time = -1: must be > 0"));
  EXPECT_THAT(f.error(kMinimal2d, {"simulation.endtime=1"}),
              HasSubstr("--set simulation.endtime = 1: unknown key (did you mean "
                        "simulation.end_time?)"));
  EXPECT_THAT(f.error(kMinimal2d, {"scheme.gradient=fancy"}),
              HasSubstr("--set scheme.gradient = \"fancy\": must be one of"));
  EXPECT_THAT(f.error(kMinimal2d, {"fluid.density=heavy"}),
              HasSubstr("--set fluid.density = \"heavy\": expected a number"));
  EXPECT_THAT(f.error(kMinimal2d, {"simulation.end_time"}), HasSubstr("expected KEY=VALUE"));
  EXPECT_THAT(f.error(kMinimal2d, {"=1"}), HasSubstr("expected KEY=VALUE"));
  EXPECT_THAT(f.error(kMinimal2d, {"geometry.fluid_box.5.max=[1, 1]"}), HasSubstr("has 1 entries"));
  EXPECT_THAT(f.error(kMinimal2d, {"simulation.end_time.x=1"}), HasSubstr("not a table"));
}

}  // namespace
}  // namespace mps
