// Whether the moth stays on the grid's finest cells over a run. The cases refine a band around the
// moth's start (data/cases: x ±50 mm, y ±52 mm, z ±35 mm at 64³) and coarsen geometrically outside
// it; a free moth that drifts out of the band is resolved on coarser cells from then on (the
// Case 1 moth at 64³ left it backwards at wingbeat ≈ 5), so its later wingbeats are a different
// discretisation. The run says when, along which axis and by how much.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/cfd/grid.h"
#include "sim/model/mesh.h"

namespace hoverlab {

class FineBandWatch {
 public:
  explicit FineBandWatch(const cfd::Grid& grid) {
    for (int d = 0; d < 3; ++d) {
      const auto [lo, hi] = grid.axis[d].FineSpan();
      lo_[d] = lo;
      hi_[d] = hi;
    }
  }
  // After each step, with the moth's surfaces as placed (every vertex of every part, lab frame).
  void Add(long step, const std::vector<TriangleMesh>& surfaces) {
    for (const TriangleMesh& mesh : surfaces)
      for (const Eigen::Vector3d& v : mesh.vertices)
        for (int d = 0; d < 3; ++d) {
          const double out = std::max(lo_[d] - v[d], v[d] - hi_[d]);
          if (out <= 0) continue;
          if (first_step_ < 0) first_step_ = step, first_axis_ = d;
          largest_m_ = std::max(largest_m_, out);
        }
  }
  bool left() const { return first_step_ >= 0; }
  long first_step() const { return first_step_; }  // −1: never
  double largest_excursion_m() const { return largest_m_; }
  // One sentence for the progress output, once the moth has left; "" while it has not.
  std::string Explain() const {
    if (!left()) return "";
    char text[320];
    std::snprintf(text, sizeof text,
                  "the moth left the fine band along %c at step %ld (band %.1f .. %.1f mm): from there on it is "
                  "resolved on coarser cells, a different discretisation",
                  "xyz"[first_axis_], first_step_, 1e3 * lo_[first_axis_], 1e3 * hi_[first_axis_]);
    return text;
  }

 private:
  double lo_[3] = {}, hi_[3] = {};
  long first_step_ = -1;
  int first_axis_ = 0;
  double largest_m_ = 0;
};

}  // namespace hoverlab
