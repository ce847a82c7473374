// Kernel source: compiled by nvcc in the CUDA build. The kernels live in free
// functions (nvcc's extended lambdas may not sit in private members) and
// capture views by value.
#include "mps/ppe/multigrid.hpp"

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "mps/exec/algorithms.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/exec/timers.hpp"

namespace mps::ppe {

namespace mg_detail {

/// One level of a hierarchy whose matrices and cycle vectors are of type T.
template <class T>
struct Level {
  explicit Level(exec::Backend b)
      : op(b),
        inv_diag(b),
        coarse_coords(b),
        keys(b),
        sorted_rows(b),
        heads(b),
        head_scan(b),
        agg(b),
        member_ptr(b),
        slot_mask(b),
        slot_counts(b),
        slot_sums(b),
        slot_columns(b),
        rhs(b),
        solution(b),
        work1(b),
        work2(b),
        res(b),
        prolonged(b),
        extra_rhs(b),
        extra_x(b),
        inverse(b) {}

  BasicCsrView<T> a;     ///< this level's matrix: op on levels >= 1
  BasicCsrMatrix<T> op;  ///< Galerkin operator (levels >= 1)
  exec::View<const CellCoord> coords;
  int dims[3] = {1, 1, 1};
  exec::Buffer<T> inv_diag;

  // Aggregation into the next level (coarse_coords are the next level's coords).
  std::size_t coarse_rows = 0;
  int coarse_dims[3] = {1, 1, 1};
  exec::Buffer<CellCoord> coarse_coords;
  exec::Buffer<std::uint32_t> keys;
  exec::Buffer<Index> sorted_rows;  ///< rows sorted by aggregate: each aggregate's members
  exec::Buffer<Index> heads;        ///< 1 where an aggregate starts in sorted order
  exec::Buffer<Offset> head_scan;
  exec::Buffer<Index> agg;         ///< row -> aggregate (next level's row), -1: none
  exec::Buffer<Index> member_ptr;  ///< aggregate I's members: sorted_rows[member_ptr[I] .. [I+1])
  exec::Buffer<std::uint32_t>
      slot_mask;  ///< Galerkin: which of the 3^3 neighbour cells a row couples to
  exec::Buffer<Index> slot_counts;
  exec::Buffer<Real> slot_sums;      ///< Galerkin: the 3^3 slots' sums of each coarse row
  exec::Buffer<Index> slot_columns;  ///< Galerkin: the coarse column of each slot

  // Cycle arrays: this level's right-hand side and result (levels >= 1;
  // level 0 uses the caller's), and the work of its own cycle.
  exec::Buffer<T> rhs, solution, work1, work2, res;
  exec::Buffer<T> prolonged;           ///< P e, the coarse correction on this level's rows
  exec::Buffer<T> extra_rhs, extra_x;  ///< W-cycle: the further cycles' rhs and result

  // Coarsest level.
  bool coarsest = false;
  bool dense = false;
  DenseCholesky cholesky;
  std::vector<double> host_vector;
  bool use_inverse = false;  ///< CoarsestSolve::device_inverse
  exec::Buffer<T> inverse;   ///< A^-1 of the coarsest level, n x n, on the backend
};

}  // namespace mg_detail

template <class T>
struct MultigridPreconditioner::Hierarchy {
  explicit Hierarchy(exec::Backend b) : values(b), rhs(b), out(b) {}
  std::vector<std::unique_ptr<mg_detail::Level<T>>> levels;
  std::size_t used = 0;  ///< levels of the current hierarchy
  // Where T is not Real: level 0's values, and the cycle's right-hand side
  // and result, converted from and to the CG's.
  exec::Buffer<T> values, rhs, out;
};

namespace mg_detail {

constexpr int kSlots = 27;         // 3 x 3 x 3 neighbour cells
constexpr int kCenterSlot = 13;    // offset (0, 0, 0)
constexpr int kCoarseSweeps = 10;  // Jacobi sweeps on a coarsest level too large for Cholesky

template <class T>
MPS_HD inline T row_times(const BasicCsrView<T>& m, std::size_t i, const T* x) {
  return csr_row_sum(m, i, [x](Index j) { return x[j]; });
}

template <class T>
Offset nonzeros(const BasicCsrView<T>& a) {
  if (a.rows == 0) return 0;
  Offset nnz = 0;
  exec::copy_bytes(&nnz, a.row_ptr.data() + a.rows, sizeof(Offset));
  return nnz;
}

template <class T>
void inverse_diagonal(exec::Backend b, const BasicCsrView<T>& a, exec::View<T> inv_diag) {
  const BasicCsrView<T> m = a;
  exec::parallel_for(
      b, "mg_setup_diagonal", m.rows, MPS_LAMBDA(std::size_t i) {
        T d = 0;
        for (Offset k = m.row_ptr[i]; k < m.row_ptr[i + 1]; ++k)
          if (static_cast<std::size_t>(m.col[k]) == i) d += m.val[k];
        inv_diag[i] = d != T(0) ? T(1) / d : T(0);
      });
}

/// out = in, converted (level 0's values and the cycle's vectors where the
/// hierarchy's type is not the CG's).
template <class From, class To>
void convert(exec::Backend b, const char* label, exec::View<const From> in, exec::View<To> out) {
  exec::parallel_for(
      b, label, in.size(), MPS_LAMBDA(std::size_t i) { out[i] = static_cast<To>(in[i]); });
}

struct CoarseGrid {
  int dims[3];
  int shift;
  MPS_HD std::uint32_t key(const CellCoord& c) const {
    const std::uint32_t x = static_cast<std::uint32_t>(c.c[0] >> shift);
    const std::uint32_t y = static_cast<std::uint32_t>(c.c[1] >> shift);
    const std::uint32_t z = static_cast<std::uint32_t>(c.c[2] >> shift);
    return x + static_cast<std::uint32_t>(dims[0]) * (y + static_cast<std::uint32_t>(dims[1]) * z);
  }
};

int bit_width(std::uint32_t v) {
  int bits = 0;
  while (v != 0) {
    ++bits;
    v >>= 1;
  }
  return bits > 0 ? bits : 1;
}

/// Groups the rows of level L by coarse cell (coords >> shift). Returns the
/// number of aggregates, or -1 if the coarse grid has too many cells for
/// 32-bit keys.
template <class T>
long long aggregate(exec::Backend b, Level<T>& L, int shift) {
  const std::size_t n = L.a.rows;
  CoarseGrid g{{1, 1, 1}, shift};
  double cells = 1;
  for (int d = 0; d < 3; ++d) {
    g.dims[d] = ((L.dims[d] - 1) >> shift) + 1;
    L.coarse_dims[d] = g.dims[d];
    cells *= g.dims[d];
  }
  if (cells >= 4294967295.0) return -1;
  const std::uint32_t none = static_cast<std::uint32_t>(cells);  // sorts after every cell
  L.keys.resize(n);
  L.sorted_rows.resize(n);
  L.heads.resize(n);
  L.head_scan.resize(n + 1);
  L.agg.resize(n);
  const exec::View<std::uint32_t> keys = L.keys.view();
  const exec::View<Index> rows = L.sorted_rows.view();
  const exec::View<const CellCoord> coords = L.coords;
  const BasicCsrView<T> m = L.a;
  exec::parallel_for(
      b, "mg_setup_keys", n, MPS_LAMBDA(std::size_t i) {
        const bool coupled = m.row_ptr[i + 1] - m.row_ptr[i] > 1;
        keys[i] = coupled ? g.key(coords[i]) : none;
        rows[i] = static_cast<Index>(i);
      });
  exec::sort_pairs(b, "mg_setup_sort", keys, rows, bit_width(none));
  const exec::View<Index> heads = L.heads.view();
  exec::parallel_for(
      b, "mg_setup_heads", n, MPS_LAMBDA(std::size_t k) {
        heads[k] = keys[k] != none && (k == 0 || keys[k - 1] != keys[k]) ? 1 : 0;
      });
  const Offset nc =
      exec::exclusive_scan_counts(b, "mg_setup_scan", L.heads.cview(), L.head_scan.view());
  L.coarse_rows = static_cast<std::size_t>(nc);
  L.member_ptr.resize(L.coarse_rows + 1);
  L.coarse_coords.resize(L.coarse_rows);
  const exec::View<const Offset> scan = L.head_scan.cview();
  const exec::View<Index> agg = L.agg.view();
  const exec::View<Index> member_ptr = L.member_ptr.view();
  exec::parallel_for(
      b, "mg_setup_members", n, MPS_LAMBDA(std::size_t k) {
        const bool member = keys[k] != none;
        // Each row is in exactly one sorted slot: this scatter writes every
        // agg entry once.
        agg[static_cast<std::size_t>(rows[k])] = member ? static_cast<Index>(scan[k + 1] - 1) : -1;
        if (member && heads[k])
          member_ptr[static_cast<std::size_t>(scan[k])] = static_cast<Index>(k);
        const bool last = member && (k + 1 == n || keys[k + 1] == none);
        if (last) member_ptr[static_cast<std::size_t>(scan[k + 1])] = static_cast<Index>(k + 1);
      });
  const exec::View<CellCoord> cc = L.coarse_coords.view();
  const exec::View<const Index> mp = L.member_ptr.cview();
  exec::parallel_for(
      b, "mg_setup_coarse_cells", L.coarse_rows, MPS_LAMBDA(std::size_t c) {
        const CellCoord f = coords[static_cast<std::size_t>(rows[static_cast<std::size_t>(mp[c])])];
        cc[c] = CellCoord{{f.c[0] >> shift, f.c[1] >> shift, f.c[2] >> shift}};
      });
  return nc;
}

/// Slot of coarse row J seen from coarse row I (0..26), or -1 if J is not
/// in one of the 3^3 cells around I.
MPS_HD inline int slot_of(const CellCoord& ci, const CellCoord& cj) {
  int s = 0, scale = 1;
  for (int d = 0; d < 3; ++d) {
    const int delta = cj.c[d] - ci.c[d];
    if (delta < -1 || delta > 1) return -1;
    s += (delta + 1) * scale;
    scale *= 3;
  }
  return s;
}

/// Calls f(k, J) for each entry k of the fine rows of aggregate c whose
/// column belongs to an aggregate J (rows in no aggregate are skipped): the
/// couplings that the Galerkin count and fill both visit, in one order.
template <class T, class F>
MPS_HD inline void for_each_coarse_coupling(const BasicCsrView<T>& m, exec::View<const Index> agg,
                                            exec::View<const Index> rows,
                                            exec::View<const Index> member_ptr, std::size_t c,
                                            F& f) {
  for (Index q = member_ptr[c]; q < member_ptr[c + 1]; ++q) {
    const std::size_t i = static_cast<std::size_t>(rows[static_cast<std::size_t>(q)]);
    for (Offset k = m.row_ptr[i]; k < m.row_ptr[i + 1]; ++k) {
      const Index J = agg[static_cast<std::size_t>(m.col[k])];
      if (J >= 0) f(k, J);
    }
  }
}

/// A_c = P^T A P into `out` (the next level's operator), coarse row by
/// coarse row: the members' entries are summed in a fixed order into the
/// 3^3 slots of the neighbouring coarse cells, in one walk of the fine rows
/// (the sums kept per slot until the scan has placed each coarse row), then
/// compacted. Returns false if an entry couples cells more than one apart
/// (the coords break the contract).
template <class T>
bool galerkin(exec::Backend b, Level<T>& L, BasicCsrMatrix<T>& out) {
  const std::size_t nc = L.coarse_rows;
  L.slot_mask.resize(nc);
  L.slot_counts.resize(nc);
  L.slot_sums.resize(nc * kSlots);
  L.slot_columns.resize(nc * kSlots);
  const BasicCsrView<T> m = L.a;
  const exec::View<const Index> agg = L.agg.cview();
  const exec::View<const Index> rows = L.sorted_rows.cview();
  const exec::View<const Index> mp = L.member_ptr.cview();
  const exec::View<const CellCoord> cc = L.coarse_coords.cview();
  const exec::View<std::uint32_t> mask = L.slot_mask.view();
  const exec::View<Index> counts = L.slot_counts.view();
  const exec::View<Real> sums = L.slot_sums.view();
  const exec::View<Index> columns = L.slot_columns.view();
  const long long far = exec::reduce_sum<long long>(
      b, "mg_setup_galerkin_sum", nc, MPS_LAMBDA(std::size_t c) {
        // Summed in Real (double by default) whatever T is.
        Real sum[kSlots];
        Index which[kSlots];
        for (int s = 0; s < kSlots; ++s) {
          sum[s] = 0;
          which[s] = -1;
        }
        std::uint32_t bits = 0;
        long long bad = 0;
        const CellCoord ci = cc[c];
        auto add = [&](Offset k, Index J) {
          const int s = slot_of(ci, cc[static_cast<std::size_t>(J)]);
          if (s < 0) {
            ++bad;
            return;
          }
          sum[s] += m.val[k];
          which[s] = J;
          bits |= 1u << s;
        };
        for_each_coarse_coupling(m, agg, rows, mp, c, add);
        Index count = 0;
        for (int s = 0; s < kSlots; ++s) {
          count += (bits >> s) & 1u;
          sums[c * kSlots + static_cast<std::size_t>(s)] = sum[s];
          columns[c * kSlots + static_cast<std::size_t>(s)] = which[s];
        }
        mask[c] = bits;
        counts[c] = count;
        return bad;
      });
  if (far != 0) return false;
  out.rows = nc;
  out.row_ptr.resize(nc + 1);
  const Offset nnz = exec::exclusive_scan_counts(b, "mg_setup_galerkin_scan", L.slot_counts.cview(),
                                                 out.row_ptr.view());
  out.col.resize(static_cast<std::size_t>(nnz));
  out.val.resize(static_cast<std::size_t>(nnz));
  const exec::View<const Offset> row_ptr = out.row_ptr.cview();
  const exec::View<Index> col = out.col.view();
  const exec::View<T> val = out.val.view();
  exec::parallel_for(
      b, "mg_setup_galerkin_fill", nc, MPS_LAMBDA(std::size_t c) {
        const std::size_t base = c * kSlots;
        // Diagonal first (as in the fine matrix), then the neighbours in slot order.
        Offset k = row_ptr[c];
        col[k] = static_cast<Index>(c);
        val[k] = static_cast<T>(sums[base + kCenterSlot]);
        ++k;
        const std::uint32_t bits = mask[c];
        for (int s = 0; s < kSlots; ++s) {
          if (s == kCenterSlot || ((bits >> s) & 1u) == 0) continue;
          col[k] = columns[base + static_cast<std::size_t>(s)];
          val[k] = static_cast<T>(sums[base + static_cast<std::size_t>(s)]);
          ++k;
        }
      });
  return true;
}

template <class T>
void factor_coarsest(Level<T>& L, std::size_t dense_limit, bool use_inverse) {
  L.coarsest = true;
  L.dense = false;
  L.use_inverse = false;
  const std::size_t n = L.a.rows;
  if (n == 0 || n > dense_limit) return;
  exec::ScopedTimer timer(exec::Backend::host, "mg_setup_cholesky", n);
  std::vector<Offset> row_ptr(n + 1);
  exec::copy_bytes(row_ptr.data(), L.a.row_ptr.data(), (n + 1) * sizeof(Offset));
  const std::size_t nnz = static_cast<std::size_t>(row_ptr[n]);
  std::vector<Index> col(nnz);
  std::vector<T> val(nnz);
  exec::copy_bytes(col.data(), L.a.col.data(), nnz * sizeof(Index));
  exec::copy_bytes(val.data(), L.a.val.data(), nnz * sizeof(T));
  std::vector<double> dense(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (Offset k = row_ptr[i]; k < row_ptr[i + 1]; ++k)
      dense[i * n + static_cast<std::size_t>(col[static_cast<std::size_t>(k)])] +=
          static_cast<double>(val[static_cast<std::size_t>(k)]);
  L.dense = L.cholesky.factor(std::move(dense), n);
  L.host_vector.resize(n);
  if (L.dense && use_inverse) {
    const std::vector<double> inv = L.cholesky.inverse();
    std::vector<T> values(inv.size());
    for (std::size_t k = 0; k < inv.size(); ++k) values[k] = static_cast<T>(inv[k]);
    exec::assign_from_host(L.inverse, values);  // one copy per setup, not per visit
    L.use_inverse = true;
  }
}

/// out = A^-1 rhs with the coarsest level's inverse (n x n, symmetric):
/// thread i sums column i, so a warp reads consecutive entries.
template <class T>
void apply_inverse(exec::Backend b, std::size_t n, exec::View<const T> inverse,
                   exec::View<const T> rhs, exec::View<T> out) {
  exec::parallel_for(
      b, "pcg_mg_coarsest", n, MPS_LAMBDA(std::size_t i) {
        T s = 0;
        for (std::size_t j = 0; j < n; ++j) s += inverse[j * n + i] * rhs[j];
        out[i] = s;
      });
}

/// x = w D^-1 b, then res = b - A x (the first sweep from zero). Two
/// passes: the row sums gather x, one array, instead of forming each x_j
/// from two (the same values, so the same result), which made the fused
/// pass slower than the stream it saves.
template <class T>
void smooth_from_zero(exec::Backend b, const BasicCsrView<T>& a, exec::View<const T> inv_diag, T w,
                      exec::View<const T> rhs, exec::View<T> x, exec::View<T> res) {
  const BasicCsrView<T> m = a;
  exec::parallel_for(
      b, "pcg_mg_scale", m.rows, MPS_LAMBDA(std::size_t i) { x[i] = w * inv_diag[i] * rhs[i]; });
  exec::parallel_for(
      b, "pcg_mg_smooth_residual", m.rows,
      MPS_LAMBDA(std::size_t i) { res[i] = rhs[i] - row_times(m, i, x.data()); });
}

/// y = x + w D^-1 (b - A x).
template <class T>
void jacobi_sweep(exec::Backend b, const BasicCsrView<T>& a, exec::View<const T> inv_diag, T w,
                  exec::View<const T> rhs, exec::View<const T> x, exec::View<T> y) {
  const BasicCsrView<T> m = a;
  exec::parallel_for(
      b, "pcg_mg_smooth", m.rows, MPS_LAMBDA(std::size_t i) {
        y[i] = x[i] + w * inv_diag[i] * (rhs[i] - row_times(m, i, x.data()));
      });
}

/// res = b - A x.
template <class T>
void residual(exec::Backend b, const BasicCsrView<T>& a, exec::View<const T> rhs,
              exec::View<const T> x, exec::View<T> res) {
  const BasicCsrView<T> m = a;
  exec::parallel_for(
      b, "pcg_mg_residual", m.rows,
      MPS_LAMBDA(std::size_t i) { res[i] = rhs[i] - row_times(m, i, x.data()); });
}

/// y += x.
template <class T>
void add(exec::Backend b, exec::View<const T> x, exec::View<T> y) {
  exec::parallel_for(
      b, "pcg_mg_add", x.size(), MPS_LAMBDA(std::size_t i) { y[i] += x[i]; });
}

/// b_c[I] = sum of res over the members of aggregate I (P^T res), in member order.
template <class T>
void restrict_residual(exec::Backend b, const Level<T>& L, exec::View<const T> res,
                       exec::View<T> coarse_rhs) {
  const exec::View<const Index> rows = L.sorted_rows.cview();
  const exec::View<const Index> mp = L.member_ptr.cview();
  exec::parallel_for(
      b, "pcg_mg_restrict", L.coarse_rows, MPS_LAMBDA(std::size_t c) {
        T s = 0;
        for (Index q = mp[c]; q < mp[c + 1]; ++q)
          s += res[static_cast<std::size_t>(rows[static_cast<std::size_t>(q)])];
        coarse_rhs[c] = s;
      });
}

/// pe = P e: each row's aggregate's coarse value (0 for rows in none).
template <class T>
void prolong(exec::Backend b, exec::View<const Index> agg, exec::View<const T> coarse_x,
             exec::View<T> pe) {
  exec::parallel_for(
      b, "pcg_mg_prolong", pe.size(), MPS_LAMBDA(std::size_t i) {
        const Index I = agg[i];
        pe[i] = I >= 0 ? coarse_x[static_cast<std::size_t>(I)] : T(0);
      });
}

/// The coarse correction x' = x + alpha P e and the first post-sweep of
/// Jacobi on x', fused: A x' = (b - res) + alpha A P e, so
///   y = x' + w D^-1 (res - alpha A P e),
/// with P e from prolong (the row sums gather one array, not two in a chain).
template <class T>
void correct_and_smooth(exec::Backend b, const BasicCsrView<T>& a, exec::View<const T> inv_diag,
                        T w, T alpha, exec::View<const T> pe, exec::View<const T> x,
                        exec::View<const T> res, exec::View<T> y) {
  const BasicCsrView<T> m = a;
  exec::parallel_for(
      b, "pcg_mg_correct_smooth", m.rows, MPS_LAMBDA(std::size_t i) {
        const T ape = row_times(m, i, pe.data());
        const T corrected = x[i] + alpha * pe[i];
        y[i] = corrected + w * inv_diag[i] * (res[i] - alpha * ape);
      });
}

/// Builds H's levels over a (level 0, already of type T). Returns false if
/// a coupling breaks the aggregation contract.
template <class T>
bool setup_levels(exec::Backend b, const MultigridOptions& o,
                  MultigridPreconditioner::Hierarchy<T>& h, const BasicCsrView<T>& a,
                  exec::View<const CellCoord> coords, const int dims[3],
                  std::vector<MultigridLevelInfo>& info) {
  h.used = 0;
  BasicCsrView<T> current = a;
  exec::View<const CellCoord> current_coords = coords;
  int current_dims[3] = {dims[0], dims[1], dims[2]};
  for (int l = 0;; ++l) {
    if (h.levels.size() <= static_cast<std::size_t>(l))
      h.levels.push_back(std::make_unique<Level<T>>(b));
    Level<T>& L = *h.levels[static_cast<std::size_t>(l)];
    L.a = current;
    L.coords = current_coords;
    for (int d = 0; d < 3; ++d) L.dims[d] = current_dims[d];
    L.coarsest = false;
    L.inv_diag.resize(L.a.rows);
    inverse_diagonal(b, L.a, L.inv_diag.view());
    info.push_back({L.a.rows, nonzeros(L.a)});
    h.used = static_cast<std::size_t>(l) + 1;
    const bool last = L.a.rows <= o.coarsest_rows || l + 1 >= o.max_levels;
    long long nc = -1;
    // Level 0 aggregates are the cells themselves; every further level
    // merges 2^d of them.
    if (!last) nc = aggregate(b, L, l == 0 ? 0 : 1);
    // Stop where coarsening stalls (no coupled rows, or too little reduction).
    if (last || nc <= 0 || static_cast<double>(nc) > 0.9 * static_cast<double>(L.a.rows)) {
      const bool inverse =
          o.coarsest_solve == CoarsestSolve::device_inverse ||
          (o.coarsest_solve == CoarsestSolve::automatic && b == exec::Backend::cuda);
      factor_coarsest(L, o.dense_limit, inverse);
      break;
    }
    if (h.levels.size() <= static_cast<std::size_t>(l) + 1)
      h.levels.push_back(std::make_unique<Level<T>>(b));
    Level<T>& C = *h.levels[static_cast<std::size_t>(l) + 1];
    if (!galerkin(b, L, C.op)) {
      h.used = 0;
      return false;
    }
    L.rhs.resize(L.a.rows);
    L.solution.resize(L.a.rows);
    L.work1.resize(L.a.rows);
    L.work2.resize(L.a.rows);
    L.res.resize(L.a.rows);
    L.prolonged.resize(L.a.rows);
    current = C.op.view();
    current_coords = L.coarse_coords.cview();
    for (int d = 0; d < 3; ++d) current_dims[d] = L.coarse_dims[d];
  }
  Level<T>& last = *h.levels[h.used - 1];
  last.rhs.resize(last.a.rows);
  last.solution.resize(last.a.rows);
  last.work1.resize(last.a.rows);
  last.work2.resize(last.a.rows);
  return true;
}

/// out = (cycle of level l) rhs.
template <class T>
void cycle(exec::Backend b, const MultigridOptions& o, MultigridPreconditioner::Hierarchy<T>& h,
           std::size_t l, exec::View<const T> rhs, exec::View<T> out) {
  Level<T>& L = *h.levels[l];
  const T w = static_cast<T>(o.jacobi_weight);
  const exec::View<const T> dinv = L.inv_diag.cview();
  const std::size_t n = L.a.rows;
  if (L.coarsest) {
    if (L.dense && L.use_inverse) {
      apply_inverse(b, n, L.inverse.cview(), rhs, out);
      return;
    }
    if (L.dense) {
      exec::ScopedTimer timer(b, "pcg_mg_coarsest", n);
      std::vector<double>& v = L.host_vector;
      if constexpr (sizeof(T) == sizeof(double)) {
        exec::copy_bytes(v.data(), rhs.data(), n * sizeof(double));
        L.cholesky.solve(v);
        exec::copy_bytes(out.data(), v.data(), n * sizeof(double));
      } else {
        std::vector<T> t(n);
        exec::copy_bytes(t.data(), rhs.data(), n * sizeof(T));
        for (std::size_t i = 0; i < n; ++i) v[i] = t[i];
        L.cholesky.solve(v);
        for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<T>(v[i]);
        exec::copy_bytes(out.data(), t.data(), n * sizeof(T));
      }
      return;
    }
    // Too large for a dense factor: a fixed number of Jacobi sweeps from
    // zero, a symmetric positive polynomial in D^-1 A.
    exec::View<T> x = L.work1.view(), y = L.work2.view();
    smooth_from_zero(b, L.a, dinv, w, rhs, x, y);  // y: residual, unused
    for (int s = 1; s < kCoarseSweeps; ++s) {
      jacobi_sweep<T>(b, L.a, dinv, w, rhs, x, s + 1 == kCoarseSweeps ? out : y);
      std::swap(x, y);
    }
    return;
  }
  Level<T>& C = *h.levels[l + 1];
  const int sweeps = o.sweeps < 1 ? 1 : o.sweeps;
  exec::View<T> x = L.work1.view(), y = L.work2.view();
  const exec::View<T> res = L.res.view();
  smooth_from_zero(b, L.a, dinv, w, rhs, x, res);
  if (sweeps > 1) {
    for (int s = 1; s < sweeps; ++s) {
      jacobi_sweep<T>(b, L.a, dinv, w, rhs, x, y);
      std::swap(x, y);
    }
    residual<T>(b, L.a, rhs, x, res);
  }
  restrict_residual<T>(b, L, res, C.rhs.view());
  // The coarse cycle's result goes to a buffer that cycle does not work in.
  const exec::View<T> coarse_x = C.solution.view();
  cycle<T>(b, o, h, l + 1, C.rhs.cview(), coarse_x);
  if (o.coarse_cycles > 1 && !C.coarsest) {
    // W-cycle: further coarse cycles on the coarse residual (a polynomial
    // in the coarse cycle, symmetric like it).
    C.extra_rhs.resize(C.a.rows);
    C.extra_x.resize(C.a.rows);
    for (int k = 1; k < o.coarse_cycles; ++k) {
      residual<T>(b, C.a, C.rhs.cview(), coarse_x, C.extra_rhs.view());
      cycle<T>(b, o, h, l + 1, C.extra_rhs.cview(), C.extra_x.view());
      add<T>(b, C.extra_x.cview(), coarse_x);
    }
  }
  const T alpha = static_cast<T>(o.coarse_scaling);
  const exec::View<T> pe = L.prolonged.view();
  prolong<T>(b, L.agg.cview(), coarse_x, pe);
  if (sweeps == 1) {
    correct_and_smooth<T>(b, L.a, dinv, w, alpha, pe, x, res, out);
    return;
  }
  correct_and_smooth<T>(b, L.a, dinv, w, alpha, pe, x, res, y);
  std::swap(x, y);
  for (int s = 1; s < sweeps; ++s) {
    jacobi_sweep<T>(b, L.a, dinv, w, rhs, x, s + 1 == sweeps ? out : y);
    std::swap(x, y);
  }
}

/// Sets up h for the CG's matrix a: level 0 is a itself where T is Real,
/// and a copy of its values in T otherwise (the CG's rows and columns).
template <class T>
bool setup_for(exec::Backend b, const MultigridOptions& o,
               std::unique_ptr<MultigridPreconditioner::Hierarchy<T>>& h, const CsrView& a,
               exec::View<const CellCoord> coords, const int dims[3],
               std::vector<MultigridLevelInfo>& info) {
  if (!h) h = std::make_unique<MultigridPreconditioner::Hierarchy<T>>(b);
  if constexpr (std::is_same_v<T, Real>) {
    return setup_levels<T>(b, o, *h, a, coords, dims, info);
  } else {
    const std::size_t nnz = static_cast<std::size_t>(nonzeros(a));
    h->values.resize(nnz);
    convert<Real, T>(b, "mg_setup_values", exec::View<const Real>{a.val.data(), nnz},
                     h->values.view());
    h->rhs.resize(a.rows);
    h->out.resize(a.rows);
    const BasicCsrView<T> a0{a.row_ptr, a.col, h->values.cview(), a.rows};
    return setup_levels<T>(b, o, *h, a0, coords, dims, info);
  }
}

template <class T>
void apply_for(exec::Backend b, const MultigridOptions& o, MultigridPreconditioner::Hierarchy<T>& h,
               exec::View<const Real> r, exec::View<Real> z) {
  if constexpr (std::is_same_v<T, Real>) {
    cycle<T>(b, o, h, 0, r, z);
  } else {
    convert<Real, T>(b, "pcg_mg_convert", r, h.rhs.view());
    cycle<T>(b, o, h, 0, h.rhs.cview(), h.out.view());
    convert<T, Real>(b, "pcg_mg_convert", h.out.cview(), z);
  }
}

/// Level l's matrix, where the hierarchy's type is Real.
template <class T>
CsrView real_matrix(const MultigridPreconditioner::Hierarchy<T>* h, std::size_t l) {
  if constexpr (std::is_same_v<T, Real>) {
    if (h != nullptr) return h->levels.at(l)->a;
  }
  throw std::logic_error("MultigridPreconditioner::matrix: no hierarchy of the CG's precision");
}

}  // namespace mg_detail

MultigridPreconditioner::MultigridPreconditioner(exec::Backend b, MultigridOptions o)
    : backend_(b), options_(o) {}

MultigridPreconditioner::~MultigridPreconditioner() = default;

bool MultigridPreconditioner::setup(const CsrView& a, exec::View<const CellCoord> coords,
                                    const int dims[3]) {
  ready_ = false;
  info_.clear();
  const bool ok =
      options_.precision == CyclePrecision::single_precision
          ? mg_detail::setup_for<float>(backend_, options_, single_, a, coords, dims, info_)
          : mg_detail::setup_for<double>(backend_, options_, double_, a, coords, dims, info_);
  if (!ok) info_.clear();
  ready_ = ok;
  return ok;
}

CsrView MultigridPreconditioner::matrix(std::size_t l) const {
  return options_.precision == CyclePrecision::single_precision
             ? mg_detail::real_matrix(single_.get(), l)
             : mg_detail::real_matrix(double_.get(), l);
}

exec::View<const Index> MultigridPreconditioner::aggregates(std::size_t l) const {
  if (options_.precision == CyclePrecision::single_precision)
    return single_->levels.at(l)->agg.cview();
  return double_->levels.at(l)->agg.cview();
}

void MultigridPreconditioner::apply(exec::View<const Real> r, exec::View<Real> z) {
  if (options_.precision == CyclePrecision::single_precision)
    mg_detail::apply_for<float>(backend_, options_, *single_, r, z);
  else
    mg_detail::apply_for<double>(backend_, options_, *double_, r, z);
}

}  // namespace mps::ppe
