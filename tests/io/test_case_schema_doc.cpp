// docs/case-format.md carries the generated key reference; this test keeps
// it in step with the schema. After changing the schema, regenerate with
//   MPS_UPDATE_DOCS=1 ./mps_io_tests --gtest_filter='CaseSchemaDoc.*'
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "mps/io/case_reader.hpp"
#include "test_util.hpp"

namespace mps {
namespace {

const std::string kBegin = "<!-- BEGIN GENERATED KEYS: case_schema_markdown() -->\n";
const std::string kEnd = "<!-- END GENERATED KEYS -->";

TEST(CaseSchemaDoc, EveryKeyIsDocumented) {
  const std::string md = case_schema_markdown();
  for (const char* key :
       {"`simulation.dimension`", "`simulation.particle_spacing`", "`fluid.surface_tension`",
        "`physics.gravity`", "`scheme.re_laplacian`", "`ppe.tolerance`", "`output.fields`",
        "[[geometry.fluid_box]]", "[[geometry.fluid_sphere]]", "[[geometry.container]]",
        "[[geometry.wall_box]]"})
    EXPECT_THAT(md, ::testing::HasSubstr(key));
  EXPECT_THAT(md, ::testing::HasSubstr("`3.1` (2D), `2.1` (3D)"));
}

TEST(CaseSchemaDoc, DocsFileIsUpToDate) {
  const std::string path = test::source_path("docs/case-format.md");
  std::string doc = test::read_text(path);
  const auto b = doc.find(kBegin);
  const auto e = doc.find(kEnd);
  ASSERT_NE(b, std::string::npos) << path << " lacks the marker " << kBegin;
  ASSERT_NE(e, std::string::npos) << path << " lacks the marker " << kEnd;
  const std::string generated = case_schema_markdown();
  const std::string current = doc.substr(b + kBegin.size(), e - b - kBegin.size());
  if (current != generated && std::getenv("MPS_UPDATE_DOCS")) {
    doc.replace(b + kBegin.size(), e - b - kBegin.size(), generated);
    test::write_text(path, doc);
    GTEST_SKIP() << "regenerated " << path;
  }
  EXPECT_EQ(current, generated)
      << path << " is out of date; regenerate it with "
      << "MPS_UPDATE_DOCS=1 mps_io_tests --gtest_filter='CaseSchemaDoc.*'";
}

}  // namespace
}  // namespace mps
