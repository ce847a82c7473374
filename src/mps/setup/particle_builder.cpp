// Host-only: compiled by g++ in every configuration.
#include "mps/setup/particle_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "mps/exec/buffer.hpp"

namespace mps {

namespace {

using I64 = std::int64_t;

/// Lattice tolerance, in units of l0.
constexpr double kTol = 1e-9;
/// Coordinates beyond this many spacings from the origin are refused
/// (the integer lattice arithmetic stays exact far below 2^53).
constexpr double kMaxLatticeIndex = 1099511627776.0;  // 2^40

/// A box of lattice indices, inclusive on both ends; axes >= D unused.
struct IBox {
  I64 lo[3] = {0, 0, 0};
  I64 hi[3] = {-1, -1, -1};
};

template <int D>
double box_count(const IBox& b) {
  double c = 1;
  for (int d = 0; d < D; ++d) c *= static_cast<double>(std::max<I64>(0, b.hi[d] - b.lo[d] + 1));
  return c;
}

template <int D>
bool in_box(const IBox& b, const I64 k[3]) {
  for (int d = 0; d < D; ++d)
    if (k[d] < b.lo[d] || k[d] > b.hi[d]) return false;
  return true;
}

std::string name_of(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

template <int D>
std::string point_text(const Point3& p) {
  std::ostringstream os;
  os << "(" << p[0] << ", " << p[1];
  if (D == 3) os << ", " << p[2];
  os << ")";
  return os.str();
}

template <int D>
void check_finite(const Point3& p, double l0, const std::string& what, const char* field) {
  for (int d = 0; d < D; ++d) {
    const double x = static_cast<double>(p[static_cast<std::size_t>(d)]);
    if (!std::isfinite(x) || std::abs(x / l0) > kMaxLatticeIndex)
      throw GeometryError(what + ": " + field + " " + point_text<D>(p) +
                          " is not finite or too far from the origin for spacing " +
                          std::to_string(l0));
  }
}

/// Lattice points (k + 1/2) l0 with min < x < max (tolerance kTol l0).
template <int D>
IBox lattice_box(const Point3& mn, const Point3& mx, double l0, const std::string& what) {
  check_finite<D>(mn, l0, what, "min");
  check_finite<D>(mx, l0, what, "max");
  IBox b;
  for (int d = 0; d < D; ++d) {
    const double a = static_cast<double>(mn[static_cast<std::size_t>(d)]);
    const double e = static_cast<double>(mx[static_cast<std::size_t>(d)]);
    if (!(a < e))
      throw GeometryError(what + ": min " + point_text<D>(mn) + " must be below max " +
                          point_text<D>(mx) + " on every axis");
    b.lo[d] = static_cast<I64>(std::floor(a / l0 - 0.5 + kTol)) + 1;
    b.hi[d] = static_cast<I64>(std::ceil(e / l0 - 0.5 - kTol)) - 1;
  }
  return b;
}

struct ContainerBoxes {
  IBox inner, wall, outer;
  int wall_layers = 0, dummy_layers = 0;
};

template <int D>
ContainerBoxes container_boxes(const Container& c, const SolverParams& s, double l0,
                               const std::string& what) {
  ContainerBoxes cb;
  if (c.wall_layers < 1) throw GeometryError(what + ": wall_layers must be at least 1");
  cb.wall_layers = c.wall_layers;
  cb.dummy_layers = resolved_dummy_layers(c, s);
  cb.inner = lattice_box<D>(c.min, c.max, l0, what);
  if (box_count<D>(cb.inner) <= 0)
    throw GeometryError(what + ": the inner box is thinner than one particle spacing");
  cb.wall = cb.inner;
  cb.outer = cb.inner;
  for (int d = 0; d < D; ++d) {
    const bool top_open = d == 1 && c.open_top;
    cb.wall.lo[d] -= cb.wall_layers;
    cb.outer.lo[d] -= cb.wall_layers + cb.dummy_layers;
    if (!top_open) {
      cb.wall.hi[d] += cb.wall_layers;
      cb.outer.hi[d] += cb.wall_layers + cb.dummy_layers;
    }
  }
  return cb;
}

/// Sphere of lattice points center + k l0 with |k| < q = radius / l0 - kTol.
/// An ellipsoid (semi_axes given) is |k_d / q_d|^2 summed < 1 with
/// q_d = a_d / l0 - kTol; m then bounds every axis.
struct SphereLattice {
  double q2 = 0;
  I64 m = 0;  ///< |k_d| <= m
  bool ellipsoid = false;
  double qa[3] = {0, 0, 0};  ///< q_d of the ellipsoid
  I64 ma[3] = {0, 0, 0};     ///< |k_d| <= ma[d] (ellipsoid)

  /// Largest |k_x| in the row (y, z), or -1 if the row is empty.
  I64 row_half_width(I64 y, I64 z) const {
    if (!ellipsoid) return half_width(q2 - static_cast<double>(y * y + z * z));
    double f = 1.0 - (y / qa[1]) * (y / qa[1]);
    if (qa[2] > 0) f -= (z / qa[2]) * (z / qa[2]);
    return half_width(qa[0] * qa[0] * f);
  }

  /// Largest a with a^2 < t (t > 0), or -1.
  static I64 half_width(double t) {
    if (!(t > 0)) return -1;
    I64 a = static_cast<I64>(std::floor(std::sqrt(t)));
    while (a >= 0 && static_cast<double>(a) * static_cast<double>(a) >= t) --a;
    while (static_cast<double>(a + 1) * static_cast<double>(a + 1) < t) ++a;
    return a;
  }
};

template <int D>
SphereLattice sphere_lattice(const FluidSphere& sp, double l0, const std::string& what) {
  check_finite<D>(sp.center, l0, what, "center");
  const double r = static_cast<double>(sp.radius);
  if (!(r > 0) || !std::isfinite(r) || r / l0 > kMaxLatticeIndex)
    throw GeometryError(what + ": radius must be positive and finite");
  const double q = r / l0 - kTol;
  SphereLattice sl;
  sl.q2 = q > 0 ? q * q : 0;
  sl.m = q > 0 ? static_cast<I64>(std::ceil(q)) : 0;
  bool any = false, all = true;
  for (int d = 0; d < D; ++d) {
    const double a = static_cast<double>(sp.semi_axes[static_cast<std::size_t>(d)]);
    any = any || a != 0;
    all = all && a > 0 && std::isfinite(a) && a / l0 <= kMaxLatticeIndex;
  }
  if (!any) return sl;
  if (!all) throw GeometryError(what + ": semi_axes must all be positive and finite (or all 0)");
  double amax = 0;
  for (int d = 0; d < D; ++d) {
    const double a = static_cast<double>(sp.semi_axes[static_cast<std::size_t>(d)]);
    amax = std::max(amax, a);
    const double qd = a / l0 - kTol;
    sl.qa[d] = qd > 0 ? qd : 0;
    sl.ma[d] = qd > 0 ? static_cast<I64>(std::ceil(qd)) : 0;
  }
  if (std::abs(amax - r) > 1e-9 * r)
    throw GeometryError(what + ": radius must equal the largest of semi_axes");
  for (int d = 0; d < D; ++d)
    if (!(sl.qa[d] > 0))
      throw GeometryError(what + " contains no particle: a semi-axis is too small");
  sl.ellipsoid = true;
  return sl;
}

/// Exact number of points, unless the inscribed cube alone already exceeds
/// limit (then that lower bound is returned, and the caller refuses). Below
/// that bound the exact count costs O(limit^((D-1)/D)) rows.
template <int D>
double sphere_count(const SphereLattice& sl, double limit) {
  // The box |k_d| <= floor(q_d / sqrt(D)) - 1 lies inside the sphere (ellipsoid).
  double inner = 1;
  for (int d = 0; d < D; ++d) {
    const double q = sl.ellipsoid ? sl.qa[d] : std::sqrt(sl.q2);
    const double inner_half = std::floor(q / std::sqrt(double(D))) - 1.0;
    inner *= inner_half >= 0 ? 2.0 * inner_half + 1.0 : 0.0;
  }
  if (inner > limit) return inner;
  double c = 0;
  const I64 my = sl.ellipsoid ? sl.ma[1] : sl.m;
  const I64 mz = D == 3 ? (sl.ellipsoid ? sl.ma[2] : sl.m) : 0;
  for (I64 z = -mz; z <= mz; ++z)
    for (I64 y = -my; y <= my; ++y) {
      const I64 a = sl.row_half_width(y, z);
      if (a >= 0) c += static_cast<double>(2 * a + 1);
    }
  return c;
}

template <int D>
Vec<D> to_vec(const Point3& p) {
  Vec<D> v;
  for (int d = 0; d < D; ++d) v[d] = p[static_cast<std::size_t>(d)];
  return v;
}

/// Calls f(k) for every lattice index in b, x fastest.
template <int D, class F>
void for_each_in_box(const IBox& b, F&& f) {
  I64 k[3] = {0, 0, 0};
  const I64 z0 = D == 3 ? b.lo[2] : 0, z1 = D == 3 ? b.hi[2] : 0;
  for (k[2] = z0; k[2] <= z1; ++k[2])
    for (k[1] = b.lo[1]; k[1] <= b.hi[1]; ++k[1])
      for (k[0] = b.lo[0]; k[0] <= b.hi[0]; ++k[0]) f(k);
}

/// Primitive bookkeeping during the build.
struct Plan {
  std::vector<std::string> names;  ///< per primitive
  std::vector<IBox> fluid_boxes;
  std::vector<SphereLattice> spheres;
  std::vector<ContainerBoxes> containers;
  std::vector<IBox> wall_boxes;
  double total = 0;
  double fluid = 0;
};

template <int D>
Plan make_plan(const Geometry& g, const SolverParams& s) {
  const double l0 = static_cast<double>(s.particle_spacing);
  if (!(l0 > 0) || !std::isfinite(l0))
    throw GeometryError("particle_spacing must be positive and finite");
  const double limit = std::min(static_cast<double>(g.max_particles),
                                static_cast<double>(std::numeric_limits<Index>::max()));
  Plan p;
  for (std::size_t i = 0; i < g.fluid_boxes.size(); ++i) {
    const std::string what = name_of("geometry.fluid_box", i);
    const IBox b = lattice_box<D>(g.fluid_boxes[i].min, g.fluid_boxes[i].max, l0, what);
    const double c = box_count<D>(b);
    if (c <= 0)
      throw GeometryError(what + " contains no particle: it is thinner than the spacing " +
                          std::to_string(l0) + " (lattice points at (k + 1/2) l0)");
    p.fluid_boxes.push_back(b);
    p.names.push_back(what);
    p.total += c;
    p.fluid += c;
  }
  for (std::size_t i = 0; i < g.fluid_spheres.size(); ++i) {
    const std::string what = name_of("geometry.fluid_sphere", i);
    const SphereLattice sl = sphere_lattice<D>(g.fluid_spheres[i], l0, what);
    const double c = sphere_count<D>(sl, limit);
    if (c <= 0) throw GeometryError(what + " contains no particle: its radius is too small");
    p.spheres.push_back(sl);
    p.names.push_back(what);
    p.total += c;
    p.fluid += c;
  }
  for (std::size_t i = 0; i < g.containers.size(); ++i) {
    const std::string what = name_of("geometry.container", i);
    const ContainerBoxes cb = container_boxes<D>(g.containers[i], s, l0, what);
    p.containers.push_back(cb);
    p.names.push_back(what);
    p.total += box_count<D>(cb.outer) - box_count<D>(cb.inner);
  }
  for (std::size_t i = 0; i < g.wall_boxes.size(); ++i) {
    const std::string what = name_of("geometry.wall_box", i);
    const IBox b = lattice_box<D>(g.wall_boxes[i].min, g.wall_boxes[i].max, l0, what);
    const double c = box_count<D>(b);
    if (c <= 0) throw GeometryError(what + " contains no particle: it is thinner than the spacing");
    p.wall_boxes.push_back(b);
    p.names.push_back(what);
    p.total += c;
  }
  return p;
}

void check_limit(double total, std::size_t max_particles) {
  const double hard = static_cast<double>(std::numeric_limits<Index>::max());
  const double limit = std::min(static_cast<double>(max_particles), hard);
  if (total > limit) {
    std::ostringstream os;
    os << "the geometry would create about " << total << " particles, more than the limit of "
       << static_cast<double>(limit) << " (raise max_particles or increase particle_spacing)";
    throw GeometryError(os.str());
  }
}

/// Finds fluid particles that overlap (closer than 0.5 l0) a boundary particle
/// or a fluid particle of another primitive, and marks coincident boundary
/// particles for merging. Cells of size l0 are sorted by a 64-bit key; for
/// each particle, in sorted order, each row of 3 cells is one key range that
/// a monotone pointer walks, so the whole check is O(n log n).
template <int D>
void check_overlaps(ParticleSet<D>& p, const std::vector<std::int32_t>& prim,
                    const std::vector<std::string>& names, double l0,
                    std::vector<std::uint8_t>& keep) {
  const std::size_t n = p.size();
  keep.assign(n, 1);
  if (n < 2) return;
  const Vec<D>* pos = p.pos.data();
  const std::uint8_t* kind = p.kind.data();
  double lo[D], hi[D];
  for (int d = 0; d < D; ++d) {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], static_cast<double>(pos[i][d]));
      hi[d] = std::max(hi[d], static_cast<double>(pos[i][d]));
    }
  const int bits = D == 2 ? 31 : 21;
  const double max_cells = static_cast<double>((I64{1} << bits) - 4);
  for (int d = 0; d < D; ++d)
    if ((hi[d] - lo[d]) / l0 > max_cells)
      throw GeometryError("the geometry spans more than " + std::to_string(max_cells) +
                          " particle spacings along one axis");
  struct Entry {
    std::uint64_t key;
    Index i;
  };
  std::vector<Entry> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t key = 0;
    for (int d = D - 1; d >= 0; --d) {
      const auto c =
          static_cast<std::uint64_t>(std::floor((static_cast<double>(pos[i][d]) - lo[d]) / l0) + 1);
      key = (key << bits) | c;
    }
    e[i] = Entry{key, static_cast<Index>(i)};
  }
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) {
    return a.key < b.key || (a.key == b.key && a.i < b.i);
  });
  constexpr int kRows = D == 2 ? 3 : 9;
  std::int64_t row_offset[kRows];
  {
    int r = 0;
    for (int dz = (D == 3 ? -1 : 0); dz <= (D == 3 ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        row_offset[r++] = (static_cast<std::int64_t>(dy) << bits) +
                          (D == 3 ? (static_cast<std::int64_t>(dz) << (2 * bits)) : 0);
  }
  std::size_t ptr[kRows] = {};
  const Real lim2 = static_cast<Real>(0.25 * l0 * l0);
  const auto fluid = kind_code(Kind::fluid);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = static_cast<std::size_t>(e[s].i);
    const auto key = static_cast<std::int64_t>(e[s].key);
    const bool i_fluid = kind[i] == fluid;
    for (int r = 0; r < kRows; ++r) {
      const std::int64_t first = key + row_offset[r] - 1;
      const std::int64_t last = key + row_offset[r] + 1;
      while (ptr[r] < n && static_cast<std::int64_t>(e[ptr[r]].key) < first) ++ptr[r];
      for (std::size_t t = ptr[r]; t < n && static_cast<std::int64_t>(e[t].key) <= last; ++t) {
        const std::size_t j = static_cast<std::size_t>(e[t].i);
        if (j == i) continue;
        const bool j_fluid = kind[j] == fluid;
        if (!i_fluid && j_fluid) continue;  // reported from the fluid side
        if (i_fluid && j_fluid && prim[i] == prim[j]) continue;
        const Real d2 = norm2(pos[j] - pos[i]);
        if (!(d2 < lim2)) continue;
        if (i_fluid) {
          std::ostringstream os;
          os << "fluid particle at (";
          for (int d = 0; d < D; ++d) os << (d ? ", " : "") << pos[i][d];
          os << ") of " << names[static_cast<std::size_t>(prim[i])] << " overlaps "
             << (j_fluid                            ? "fluid"
                 : kind[j] == kind_code(Kind::wall) ? "wall"
                                                    : "dummy")
             << " particle at (";
          for (int d = 0; d < D; ++d) os << (d ? ", " : "") << pos[j][d];
          os << ") of " << names[static_cast<std::size_t>(prim[j])] << " (distance "
             << std::sqrt(static_cast<double>(d2)) / l0
             << " l0 < 0.5 l0): fluid must not overlap walls or other fluid primitives";
          throw GeometryError(os.str());
        }
        // Two boundary particles on one lattice point: keep the wall one, then
        // the first built.
        if (kind[j] < kind[i] || (kind[j] == kind[i] && j < i)) keep[i] = 0;
      }
    }
  }
}

}  // namespace

int resolved_dummy_layers(const Container& c, const SolverParams& s) {
  if (c.dummy_layers >= 0) return c.dummy_layers;
  const int need = static_cast<int>(std::ceil(static_cast<double>(s.max_radius()) - kTol));
  return std::max(1, need - c.wall_layers);
}

template <int D>
double count_particles(const Geometry& g, const SolverParams& s) {
  return make_plan<D>(g, s).total;
}

template <int D>
ParticleSet<D> build_particles(const Geometry& g, const SolverParams& s) {
  const Plan plan = make_plan<D>(g, s);
  check_limit(plan.total, g.max_particles);
  if (plan.fluid <= 0)
    throw GeometryError("the geometry has no fluid particle: add a fluid box or sphere");

  const double l0 = static_cast<double>(s.particle_spacing);
  const auto n_max = static_cast<std::size_t>(plan.total);
  ParticleSet<D> p(exec::Backend::host, n_max);
  std::vector<std::int32_t> prim(n_max);
  Vec<D>* pos = p.pos.data();
  Vec<D>* vel = p.vel.data();
  std::uint8_t* kind = p.kind.data();
  std::size_t n = 0;
  std::int32_t primitive = 0;
  auto add = [&](const Vec<D>& x, const Vec<D>& v, Kind k) {
    pos[n] = x;
    vel[n] = v;
    kind[n] = kind_code(k);
    prim[n] = primitive;
    ++n;
  };
  auto lattice_point = [&](const I64 k[3]) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = static_cast<Real>((static_cast<double>(k[d]) + 0.5) * l0);
    return x;
  };

  for (std::size_t b = 0; b < plan.fluid_boxes.size(); ++b, ++primitive) {
    const Vec<D> v = to_vec<D>(g.fluid_boxes[b].velocity);
    for_each_in_box<D>(plan.fluid_boxes[b],
                       [&](const I64 k[3]) { add(lattice_point(k), v, Kind::fluid); });
  }
  for (std::size_t b = 0; b < plan.spheres.size(); ++b, ++primitive) {
    const SphereLattice& sl = plan.spheres[b];
    const FluidSphere& sp = g.fluid_spheres[b];
    const Vec<D> v = to_vec<D>(sp.velocity);
    const I64 my = sl.ellipsoid ? sl.ma[1] : sl.m;
    const I64 mz = D == 3 ? (sl.ellipsoid ? sl.ma[2] : sl.m) : 0;
    for (I64 z = -mz; z <= mz; ++z)
      for (I64 y = -my; y <= my; ++y) {
        const I64 a = sl.row_half_width(y, z);
        for (I64 x = -a; x <= a; ++x) {
          const I64 k[3] = {x, y, z};
          Vec<D> r;
          for (int d = 0; d < D; ++d)
            r[d] = static_cast<Real>(static_cast<double>(sp.center[static_cast<std::size_t>(d)]) +
                                     static_cast<double>(k[d]) * l0);
          add(r, v, Kind::fluid);
        }
      }
  }
  const Vec<D> still = Vec<D>::zero();
  for (std::size_t c = 0; c < plan.containers.size(); ++c, ++primitive) {
    const ContainerBoxes& cb = plan.containers[c];
    for_each_in_box<D>(cb.outer, [&](const I64 k[3]) {
      if (in_box<D>(cb.inner, k)) return;
      add(lattice_point(k), still, in_box<D>(cb.wall, k) ? Kind::wall : Kind::dummy);
    });
  }
  for (std::size_t w = 0; w < plan.wall_boxes.size(); ++w, ++primitive) {
    const Kind k = g.wall_boxes[w].dummy ? Kind::dummy : Kind::wall;
    for_each_in_box<D>(plan.wall_boxes[w],
                       [&](const I64 q[3]) { add(lattice_point(q), still, k); });
  }
  if (n != n_max) throw std::logic_error("build_particles: particle count mismatch");

  std::vector<std::uint8_t> keep;
  check_overlaps<D>(p, prim, plan.names, l0, keep);

  p.pressure.fill_zero();
  p.pnd.fill_zero();
  p.pnd_k.fill_zero();
  p.pnd_km1.fill_zero();
  p.surface.fill_zero();
  if (std::find(keep.begin(), keep.end(), std::uint8_t{0}) != keep.end()) {
    exec::Buffer<std::uint8_t> k(exec::Backend::host);
    exec::assign_from_host(k, keep);
    p.compact(k.cview());
  }
  std::int64_t* id = p.id.data();
  for (std::size_t i = 0; i < p.size(); ++i) id[i] = static_cast<std::int64_t>(i);
  return p;
}

template <int D>
std::array<std::size_t, 3> count_by_kind(const ParticleSet<D>& p) {
  const std::vector<std::uint8_t> kinds = exec::to_host_vector(p.kind);
  std::array<std::size_t, 3> c{0, 0, 0};
  for (std::size_t i = 0; i < p.size() && i < kinds.size(); ++i)
    if (kinds[i] < 3) ++c[kinds[i]];
  return c;
}

template ParticleSet<2> build_particles<2>(const Geometry&, const SolverParams&);
template ParticleSet<3> build_particles<3>(const Geometry&, const SolverParams&);
template double count_particles<2>(const Geometry&, const SolverParams&);
template double count_particles<3>(const Geometry&, const SolverParams&);
template std::array<std::size_t, 3> count_by_kind<2>(const ParticleSet<2>&);
template std::array<std::size_t, 3> count_by_kind<3>(const ParticleSet<3>&);

}  // namespace mps
