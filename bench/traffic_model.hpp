#pragma once
// Memory-traffic model of every labelled kernel of a time step: the bytes a
// call must move at least ("compulsory": each array it touches read or
// written once, gathers of neighbour data served from cache). Dividing by the
// label's measured time gives the bandwidth it achieved, and dividing that by
// the copy bandwidth of the same process says how close to its memory-traffic
// bound the kernel runs (issue 8, item 4). Labels without a model return
// nothing and are reported as unmodelled time.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mps/exec/config.hpp"
#include "mps/exec/timers.hpp"

namespace mps::bench {

/// Sizes of the state a step works on.
struct TrafficSizes {
  int dimension = 3;
  double particles = 0;        ///< all particles (rows of the PPE)
  double neighbor_pairs = 0;   ///< CSR entries of the neighbour list (re_max)
  double matrix_nonzeros = 0;  ///< of the PPE matrix
  double cells = 0;            ///< of the neighbour-search grid
  int sort_passes = 0;         ///< radix passes of the cell sort (8 bits each)
};

/// Bytes of the particle fields that particles_permute moves, per particle:
/// pos, vel, 4 scalars (pressure, pnd, pnd_k, pnd_km1), kind, surface, id.
inline double particle_field_bytes(int d) {
  return 2.0 * d * sizeof(Real) + 4.0 * sizeof(Real) + 2.0 + sizeof(std::int64_t);
}
inline constexpr double kPermutedFields = 9;

/// Compulsory bytes of one call of `label`, or nothing for an unmodelled one.
inline std::optional<double> label_bytes_per_call(const std::string& label, const TrafficSizes& s) {
  const double n = s.particles, pairs = s.neighbor_pairs, nnz = s.matrix_nonzeros;
  const double r = sizeof(Real), v = s.dimension * sizeof(Real);
  const double off = sizeof(Offset), idx = sizeof(Index), kind = 1;
  const double list = n * off + pairs * idx;  // offsets + neighbour indices
  const double csr = n * off + nnz * (idx + r);
  // neighbour search
  if (label == "neighbor_bbox") return n * v;
  if (label == "neighbor_cell_ids") return n * (v + 4 + idx);
  if (label == "neighbor_sort")  // per pass: read keys twice (histogram, scatter), write pairs
    return s.sort_passes * n * (4 + 4 + idx + 4 + idx);
  if (label == "particles_permute")  // per field: gather old, write new, read the order
    return n * (2 * particle_field_bytes(s.dimension) / kPermutedFields + idx);
  if (label == "neighbor_cell_offsets") return (s.cells + 1) * idx + n * 4;
  if (label == "neighbor_count") return n * v + s.cells * idx + n * idx;
  if (label == "neighbor_scan") return n * idx + (n + 1) * off;
  if (label == "neighbor_fill") return n * v + n * off + pairs * idx;
  // the host's one-pass build: positions and cells read, counts and the
  // per-thread rows written; then the rows copied into place
  if (label == "neighbor_rows") return n * v + s.cells * idx + n * idx + pairs * idx;
  if (label == "neighbor_rows_copy") return 2 * pairs * idx;
  // operators
  if (label == "neighbor_coords") return 2 * n * v;  // positions read, by coordinate written
  if (label == "pnd") return list + n * (v + kind + r);
  if (label == "pnd_free_surface") return list + n * (v + kind + r) + n * kind;
  if (label == "pnd_error") return n * (r + 2 * kind);
  if (label == "pnd_history") return n * 4 * r;
  if (label == "free_surface") return n * (r + 2 * kind);
  if (label == "explicit_forces") return list + n * (2 * v + kind) + n * v;
  if (label == "predict") return n * (kind + v + 4 * v);
  if (label == "collision") return list + n * (2 * v + kind) + n * v;
  if (label == "collision_apply") return n * v;
  if (label == "pressure_clamp") return n * 2 * r;
  // with the minimum-pressure shift in the same pass (the second walk over
  // i's neighbours is served from cache)
  if (label == "gradient_standard" || label == "gradient_iribe_nakaza2011")
    return list + n * (v + r + kind) + n * (v + 1);
  // khayyer_gotoh2008: p_hat in a pass of its own, then read beside p
  if (label == "minimum_pressure") return list + n * (v + r + kind) + n * r;
  if (label == "gradient_khayyer_gotoh2008") return list + n * (v + 2 * r + kind) + n * (v + 1);
  // khayyer_gotoh2008_global_min: one reduction for the shift, then p only
  if (label == "lowest_pressure") return n * (r + kind);
  if (label == "gradient_khayyer_gotoh2008_global_min")
    return list + n * (v + r + kind) + n * (v + 1);
  if (label == "correct") return n * (kind + v + 4 * v);
  if (label == "speed_sums") return n * (v + kind);
  if (label == "check_finite") return n * (2 * v + r);
  if (label == "domain_check") return n * (v + kind);
  // PPE assembly
  if (label == "ppe_count") return list + n * (v + 2 * kind) + n * idx;
  if (label == "ppe_scan") return n * idx + (n + 1) * off;
  if (label == "ppe_fill")  // reads list, pos, kinds, three PND; writes the matrix, rhs, diag
    return list + n * (v + 2 * kind + 3 * r) + nnz * (idx + r) + n * 2 * r;
  // Jacobi PCG (src/mps/ppe/pcg.cpp)
  if (label == "pcg_norm_b") return n * r;
  if (label == "pcg_init") return csr + n * 6 * r;      // b, x, inv_diag read; r, z, p written
  if (label == "pcg_spmv_dot") return csr + n * 2 * r;  // p read, q written
  if (label == "pcg_update") return n * 8 * r;          // x, r read+written; p, q, inv_diag read; z
  if (label == "pcg_direction") return n * 3 * r;       // z read, p read+written
  if (label == "ppe_spmv") return csr + n * 2 * r;
  return std::nullopt;
}

/// Bytes of one Jacobi-PCG iteration per PPE row: the three passes above.
inline double cg_iteration_bytes_per_row(double nonzeros_per_row) {
  const double r = sizeof(Real);
  return sizeof(Offset) + nonzeros_per_row * (sizeof(Index) + r) + 2 * r + 8 * r + 3 * r;
}

/// The part of the step that is not the pressure solve or its assembly.
inline bool is_non_ppe_label(const std::string& label) {
  return label.rfind("pcg_", 0) != 0 && label.rfind("ppe_", 0) != 0 && label.rfind("mg_", 0) != 0;
}

/// Achieved bandwidth of each label over the measured steps, and of the
/// groups: the non-PPE part (neighbour search and operators), the PPE
/// assembly, and the CG solve.
struct TrafficReport {
  struct Label {
    std::string label;
    double bytes_per_step = 0, seconds_per_step = 0;
  };
  std::vector<Label> labels;  ///< modelled labels
  double unmodelled_seconds_per_step = 0;
  double group_bytes[3] = {}, group_seconds[3] = {};  ///< non-PPE, assembly, solve
};

enum TrafficGroup { kNonPpe = 0, kAssembly = 1, kSolve = 2 };

inline TrafficGroup traffic_group(const std::string& label) {
  if (is_non_ppe_label(label)) return kNonPpe;
  if (label.rfind("ppe_", 0) == 0) return kAssembly;
  return kSolve;
}

inline TrafficReport traffic_report(const std::vector<exec::TimerEntry>& entries, int steps,
                                    const TrafficSizes& sizes) {
  TrafficReport t;
  for (const exec::TimerEntry& e : entries) {
    const double seconds = e.seconds / steps;
    const std::optional<double> b = label_bytes_per_call(e.label, sizes);
    if (!b) {
      t.unmodelled_seconds_per_step += seconds;
      continue;
    }
    const double bytes = *b * static_cast<double>(e.calls) / steps;
    t.labels.push_back({e.label, bytes, seconds});
    const TrafficGroup g = traffic_group(e.label);
    t.group_bytes[g] += bytes;
    t.group_seconds[g] += seconds;
  }
  return t;
}

inline nlohmann::json to_json(const TrafficReport& t, double particles, double copy_gbs) {
  auto gbs = [](double bytes, double s) {
    return s > 0 ? bytes / s * 1e-9 : 0.0;
  };
  nlohmann::json j, labels;
  for (const TrafficReport::Label& l : t.labels) {
    const double g = gbs(l.bytes_per_step, l.seconds_per_step);
    labels[l.label] = {{"bytes_per_particle_per_step", l.bytes_per_step / particles},
                       {"bandwidth_gbs", g},
                       {"fraction_of_copy", copy_gbs > 0 ? g / copy_gbs : 0.0}};
  }
  j["labels"] = labels;
  const char* names[3] = {"non_ppe", "ppe_assembly", "cg_solve"};
  for (int k = 0; k < 3; ++k) {
    const double g = gbs(t.group_bytes[k], t.group_seconds[k]);
    j[names[k]] = {{"bytes_per_particle_per_step", t.group_bytes[k] / particles},
                   {"seconds_per_step", t.group_seconds[k]},
                   {"bandwidth_gbs", g},
                   {"fraction_of_copy", copy_gbs > 0 ? g / copy_gbs : 0.0}};
  }
  j["unmodelled_seconds_per_step"] = t.unmodelled_seconds_per_step;
  return j;
}

}  // namespace mps::bench
