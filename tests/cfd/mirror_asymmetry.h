// The mirror asymmetry in y of a velocity field on a grid symmetric about y = 0: u and w even,
// v odd, so |u(x, y, z) − M u(x, −y, z)| with M = diag(1, −1, 1) vanishes for a symmetric flow.
#pragma once

#include <algorithm>
#include <cmath>

#include "sim/cfd/array3.h"

namespace hoverlab::cfd {

// The largest |u(i, j, k) − M u(i, n − 1 − j, k)| over every point and component.
inline double MirrorAsymmetry(const Array3 vel[3]) {
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const Array3& a = vel[c];
    const double sign = c == 1 ? -1 : 1;
    for (int k = 0; k < a.n(2); ++k)
      for (int j = 0; j < a.n(1); ++j)
        for (int i = 0; i < a.n(0); ++i) worst = std::max(worst, std::abs(a(i, j, k) - sign * a(i, a.n(1) - 1 - j, k)));
  }
  return worst;
}

// The largest |component| of the field (the scale of MirrorAsymmetry).
inline double LargestComponent(const Array3 vel[3]) {
  double largest = 0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < vel[c].n(2); ++k)
      for (int j = 0; j < vel[c].n(1); ++j)
        for (int i = 0; i < vel[c].n(0); ++i) largest = std::max(largest, std::abs(vel[c](i, j, k)));
  return largest;
}

}  // namespace hoverlab::cfd
