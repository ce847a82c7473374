#include "mps/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace mps {
namespace {

std::size_t files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplaces) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  io::write_file_atomic(path, "first");
  io::write_file_atomic(path, "second");
  EXPECT_EQ(io::read_file(path), "second");
  EXPECT_EQ(files_in(dir.path()), 1u);  // no temporary file left behind
}

TEST(AtomicFile, WithoutCommitTargetIsUntouched) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  io::write_file_atomic(path, "old");
  {
    io::AtomicFile f(path);
    f.stream() << "partial";
  }
  EXPECT_EQ(io::read_file(path), "old");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(AtomicFile, MissingDirectoryThrows) {
  test::TempDir dir;
  EXPECT_THROW(io::write_file_atomic(dir.file("no/such/dir/a.txt"), "x"), std::runtime_error);
  EXPECT_THROW(io::read_file(dir.file("missing.txt")), std::runtime_error);
}

}  // namespace
}  // namespace mps
