#pragma once
// Writes a case file into a scratch directory and reads it back.
#include <string>
#include <vector>

#include "mps/io/case_reader.hpp"
#include "test_util.hpp"

namespace mps::test {

inline const char* kMinimal2d = R"(
[simulation]
dimension = 2
particle_spacing = 0.01
end_time = 0.5

[[geometry.fluid_box]]
min = [0.0, 0.0]
max = [0.2, 0.1]
)";

class CaseFiles {
 public:
  Case read(const std::string& text, const std::vector<std::string>& overrides = {}) {
    write_text(path(), text);
    return read_case(path(), overrides);
  }

  /// what() of the CaseError that reading throws, or "" when it reads.
  std::string error(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      read(text, overrides);
    } catch (const CaseError& e) {
      return e.what();
    }
    return "";
  }

  std::string path() const { return dir_.file("case.toml"); }
  const TempDir& dir() const { return dir_; }

 private:
  TempDir dir_;
};

}  // namespace mps::test
