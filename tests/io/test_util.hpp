#pragma once
// Scratch directories and small file helpers for the io tests.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace mps::test {

/// A fresh directory per test, unique per process: the suite runs once per
/// thread count, possibly at the same time.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("mps_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline const char* kPython = "/usr/bin/python3";

/// True when Debian's python3 with meshio (and numpy) is there.
inline bool have_meshio() {
  static const bool ok =
      std::system("/usr/bin/python3 -c 'import meshio, numpy' >/dev/null 2>&1") == 0;
  return ok;
}

inline bool have_python() {
  static const bool ok = std::system("/usr/bin/python3 -c 'import xml.etree' >/dev/null 2>&1") == 0;
  return ok;
}

inline std::string source_path(const std::string& rel) {
  return std::string(MPS_SOURCE_DIR) + "/" + rel;
}

}  // namespace mps::test
