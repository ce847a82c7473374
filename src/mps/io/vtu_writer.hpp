#pragma once
// One particle frame as a VTK XML UnstructuredGrid (.vtu) that ParaView,
// meshio and VTK read: one VTK_VERTEX cell per particle, Points as Float64
// with z = 0 in 2D, and named point arrays (see docs/output-format.md).
#include <cstddef>
#include <string>
#include <vector>

#include "mps/core/particle_set.hpp"
#include "mps/io/case.hpp"

namespace mps {

/// The point arrays write_vtu knows, in the order it writes them.
const std::vector<std::string>& vtu_field_names();

/// "particles_000042.vtu": the frame file name in the output directory.
std::string vtu_frame_name(std::size_t frame);

/// Writes host_particles (Backend::host; the caller copies from the device)
/// to path, atomically. fields is a subset of vtu_field_names();
/// time is stored as the TimeValue field data. Throws std::invalid_argument
/// for an unknown field or a device set, std::runtime_error when writing fails.
template <int D>
void write_vtu(const std::string& path, const ParticleSet<D>& host_particles,
               const std::vector<std::string>& fields, VtuEncoding enc, double time);

extern template void write_vtu<2>(const std::string&, const ParticleSet<2>&,
                                  const std::vector<std::string>&, VtuEncoding, double);
extern template void write_vtu<3>(const std::string&, const ParticleSet<3>&,
                                  const std::vector<std::string>&, VtuEncoding, double);

}  // namespace mps
