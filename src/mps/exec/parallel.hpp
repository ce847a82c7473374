#pragma once
// parallel_for and reductions: a plain OpenMP loop on the host, a templated
// kernel launch on CUDA. One source serves both compilers: under g++ only the
// host branch exists and asking for CUDA raises an error.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mps/exec/config.hpp"
#include "mps/exec/space.hpp"
#include "mps/exec/timers.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

#if defined(__CUDACC__)
#include <cub/block/block_reduce.cuh>
#endif

namespace mps::exec {

struct SumOp {
  template <class T>
  MPS_HD T operator()(const T& a, const T& b) const {
    return a + b;
  }
};
struct MaxOp {
  template <class T>
  MPS_HD T operator()(const T& a, const T& b) const {
    return a < b ? b : a;
  }
};
struct MinOp {
  template <class T>
  MPS_HD T operator()(const T& a, const T& b) const {
    return b < a ? b : a;
  }
};

namespace detail {

[[noreturn]] void cuda_not_in_this_translation_unit(const char* label);
/// Throws for a CUDA call that returned code != 0, naming `what` (followed
/// by 'label' when one is given) and the launches that may have caused it
/// (launch_log.hpp).
void cuda_check(int code, const char* what, const char* label = nullptr);
/// The same, for a call that waited for the device (a synchronisation, a copy
/// into pageable memory): on success every queued launch is known to have
/// finished without a fault.
void cuda_check_sync(int code, const char* what, const char* label = nullptr);
/// Right after a launch labelled `label` (or a library call that launches,
/// CUB's): throws for a bad launch or an earlier fault, logs the launch, and
/// with sync_launches() waits for it and throws for its own fault.
void after_launch(const char* label);
/// Persistent device scratch space, grown on demand (single-threaded use).
void* device_scratch(std::size_t bytes);

#if defined(__CUDACC__)
constexpr int kBlock = 256;
constexpr int kMaxReduceBlocks = 1024;

template <class F>
__global__ void for_kernel(std::size_t n, F f) {
  const std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}

template <class T, class F, class Op>
__global__ void reduce_blocks_kernel(std::size_t n, F f, Op op, T init, T* partial) {
  using BlockReduce = cub::BlockReduce<T, kBlock>;
  __shared__ typename BlockReduce::TempStorage tmp;
  T acc = init;
  const std::size_t stride = static_cast<std::size_t>(gridDim.x) * kBlock;
  for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * kBlock + threadIdx.x; i < n;
       i += stride)
    acc = op(acc, f(i));
  const T r = BlockReduce(tmp).Reduce(acc, op);
  if (threadIdx.x == 0) partial[blockIdx.x] = r;
}

template <class T, class Op>
__global__ void reduce_final_kernel(int m, const T* partial, Op op, T init, T* out) {
  using BlockReduce = cub::BlockReduce<T, kBlock>;
  __shared__ typename BlockReduce::TempStorage tmp;
  T acc = init;
  for (int i = threadIdx.x; i < m; i += kBlock) acc = op(acc, partial[i]);
  const T r = BlockReduce(tmp).Reduce(acc, op);
  if (threadIdx.x == 0) *out = r;
}

template <class T, class F, class Op>
T device_reduce(const char* label, std::size_t n, F f, Op op, T init) {
  if (n == 0) return init;
  const std::size_t wanted = (n + kBlock - 1) / kBlock;
  const int blocks = static_cast<int>(wanted < kMaxReduceBlocks ? wanted : kMaxReduceBlocks);
  T* scratch = static_cast<T*>(device_scratch(sizeof(T) * (blocks + 1)));
  reduce_blocks_kernel<<<blocks, kBlock>>>(n, f, op, init, scratch + 1);
  after_launch(label);
  reduce_final_kernel<<<1, kBlock>>>(blocks, scratch + 1, op, init, scratch);
  after_launch(label);
  T result;
  cuda_check_sync(static_cast<int>(cudaMemcpy(&result, scratch, sizeof(T), cudaMemcpyDeviceToHost)),
                  "the result copy of reduction", label);
  return result;
}
#endif

/// Reduces [begin, end) into four interleaved partials, combined as
/// (a0 + a1) + (a2 + a3). One accumulator makes every iteration wait for the
/// previous one's addition (a latency chain); four let the core overlap them:
/// 2.7x faster on the CG update pass at 4 M rows (docs/performance.md). init
/// must be the identity of op (it is for every caller: zero, lowest, max).
template <class T, class F, class Op>
T reduce_range(std::size_t begin, std::size_t end, const F& f, const Op& op, const T& init) {
  T a0 = init, a1 = init, a2 = init, a3 = init;
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    a0 = op(a0, f(i));
    a1 = op(a1, f(i + 1));
    a2 = op(a2, f(i + 2));
    a3 = op(a3, f(i + 3));
  }
  for (; i < end; ++i) a0 = op(a0, f(i));
  return op(op(a0, a1), op(a2, a3));
}

/// Host loops of at most this many iterations run on the calling thread:
/// the fork and join of a parallel region costs microseconds, more than a
/// short pass (the multigrid's coarse levels, the small cases' vectors).
constexpr std::size_t kHostSerialBelow = 1024;

/// Deterministic for a fixed thread count: each thread reduces a fixed
/// contiguous block and the partials are combined in thread order.
template <class T, class F, class Op>
T host_reduce(std::size_t n, F f, Op op, T init) {
#if defined(_OPENMP)
  const int max_threads = omp_get_max_threads();
  if (max_threads > 1 && n > kHostSerialBelow) {
    std::vector<T> partial(static_cast<std::size_t>(max_threads), init);
    int used = 1;
#pragma omp parallel
    {
      const int t = omp_get_thread_num();
      const int nt = omp_get_num_threads();
#pragma omp single
      used = nt;
      const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
      const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
      partial[static_cast<std::size_t>(t)] = reduce_range<T>(begin, end, f, op, init);
    }
    T acc = init;
    for (int t = 0; t < used; ++t) acc = op(acc, partial[static_cast<std::size_t>(t)]);
    return acc;
  }
#endif
  return reduce_range<T>(0, n, f, op, init);
}

}  // namespace detail

/// Runs f(i) for i in [0, n). f writes only what belongs to i (gather, no
/// scatter), so results do not depend on the order of iterations.
template <class F>
void parallel_for(Backend b, const char* label, std::size_t n, F f) {
  ScopedTimer timer(b, label, n);
  if (b == Backend::cuda) {
#if defined(__CUDACC__)
    if (n == 0) return;
    const std::size_t blocks = (n + detail::kBlock - 1) / detail::kBlock;
    detail::for_kernel<<<static_cast<unsigned>(blocks), detail::kBlock>>>(n, f);
    detail::after_launch(label);
#else
    detail::cuda_not_in_this_translation_unit(label);
#endif
    return;
  }
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n > detail::kHostSerialBelow)
#endif
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) f(static_cast<std::size_t>(i));
}

/// Reduction of f(i) over [0, n) with op, starting from init.
template <class T, class F, class Op>
T reduce(Backend b, const char* label, std::size_t n, F f, Op op, T init) {
  ScopedTimer timer(b, label, n);
  if (b == Backend::cuda) {
#if defined(__CUDACC__)
    return detail::device_reduce<T>(label, n, f, op, init);
#else
    detail::cuda_not_in_this_translation_unit(label);
#endif
  }
  return detail::host_reduce<T>(n, f, op, init);
}

template <class T, class F>
T reduce_sum(Backend b, const char* label, std::size_t n, F f) {
  return reduce<T>(b, label, n, f, SumOp{}, T{});
}

template <class T, class F>
T reduce_max(Backend b, const char* label, std::size_t n, F f) {
  return reduce<T>(b, label, n, f, MaxOp{}, std::numeric_limits<T>::lowest());
}

template <class T, class F>
T reduce_min(Backend b, const char* label, std::size_t n, F f) {
  return reduce<T>(b, label, n, f, MinOp{}, std::numeric_limits<T>::max());
}

}  // namespace mps::exec
