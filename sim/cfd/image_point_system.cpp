#include "sim/cfd/image_point_system.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cassert>
#include <cmath>

namespace hoverlab::cfd {

ImagePointRow GhostRow(std::ptrdiff_t index, const std::ptrdiff_t nodes[8], const double weights[8], double wall_velocity) {
  ImagePointRow r;
  r.index = index;
  for (int m = 0; m < 8; ++m) r.nodes[m] = nodes[m], r.coef[m] = weights[m];
  r.rhs = 2 * wall_velocity;
  return r;
}

ImagePointRow FreshRow(std::ptrdiff_t index, const std::ptrdiff_t nodes[8], const double weights[8], double wall_velocity,
                       double lambda) {
  ImagePointRow r;
  r.index = index;
  for (int m = 0; m < 8; ++m) r.nodes[m] = nodes[m], r.coef[m] = -lambda * weights[m];
  r.rhs = (1 - lambda) * wall_velocity;
  return r;
}

ImagePointRow MeanRow(const ImagePointRow* rows, const double* weights, int count) {
  assert(count >= 1 && count <= kMaxTies);
  double total = 0;
  for (int t = 0; t < count; ++t) total += weights[t];
  ImagePointRow r;
  r.index = rows[0].index;
  for (int t = 0; t < count; ++t) {
    assert(rows[t].index == r.index);
    const double w = weights[t] / total;
    for (int m = 0; m < 8; ++m) r.nodes[8 * t + m] = rows[t].nodes[m], r.coef[8 * t + m] = w * rows[t].coef[m];
    r.rhs += w * rows[t].rhs;
  }
  return r;
}

ImagePointSystem::ImagePointSystem(std::vector<ImagePointRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const ImagePointRow& a, const ImagePointRow& b) { return a.index < b.index; });
  const std::size_t n = rows.size();
  index_.resize(n);
  for (std::size_t i = 0; i < n; ++i) index_[i] = rows[i].index;
  assert(std::adjacent_find(index_.begin(), index_.end()) == index_.end());
  diag_.assign(n, 1);
  rhs_.resize(n);
  coupled_begin_.assign(1, 0);
  known_begin_.assign(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const ImagePointRow& r = rows[i];
    rhs_[i] = r.rhs;
    for (int m = 0; m < ImagePointRow::kMaxNodes; ++m) {
      if (r.coef[m] == 0) continue;
      if (r.nodes[m] == r.index) {
        diag_[i] += r.coef[m];
        continue;
      }
      const auto it = std::lower_bound(index_.begin(), index_.end(), r.nodes[m]);
      if (it != index_.end() && *it == r.nodes[m]) {
        coupled_slot_.push_back(static_cast<int>(it - index_.begin()));
        coupled_coef_.push_back(r.coef[m]);
      } else {
        known_node_.push_back(r.nodes[m]);
        known_coef_.push_back(r.coef[m]);
      }
    }
    coupled_begin_.push_back(static_cast<int>(coupled_slot_.size()));
    known_begin_.push_back(static_cast<int>(known_node_.size()));
  }
}

ImagePointSolveSummary ImagePointSystem::Solve(double* v, const ImagePointSolveOptions& options) const {
  const std::size_t n = index_.size();
  ImagePointSolveSummary summary;
  // The known nodes do not change during the solve: fold them into the right side.
  std::vector<double> b(n), x(n);
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double s = rhs_[i];
    for (int q = known_begin_[i]; q < known_begin_[i + 1]; ++q) s -= known_coef_[q] * v[known_node_[q]];
    b[i] = s;
    x[i] = v[index_[i]];
    scale = std::max({scale, std::abs(s), std::abs(x[i])});
  }
  const double tolerance = options.relative_tolerance * scale;
  double largest_update = 0;
  do {
    if (summary.sweeps == options.max_sweeps) break;
    largest_update = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double s = b[i];
      for (int q = coupled_begin_[i]; q < coupled_begin_[i + 1]; ++q) s -= coupled_coef_[q] * x[coupled_slot_[q]];
      const double next = s / diag_[i];
      largest_update = std::max(largest_update, std::abs(next - x[i]));
      x[i] = next;
    }
    ++summary.sweeps;
  } while (largest_update > tolerance);
  if (largest_update > tolerance) {
    SolveDirect(b, &x);
    summary.direct = true;
  }
  for (std::size_t i = 0; i < n; ++i) v[index_[i]] = x[i];
  summary.residual = Residual(v);
  summary.converged = summary.residual <= std::max(tolerance, 1e-13 * scale) && std::isfinite(summary.residual);
  return summary;
}

void ImagePointSystem::SolveDirect(const std::vector<double>& b, std::vector<double>* x) const {
  const int n = static_cast<int>(index_.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(n + coupled_slot_.size());
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, diag_[i]);
    for (int q = coupled_begin_[i]; q < coupled_begin_[i + 1]; ++q) entries.emplace_back(i, coupled_slot_[q], coupled_coef_[q]);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
  // A singular system (a closed set of ghosts seeing only each other) leaves the sweeps' values,
  // and the summary's residual says so.
  if (lu.info() != Eigen::Success) return;
  const Eigen::VectorXd solution = lu.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), n));
  if (lu.info() == Eigen::Success) Eigen::VectorXd::Map(x->data(), n) = solution;
}

double ImagePointSystem::Residual(const double* v) const {
  double largest = 0;
  for (std::size_t i = 0; i < index_.size(); ++i) {
    double s = diag_[i] * v[index_[i]] - rhs_[i];
    for (int q = coupled_begin_[i]; q < coupled_begin_[i + 1]; ++q) s += coupled_coef_[q] * v[index_[coupled_slot_[q]]];
    for (int q = known_begin_[i]; q < known_begin_[i + 1]; ++q) s += known_coef_[q] * v[known_node_[q]];
    largest = std::max(largest, std::abs(s));
  }
  return largest;
}

double ImagePointSystem::JacobiSpectralRadius(int iterations) const {
  const std::size_t n = index_.size();
  std::vector<double> x(n, 1), y(n);
  double rate = 0;
  for (int k = 0; k < iterations; ++k) {
    double norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (int q = coupled_begin_[i]; q < coupled_begin_[i + 1]; ++q) s += std::abs(coupled_coef_[q]) * x[coupled_slot_[q]];
      y[i] = s / std::abs(diag_[i]);
      norm = std::max(norm, y[i]);
    }
    if (norm == 0) return 0;
    rate = norm;  // x has max-norm 1 from the second iteration on
    for (std::size_t i = 0; i < n; ++i) x[i] = y[i] / norm;
  }
  return rate;
}

long ImagePointSystem::WeakRows() const {
  long count = 0;
  for (std::size_t i = 0; i < index_.size(); ++i) {
    double off = 0;
    for (int q = coupled_begin_[i]; q < coupled_begin_[i + 1]; ++q) off += std::abs(coupled_coef_[q]);
    if (off > 0 && off >= std::abs(diag_[i])) ++count;
  }
  return count;
}

long ImagePointSystem::coupled_rows() const {
  long count = 0;
  for (std::size_t i = 0; i < index_.size(); ++i) count += coupled_begin_[i + 1] > coupled_begin_[i];
  return count;
}

}  // namespace hoverlab::cfd
