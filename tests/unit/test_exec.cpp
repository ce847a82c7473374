// The execution layer on the host (and on CUDA where a device exists).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "mps/exec/algorithms.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/exec/rows.hpp"
#include "mps/exec/timers.hpp"

namespace mps::exec {
namespace {

TEST(Exec, ParallelForWritesEveryIndexAndIsTimedUnderItsLabel) {
  Timers::global().reset();
  Buffer<double> a(Backend::host, 10007);
  View<double> v = a.view();
  parallel_for(Backend::host, "test_fill", a.size(), [=](std::size_t i) { v[i] = 2.0 * i; });
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.data()[i], 2.0 * i);
  const auto e = Timers::global().entries();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].label, "test_fill");
  EXPECT_EQ(e[0].calls, 1u);
  EXPECT_EQ(e[0].items, 10007u);
}

TEST(Exec, ReductionsAreExactOnIntegersAndDeterministic) {
  const std::size_t n = 100000;
  const auto sum = reduce_sum<long long>(Backend::host, "t_sum", n,
                                         [](std::size_t i) { return static_cast<long long>(i); });
  EXPECT_EQ(sum, static_cast<long long>(n) * (n - 1) / 2);
  EXPECT_EQ(reduce_max<double>(Backend::host, "t_max", n,
                               [](std::size_t i) { return i == 777 ? 5.0 : -1.0 * i; }),
            5.0);
  EXPECT_EQ(reduce_min<std::size_t>(Backend::host, "t_min", n,
                                    [](std::size_t i) { return i == 4242 ? i : n; }),
            4242u);
  // A floating-point sum gives the same bits every time for a fixed thread count.
  auto f = [](std::size_t i) {
    return 1.0 / (1.0 + static_cast<double>(i));
  };
  const double s1 = reduce_sum<double>(Backend::host, "t_fsum", n, f);
  const double s2 = reduce_sum<double>(Backend::host, "t_fsum", n, f);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(reduce_sum<double>(Backend::host, "t_empty", 0, f), 0.0);
}

TEST(Exec, ExclusiveScanCounts) {
  for (std::size_t n : {0u, 1u, 5u, 70000u, 200001u}) {
    Buffer<Index> counts(Backend::host, n);
    Buffer<Offset> offsets(Backend::host, n + 1);
    std::mt19937 rng(1);
    for (std::size_t i = 0; i < n; ++i) counts.data()[i] = static_cast<Index>(rng() % 50);
    const Offset total =
        exclusive_scan_counts(Backend::host, "t_scan", counts.cview(), offsets.view());
    Offset run = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(offsets.data()[i], run);
      run += counts.data()[i];
    }
    EXPECT_EQ(offsets.data()[n], run);
    EXPECT_EQ(total, run);
  }
}

/// Row i of a made-up ragged structure: (i * 7) % 11 items, values i + k.
struct RaggedRows {
  std::size_t scale;
  template <class Emit>
  void operator()(std::size_t i, Emit& emit) const {
    const std::size_t m = (i * 7) % 11 * scale;
    for (std::size_t k = 0; k < m; ++k) emit(static_cast<Index>(i + k));
  }
};

TEST(Exec, BuildRowsMatchesASequentialBuildAndReusesItsScratch) {
  // One scratch for every build: it starts empty, must grow in the middle of
  // a pass (scale 3 after 1), and must give exact rows when it shrinks back.
  RowScratch scratch;
  Buffer<Index> counts(Backend::host), items(Backend::host);
  Buffer<Offset> offsets(Backend::host);
  const RowLabels labels{"t_rows", "t_rows_copy", "t_rows_count", "t_rows_scan", "t_rows_fill"};
  for (std::size_t n : {0u, 1u, 1000u, 70001u})
    for (std::size_t scale : {1u, 3u, 1u}) {
      const RaggedRows f{scale};
      const Offset total = build_rows(Backend::host, labels, n, f, scratch, counts, offsets, items);
      std::vector<Index> want;
      ASSERT_EQ(offsets.size(), n + 1);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(offsets.data()[i], static_cast<Offset>(want.size())) << "row " << i;
        std::size_t before = want.size();
        struct Push {
          std::vector<Index>* v;
          void operator()(Index x) { v->push_back(x); }
        } push{&want};
        f(i, push);
        ASSERT_EQ(counts.data()[i], static_cast<Index>(want.size() - before));
      }
      ASSERT_EQ(total, static_cast<Offset>(want.size()));
      ASSERT_EQ(offsets.data()[n], total);
      ASSERT_EQ(items.size(), want.size());
      EXPECT_TRUE(std::equal(want.begin(), want.end(), items.data())) << n << " " << scale;
    }
}

TEST(Exec, SortPairsIsStable) {
  const std::size_t n = 50000;
  Buffer<std::uint32_t> keys(Backend::host, n);
  Buffer<Index> values(Backend::host, n);
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < n; ++i) {
    keys.data()[i] = rng() % 1000;  // many equal keys
    values.data()[i] = static_cast<Index>(i);
  }
  std::vector<std::pair<std::uint32_t, Index>> expected(n);
  for (std::size_t i = 0; i < n; ++i) expected[i] = {keys.data()[i], values.data()[i]};
  std::stable_sort(expected.begin(), expected.end(),
                   [](auto& a, auto& b) { return a.first < b.first; });
  sort_pairs(Backend::host, "t_sort", keys.view(), values.view(), 10);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(keys.data()[i], expected[i].first);
    ASSERT_EQ(values.data()[i], expected[i].second);
  }
}

TEST(Exec, BufferResizePreserveAndDeepCopy) {
  Buffer<int> a(Backend::host, 3);
  for (int i = 0; i < 3; ++i) a.data()[i] = i + 1;
  a.resize_preserve(1000);
  EXPECT_EQ(a.data()[2], 3);
  Buffer<int> b(Backend::host);
  deep_copy(b, a);
  EXPECT_EQ(b.size(), 1000u);
  EXPECT_EQ(b.data()[1], 2);
  EXPECT_EQ(to_host_vector(b)[0], 1);
}

TEST(Exec, CudaReportsItsAbsenceClearly) {
  if (cuda_device_available()) GTEST_SKIP() << "a CUDA device exists; see the gpu tests";
  EXPECT_FALSE(cuda_device_description().empty());
  // A host-compiled translation unit refuses the CUDA backend with a message.
  EXPECT_THROW(parallel_for(Backend::cuda, "t_cuda", 1, [](std::size_t) {}), std::runtime_error);
}

}  // namespace
}  // namespace mps::exec
