// The non-uniform Cartesian grid: one 1D spacing array per direction (a tensor-product grid), as
// the study's solver uses. Pressure lives at cell centres, each velocity component on the faces
// normal to it (the staggered "MAC" arrangement of Harlow & Welch 1965). Every axis keeps one ghost
// cell at each end: for a periodic axis the ghost is the far cell; for a bounded axis it mirrors
// the first cell, so a ghost value 2·u_wall − u_0 puts u_wall exactly on the boundary face.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hoverlab::cfd {

// How the cells of one axis are spaced.
struct Stretching {
  enum class Type { kUniform, kTanh, kFocused };
  Type type = Type::kUniform;
  // kTanh: cells cluster at both ends, x(s) = ½(1 + tanh(β(2s − 1))/tanh β), s ∈ [0, 1].
  double beta = 0;
  // kFocused: a uniform band [fine_min_m, fine_max_m] of fine_cells cells, with geometric growth
  // (the ratio solved for) over the remaining cells on each side, shared in proportion to length.
  double fine_min_m = 0, fine_max_m = 0;
  int fine_cells = 0;
};

struct AxisSpec {
  double min_m = 0, max_m = 1;
  int cells = 1;
  bool periodic = false;
  Stretching stretching;
};

class Axis {
 public:
  Axis() = default;
  // Throws InputError (via the message WHAT) when the spec cannot be met; NAME prefixes messages.
  Axis(const AxisSpec& spec, const std::string& name);
  // An axis from explicit face positions (coarse multigrid levels, tests).
  Axis(std::vector<double> faces, bool periodic);

  int n() const { return n_; }
  bool periodic() const { return periodic_; }
  double length() const { return face_.back() - face_.front(); }
  // Face i ∈ [0, n]; cell i ∈ [-1, n] (ghosts included) for widths and centres.
  double face(int i) const { return face_[i]; }
  double width(int i) const { return width_[i + 1]; }
  double center(int i) const { return center_[i + 1]; }
  // Distance between the centres of cells i − 1 and i, i ∈ [0, n].
  double gap(int i) const { return gap_[i]; }
  // Weight of cell i in the linear interpolation of a cell quantity to face i, i ∈ [0, n]:
  // q_face = (1 − w) q_{i−1} + w q_i.
  double face_weight(int i) const { return face_weight_[i]; }
  double min_width() const;
  double max_growth_ratio() const;  // largest ratio of neighbouring widths
  // The faces around the cells within 1 % of the finest width, from the first such cell to the
  // last: the uniform band of a focused axis, the whole of a uniform one.
  std::pair<double, double> FineSpan() const;
  const std::vector<double>& faces() const { return face_; }

 private:
  void Finish();
  int n_ = 0;
  bool periodic_ = false;
  std::vector<double> face_, width_, center_, gap_, face_weight_;
};

struct Grid {
  Axis axis[3];
  int n(int d) const { return axis[d].n(); }
  long cells() const { return static_cast<long>(n(0)) * n(1) * n(2); }
  double min_width() const;
};

}  // namespace hoverlab::cfd
