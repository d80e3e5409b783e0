// The CFL number Σ_d |u_d| dt / h_d over a run, for the message of a run that diverges: the
// explicit (Adams–Bashforth 2, central-difference) scheme is stable below ≈ 0.5–1 (projection.cpp),
// and when a run blows up the user needs to know whether the time step is why (the 128³ moth at
// 700 steps per wingbeat passed 1.0 some 25 steps before it failed; data/cases/PROVENANCE.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/cfd/diagnostics.h"

namespace hoverlab {

class CflWatch {
 public:
  // After each finite step, with the velocity it measured; at the first step above 1 the cell of
  // its largest CFL number is located (diagnostics.h: one pass over the field, once a run).
  void Add(long step, double cfl, const cfd::Grid& grid, const cfd::Array3 vel[3], double dt_s) {
    if (!std::isfinite(cfl)) return;
    largest_ = std::max(largest_, cfl);
    if (cfl > 1 && first_above_one_ < 0) {
      first_above_one_ = step;
      const cfd::CflCell at = cfd::LargestCflCell(grid, vel, dt_s);
      char text[96];
      std::snprintf(text, sizeof text, " at (%.1f, %.1f, %.1f) mm", 1e3 * grid.axis[0].center(at.i),
                    1e3 * grid.axis[1].center(at.j), 1e3 * grid.axis[2].center(at.k));
      where_ = text;
    }
  }
  double largest() const { return largest_; }
  // One sentence for the divergence message.
  std::string Explain() const {
    char text[320];
    if (first_above_one_ >= 0)
      std::snprintf(text, sizeof text,
                    "The CFL number first exceeded 1 at step %ld%s (largest finite %.3g): beyond this explicit "
                    "scheme's stable range, so a smaller time.dt_s should hold.",
                    first_above_one_, where_.c_str(), largest_);
    else
      std::snprintf(text, sizeof text, "The CFL number stayed at or below 1 (largest %.3g).", largest_);
    return text;
  }

 private:
  double largest_ = 0;
  long first_above_one_ = -1;  // −1: never
  std::string where_;          // " at (x, y, z) mm": the centre of that cell, in the lab
};

}  // namespace hoverlab
