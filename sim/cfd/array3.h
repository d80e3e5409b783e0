// A 3D array with one ghost layer on every side: element (i, j, k) for i ∈ [-1, nx], j ∈ [-1, ny],
// k ∈ [-1, nz]; x varies fastest. A staggered velocity component stores its faces as the
// "interior" (nx + 1 faces along its own direction). Fields are doubles (Array3); the multigrid
// preconditioner keeps its levels in floats (Array3f), which halves their memory traffic.
#pragma once

#include <cstddef>
#include <vector>

namespace hoverlab::cfd {

// Loops over fewer points than this run on one thread: a fork and a barrier cost more than they
// save, and far more when the cores are shared.
inline constexpr long kParallelCells = 32768;

template <typename T>
class BasicArray3 {
 public:
  BasicArray3() = default;
  BasicArray3(int nx, int ny, int nz, T value = 0)
      : n_{nx, ny, nz},
        stride_{1, static_cast<std::ptrdiff_t>(nx + 2), static_cast<std::ptrdiff_t>(nx + 2) * (ny + 2)},
        data_(static_cast<std::size_t>(nx + 2) * (ny + 2) * (nz + 2), value) {}

  int n(int d) const { return n_[d]; }
  // Distance in memory between neighbours along direction d.
  std::ptrdiff_t stride(int d) const { return stride_[d]; }
  std::ptrdiff_t index(int i, int j, int k) const { return (i + 1) + stride_[1] * (j + 1) + stride_[2] * (k + 1); }
  T& operator()(int i, int j, int k) { return data_[index(i, j, k)]; }
  T operator()(int i, int j, int k) const { return data_[index(i, j, k)]; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }
  void Fill(T value) { data_.assign(data_.size(), value); }

 private:
  int n_[3] = {0, 0, 0};
  std::ptrdiff_t stride_[3] = {0, 0, 0};
  std::vector<T> data_;
};

using Array3 = BasicArray3<double>;
using Array3f = BasicArray3<float>;

}  // namespace hoverlab::cfd
