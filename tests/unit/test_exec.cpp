// The execution layer on every backend the build has (tests/support/backends.hpp):
// the host always, CUDA where built (skipped without a device). The launches
// live in exec_launches.cpp, which nvcc compiles in the CUDA build; this file
// is compiled by g++ only, which CudaReportsItsAbsenceClearly relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "../support/backends.hpp"
#include "exec_launches.hpp"
#include "mps/exec/algorithms.hpp"
#include "mps/exec/buffer.hpp"
#include "mps/exec/parallel.hpp"
#include "mps/exec/rows.hpp"
#include "mps/exec/timers.hpp"

namespace mps::exec {
namespace {

using test::RaggedRows;

class Exec : public test::BackendTest {};

TEST_P(Exec, ParallelForWritesEveryIndexAndIsTimedUnderItsLabel) {
  const Backend b = backend();
  Timers::global().reset();
  Buffer<double> a(b, 10007);
  test::fill_twice_index(b, "test_fill", a);
  const std::vector<double> h = to_host_vector(a);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(h[i], 2.0 * i);
  const auto e = Timers::global().entries();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].label, "test_fill");
  EXPECT_EQ(e[0].calls, 1u);
  EXPECT_EQ(e[0].items, 10007u);
}

TEST_P(Exec, ReductionsAreExactOnIntegersAndDeterministic) {
  const Backend b = backend();
  const std::size_t n = 100000;
  const auto sum = test::sum_of_indices(b, n);
  EXPECT_EQ(sum, static_cast<long long>(n) * (n - 1) / 2);
  EXPECT_EQ(test::max_with_spike(b, n), 5.0);
  EXPECT_EQ(test::min_with_dip(b, n), 4242u);
  // A floating-point sum gives the same bits every time for a fixed thread
  // count (on CUDA: for the fixed grid of exec's reduction).
  const double s1 = test::harmonic_sum(b, "t_fsum", n);
  const double s2 = test::harmonic_sum(b, "t_fsum", n);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(test::harmonic_sum(b, "t_empty", 0), 0.0);
  if (b != Backend::host) {
    // Another summation order than the host's: any order of n positive terms
    // is within (n - 1) eps sum of the exact sum, so two orders differ by at
    // most 2 n eps sum (1e5 terms: 2.7e-10 of 12.1).
    const double h = test::harmonic_sum(Backend::host, "t_fsum", n);
    EXPECT_NEAR(s1, h, 2.0 * n * std::numeric_limits<double>::epsilon() * h);
  }
}

TEST_P(Exec, ExclusiveScanCounts) {
  const Backend b = backend();
  for (std::size_t n : {0u, 1u, 5u, 70000u, 200001u}) {
    Buffer<Index> host_counts(Backend::host, n);
    std::mt19937 rng(1);
    for (std::size_t i = 0; i < n; ++i) host_counts.data()[i] = static_cast<Index>(rng() % 50);
    Buffer<Index> counts(b);
    deep_copy(counts, host_counts);
    Buffer<Offset> offsets(b, n + 1);
    const Offset total = exclusive_scan_counts(b, "t_scan", counts.cview(), offsets.view());
    const std::vector<Offset> got = to_host_vector(offsets);
    Offset run = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(got[i], run);
      run += host_counts.data()[i];
    }
    EXPECT_EQ(got[n], run);
    EXPECT_EQ(total, run);
  }
}

TEST_P(Exec, BuildRowsMatchesASequentialBuildAndReusesItsScratch) {
  const Backend b = backend();
  // One scratch for every build: it starts empty, must grow in the middle of
  // a pass (scale 3 after 1), and must give exact rows when it shrinks back.
  // (CUDA builds by count -> scan -> fill and uses no scratch.)
  RowScratch scratch;
  Buffer<Index> counts(b), items(b);
  Buffer<Offset> offsets(b);
  const RowLabels labels{"t_rows", "t_rows_copy", "t_rows_count", "t_rows_scan", "t_rows_fill"};
  for (std::size_t n : {0u, 1u, 1000u, 70001u})
    for (std::size_t scale : {1u, 3u, 1u}) {
      const RaggedRows f{scale};
      const Offset total =
          test::build_ragged_rows(b, labels, n, scale, scratch, counts, offsets, items);
      const std::vector<Offset> got_offsets = to_host_vector(offsets);
      const std::vector<Index> got_counts = to_host_vector(counts);
      const std::vector<Index> got_items = to_host_vector(items);
      std::vector<Index> want;
      ASSERT_EQ(got_offsets.size(), n + 1);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(got_offsets[i], static_cast<Offset>(want.size())) << "row " << i;
        std::size_t before = want.size();
        struct Push {
          std::vector<Index>* v;
          void operator()(Index x) { v->push_back(x); }
        } push{&want};
        f(i, push);
        ASSERT_EQ(got_counts[i], static_cast<Index>(want.size() - before));
      }
      ASSERT_EQ(total, static_cast<Offset>(want.size()));
      ASSERT_EQ(got_offsets[n], total);
      ASSERT_EQ(got_items.size(), want.size());
      EXPECT_TRUE(std::equal(want.begin(), want.end(), got_items.begin())) << n << " " << scale;
    }
}

TEST_P(Exec, SortPairsIsStable) {
  const Backend b = backend();
  const std::size_t n = 50000;
  Buffer<std::uint32_t> host_keys(Backend::host, n);
  Buffer<Index> host_values(Backend::host, n);
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < n; ++i) {
    host_keys.data()[i] = rng() % 1000;  // many equal keys
    host_values.data()[i] = static_cast<Index>(i);
  }
  std::vector<std::pair<std::uint32_t, Index>> expected(n);
  for (std::size_t i = 0; i < n; ++i) expected[i] = {host_keys.data()[i], host_values.data()[i]};
  std::stable_sort(expected.begin(), expected.end(),
                   [](auto& x, auto& y) { return x.first < y.first; });
  Buffer<std::uint32_t> keys(b);
  Buffer<Index> values(b);
  deep_copy(keys, host_keys);
  deep_copy(values, host_values);
  sort_pairs(b, "t_sort", keys.view(), values.view(), 10);
  const std::vector<std::uint32_t> got_keys = to_host_vector(keys);
  const std::vector<Index> got_values = to_host_vector(values);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got_keys[i], expected[i].first);
    ASSERT_EQ(got_values[i], expected[i].second);
  }
}

TEST_P(Exec, BufferResizePreserveAndDeepCopy) {
  const Backend b = backend();
  Buffer<int> a(b);
  assign_from_host(a, std::vector<int>{1, 2, 3});
  ASSERT_EQ(a.size(), 3u);
  a.resize_preserve(1000);
  EXPECT_EQ(a.backend(), b);
  EXPECT_EQ(read_element(a, 2), 3);
  Buffer<int> c(b);
  deep_copy(c, a);
  EXPECT_EQ(c.size(), 1000u);
  EXPECT_EQ(read_element(c, 1), 2);
  EXPECT_EQ(to_host_vector(c)[0], 1);
  // and across spaces, into the host
  Buffer<int> h(Backend::host);
  deep_copy(h, c);
  EXPECT_EQ(h.size(), 1000u);
  EXPECT_EQ(h.data()[0], 1);
  EXPECT_EQ(h.data()[2], 3);
}

INSTANTIATE_TEST_SUITE_P(Backends, Exec, test::all_backends(), test::backend_name);

// Not per backend: it is about this g++-compiled translation unit.
TEST(ExecCuda, ReportsItsAbsenceClearly) {
  if (cuda_device_available()) GTEST_SKIP() << "a CUDA device exists; see the gpu tests";
  EXPECT_FALSE(cuda_device_description().empty());
  // A host-compiled translation unit refuses the CUDA backend with a message.
  EXPECT_THROW(parallel_for(Backend::cuda, "t_cuda", 1, [](std::size_t) {}), std::runtime_error);
}

}  // namespace
}  // namespace mps::exec
