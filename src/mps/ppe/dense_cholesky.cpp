#include "mps/ppe/dense_cholesky.hpp"

#include <cmath>

namespace mps::ppe {

bool DenseCholesky::factor(std::vector<double> a, std::size_t n) {
  n_ = 0;
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
    if (!(d > 0)) return false;
    const double ljj = std::sqrt(d);
    a[j * n + j] = ljj;
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = s / ljj;
    }
  }
  l_ = std::move(a);
  n_ = n;
  return true;
}

void DenseCholesky::solve(std::vector<double>& x) const {
  const std::size_t n = n_;
  for (std::size_t i = 0; i < n; ++i) {
    double s = x[i];
    for (std::size_t k = 0; k < i; ++k) s -= l_[i * n + k] * x[k];
    x[i] = s / l_[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {
    double s = x[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= l_[k * n + i] * x[k];
    x[i] = s / l_[i * n + i];
  }
}

}  // namespace mps::ppe
