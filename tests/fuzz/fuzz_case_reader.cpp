// libFuzzer target over the case reader: any input is either a case or a
// CaseError; anything else (another exception, a crash, a sanitizer report)
// is a bug. The bytes after the first NUL, if any, are one --set override.
//
// With clang the target links libFuzzer (-fsanitize=fuzzer); with other
// compilers fuzz_driver.cpp provides main(), replaying a corpus and random
// mutations of it for a bounded time.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mps/io/case_reader.hpp"

namespace {

const std::string& scratch_file() {
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("mps_fuzz_case_" + std::to_string(::getpid()) + ".toml"))
                                      .string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto nul = input.find('\0');
  std::vector<std::string> overrides;
  if (nul != std::string::npos) overrides.push_back(input.substr(nul + 1));
  {
    std::ofstream out(scratch_file(), std::ios::binary | std::ios::trunc);
    out.write(input.data(), static_cast<std::streamsize>(nul == std::string::npos ? size : nul));
  }
  try {
    const mps::Case c = mps::read_case(scratch_file(), overrides);
    // A case that was read must survive its own resolved form.
    (void)mps::resolved_case_toml(c);
  } catch (const mps::CaseError&) {
  }
  return 0;
}
