#pragma once
// Compile-time configuration shared by every file, host or device.
// This header (and the rest of src/mps/exec) is the only place that knows
// about OpenMP or CUDA.
#include <cstddef>
#include <cstdint>

#if defined(__CUDACC__)
#define MPS_HD __host__ __device__
#define MPS_LAMBDA [=] __host__ __device__
// Before a host-device template that a host-only functor may instantiate
// (exec::build_rows's host emitter): that instantiation runs only on the host.
#define MPS_HD_TEMPLATE_ALSO_HOST_ONLY _Pragma("nv_exec_check_disable")
#else
#define MPS_HD
#define MPS_LAMBDA [=]
#define MPS_HD_TEMPLATE_ALSO_HOST_ONLY
#endif

namespace mps {

#if defined(MPS_SINGLE_PRECISION)
using Real = float;
#else
using Real = double;
#endif

/// Particle index. 32 bits halve the neighbour-list traffic; 2^31 particles
/// is far beyond one device.
using Index = std::int32_t;

/// Offsets into CSR arrays (neighbour lists, matrices) can exceed 2^31.
using Offset = std::int64_t;

}  // namespace mps
