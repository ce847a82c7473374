#include "mps/exec/bandwidth.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>

#include "mps/exec/buffer.hpp"
#include "mps/exec/parallel.hpp"

#if defined(MPS_HAVE_CUDA)
#include <cuda_runtime.h>
#endif
#if defined(__unix__)
#include <unistd.h>
#endif

namespace mps::exec {

namespace {

/// "32768K", "32M" or a plain byte count, as /sys/.../cache/index*/size has it.
std::size_t parse_cache_size(const std::string& text) {
  std::size_t value = 0;
  std::size_t k = 0;
  while (k < text.size() && text[k] >= '0' && text[k] <= '9')
    value = value * 10 + static_cast<std::size_t>(text[k++] - '0');
  if (k < text.size()) {
    if (text[k] == 'K' || text[k] == 'k') value *= 1024;
    if (text[k] == 'M' || text[k] == 'm') value *= 1024 * 1024;
  }
  return value;
}

std::size_t host_llc_bytes() {
#if defined(_SC_LEVEL3_CACHE_SIZE)
  const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
  if (l3 > 0) return static_cast<std::size_t>(l3);
#endif
  std::size_t best = 0;
  for (int index = 0; index < 8; ++index) {
    std::ifstream in("/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(index) + "/size");
    std::string text;
    if (in >> text) best = std::max(best, parse_cache_size(text));
  }
  return best > 0 ? best : std::size_t(32) << 20;
}

}  // namespace

std::size_t last_level_cache_bytes(Backend b) {
  if (b == Backend::cuda) {
#if defined(MPS_HAVE_CUDA)
    int device = 0, l2 = 0;
    if (cudaGetDevice(&device) == cudaSuccess &&
        cudaDeviceGetAttribute(&l2, cudaDevAttrL2CacheSize, device) == cudaSuccess && l2 > 0)
      return static_cast<std::size_t>(l2);
    cudaGetLastError();
#endif
    return std::size_t(50) << 20;
  }
  return host_llc_bytes();
}

CopyBandwidth measure_copy_bandwidth(Backend b, std::size_t bytes_per_array, int repeats) {
  const std::size_t n = std::max<std::size_t>(bytes_per_array / sizeof(double), 1);
  repeats = std::max(repeats, 1);
  Buffer<double> src_buf(b, n), dst_buf(b, n);
  const View<double> src = src_buf.view(), dst = dst_buf.view();
  // First touch on the threads that will copy (page placement on the host).
  parallel_for(
      b, "bandwidth_init", n, MPS_LAMBDA(std::size_t i) {
        src[i] = static_cast<double>(i & 1023);
        dst[i] = 0;
      });
  // One untimed pass: page faults, launch set-up, clocks ramping up.
  parallel_for(
      b, "bandwidth_copy", n, MPS_LAMBDA(std::size_t i) { dst[i] = src[i]; });
  synchronize(b);
  double best = 0, total = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    parallel_for(
        b, "bandwidth_copy", n, MPS_LAMBDA(std::size_t i) { dst[i] = src[i]; });
    synchronize(b);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = r == 0 ? s : std::min(best, s);
    total += s;
  }
  CopyBandwidth out;
  const double moved = 2.0 * static_cast<double>(n * sizeof(double));
  out.best_gbs = best > 0 ? moved / best * 1e-9 : 0;
  out.mean_gbs = total > 0 ? moved * repeats / total * 1e-9 : 0;
  out.bytes_per_array = n * sizeof(double);
  out.repeats = repeats;
  return out;
}

double copy_bandwidth_gbs(Backend b, std::size_t bytes_per_array, int repeats) {
  return measure_copy_bandwidth(b, bytes_per_array, repeats).best_gbs;
}

}  // namespace mps::exec
