#pragma once
// The backends a test suite is registered for: the host always, CUDA where
// the build has it (MPS_HAVE_CUDA). A CUDA instance on a machine without a
// device skips with the reason, so one binary serves both kinds of machine.
//
//   class MySuite : public test::BackendTest {};
//   TEST_P(MySuite, Something) { const exec::Backend b = backend(); ... }
//   INSTANTIATE_TEST_SUITE_P(Backends, MySuite, test::all_backends(), test::backend_name);
//
// gives MySuite.Something/host and (CUDA builds) MySuite.Something/cuda.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mps/exec/space.hpp"

namespace mps::test {

/// The backends this build has: host, and cuda when compiled with CUDA.
inline std::vector<exec::Backend> compiled_backends() {
  std::vector<exec::Backend> b{exec::Backend::host};
#if defined(MPS_HAVE_CUDA)
  b.push_back(exec::Backend::cuda);
#endif
  return b;
}

/// The backends a test can run on here: the compiled ones, less CUDA
/// without a device (for tests that loop over backends instead of being
/// parameterised).
inline std::vector<exec::Backend> usable_backends() {
  std::vector<exec::Backend> b{exec::Backend::host};
  if (exec::cuda_device_available()) b.push_back(exec::Backend::cuda);
  return b;
}

/// The parameter generator of INSTANTIATE_TEST_SUITE_P.
inline auto all_backends() {
  return ::testing::ValuesIn(compiled_backends());
}

/// Test-name suffix: "host" or "cuda".
inline std::string backend_name(const ::testing::TestParamInfo<exec::Backend>& info) {
  return exec::to_string(info.param);
}

/// Why backend b cannot run here ("" when it can).
inline std::string missing_device(exec::Backend b) {
  if (b == exec::Backend::cuda && !exec::cuda_device_available())
    return "no CUDA device: " + exec::cuda_device_description();
  return {};
}

/// GTEST_SKIP() returns from the function it is written in, so this is a
/// macro: it skips the calling test when b is cuda and there is no device.
#define MPS_SKIP_WITHOUT_DEVICE(b)                                                     \
  do {                                                                                 \
    const std::string mps_missing_device_reason = ::mps::test::missing_device(b);      \
    if (!mps_missing_device_reason.empty()) GTEST_SKIP() << mps_missing_device_reason; \
  } while (0)

/// Base of a backend-parameterised suite: SetUp skips a CUDA instance
/// without a device (skip_without_device), so the body never sees one.
class BackendTest : public ::testing::TestWithParam<exec::Backend> {
 protected:
  void SetUp() override { skip_without_device(GetParam()); }
  static void skip_without_device(exec::Backend b) { MPS_SKIP_WITHOUT_DEVICE(b); }
  exec::Backend backend() const { return GetParam(); }
};

}  // namespace mps::test
