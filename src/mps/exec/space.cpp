#include "mps/exec/space.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "mps/exec/parallel.hpp"

#if defined(MPS_HAVE_CUDA)
#include <cuda_runtime.h>
#endif
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace mps::exec {

const char* to_string(Backend b) {
  return b == Backend::cuda ? "cuda" : "host";
}

bool parse_backend(const std::string& text, Backend& out) {
  if (text == "host") {
    out = Backend::host;
    return true;
  }
  if (text == "cuda") {
    out = Backend::cuda;
    return true;
  }
  return false;
}

bool cuda_compiled() {
#if defined(MPS_HAVE_CUDA)
  return true;
#else
  return false;
#endif
}

bool cuda_device_available() {
#if defined(MPS_HAVE_CUDA)
  int count = 0;
  return cudaGetDeviceCount(&count) == cudaSuccess && count > 0;
#else
  return false;
#endif
}

std::string cuda_device_description() {
#if defined(MPS_HAVE_CUDA)
  int count = 0;
  const cudaError_t err = cudaGetDeviceCount(&count);
  if (err != cudaSuccess) return std::string("no CUDA device (") + cudaGetErrorString(err) + ")";
  if (count == 0) return "no CUDA device";
  cudaDeviceProp prop{};
  cudaGetDeviceProperties(&prop, 0);
  return std::string(prop.name) + ", sm_" + std::to_string(prop.major) +
         std::to_string(prop.minor) + ", " + std::to_string(prop.totalGlobalMem / (1024 * 1024)) +
         " MiB";
#else
  return "CUDA not compiled in (configure with -DMPS_ENABLE_CUDA=ON)";
#endif
}

std::string host_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

std::string device_description(Backend b) {
  return b == Backend::cuda ? cuda_device_description() : host_description();
}

void synchronize(Backend b) {
#if defined(MPS_HAVE_CUDA)
  if (b == Backend::cuda) detail::cuda_check(static_cast<int>(cudaDeviceSynchronize()), "sync");
#else
  (void)b;
#endif
}

int host_threads() {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void set_host_threads(int n) {
#if defined(_OPENMP)
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

namespace detail {

void cuda_not_in_this_translation_unit(const char* label) {
  throw std::runtime_error(std::string("launch '") + label +
                           "' asked for the CUDA backend, but this code was compiled without CUDA");
}

void cuda_check(int code, const char* what) {
#if defined(MPS_HAVE_CUDA)
  if (code != 0) {
    throw std::runtime_error(std::string("CUDA error in ") + what + ": " +
                             cudaGetErrorString(static_cast<cudaError_t>(code)));
  }
#else
  if (code != 0) throw std::runtime_error(std::string("CUDA error in ") + what);
#endif
}

}  // namespace detail
}  // namespace mps::exec
