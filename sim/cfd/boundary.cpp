#include "sim/cfd/boundary.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/input_error.h"

namespace hoverlab::cfd {
namespace {

// The two tangential axes of axis d, in axis order.
void Tangents(int d, int* t1, int* t2) {
  *t1 = d == 0 ? 1 : 0;
  *t2 = d == 2 ? 1 : 2;
}

// Calls fn(i, j, k) for every point of a plane: coordinate d fixed at FIXED, the others over
// [0, extent) of ARRAY.
template <typename Fn>
void ForPlane(const Array3& array, int d, int fixed, Fn fn) {
  int t1, t2;
  Tangents(d, &t1, &t2);
  for (int b = 0; b < array.n(t2); ++b)
    for (int a = 0; a < array.n(t1); ++a) {
      int idx[3];
      idx[d] = fixed;
      idx[t1] = a;
      idx[t2] = b;
      fn(idx[0], idx[1], idx[2]);
    }
}

// Calls fn(index) for every point of a plane of ARRAY: coordinate d fixed at FIXED, the others
// over [0, extent); raw indices, since ghost filling runs twice a step over every boundary.
template <typename Fn>
void ForPlaneIndex(const Array3& array, int d, int fixed, Fn fn) {
  int t1, t2;
  Tangents(d, &t1, &t2);
  int idx[3] = {0, 0, 0};
  idx[d] = fixed;
  const std::ptrdiff_t base = array.index(idx[0], idx[1], idx[2]), s1 = array.stride(t1), s2 = array.stride(t2);
  const int n1 = array.n(t1), n2 = array.n(t2);
  // A plane across x touches a cache line per row, so large planes are worth two threads.
#pragma omp parallel for schedule(static) if (static_cast<long>(n1) * n2 >= kParallelCells / 2)
  for (int b = 0; b < n2; ++b)
    for (int a = 0; a < n1; ++a) fn(base + a * s1 + b * s2);
}

// Normal velocity into the box at the centre of a boundary face (wall, inflow, patch), signed
// along the axis.
double PrescribedNormal(const Grid& grid, const FaceBoundary& fb, int face, double t_s, int i, int j, int k) {
  const int d = face / 2;
  switch (fb.type) {
    case BoundaryType::kInflow:
      return fb.velocity_m_s[d];
    case BoundaryType::kVelocityPatch: {
      int t1, t2;
      Tangents(d, &t1, &t2);
      const int idx[3] = {i, j, k};
      const double a = grid.axis[t1].center(idx[t1]) - fb.patch.center_m[0];
      const double b = grid.axis[t2].center(idx[t2]) - fb.patch.center_m[1];
      if (a * a + b * b > fb.patch.radius_m * fb.patch.radius_m) return 0;
      const double speed = fb.patch.Speed(t_s);
      return face % 2 == 0 ? speed : -speed;
    }
    default:
      return 0;
  }
}

}  // namespace

double VelocityPatch::Speed(double t_s) const {
  const double s = (t_s - start_s) / duration_s;
  if (!(s >= 0 && s < 1)) return 0;
  return waveform == Waveform::kStep ? peak_velocity_m_s : peak_velocity_m_s * std::sin(std::numbers::pi * s);
}

const char* FaceName(int face) {
  static const char* names[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  return names[face];
}

bool Boundaries::HasOutflow() const {
  for (const auto& f : face)
    if (f.type == BoundaryType::kOutflow) return true;
  return false;
}

void Boundaries::Check(const Grid& grid) const {
  bool needs_outflow = false;
  for (int f = 0; f < 6; ++f) {
    const int d = f / 2;
    const std::string name = std::string("boundaries.") + FaceName(f);
    const bool periodic = face[f].type == BoundaryType::kPeriodic;
    if (periodic != grid.axis[d].periodic())
      throw InputError(name + ": a periodic face needs a periodic axis and the periodic face opposite it");
    if (periodic && grid.n(d) > 1 && grid.n(d) % 2 != 0)
      throw InputError(name + ": a periodic axis needs an even number of cells (or one), for red-black smoothing");
    if (face[f].type == BoundaryType::kWall && face[f].velocity_m_s[d] != 0)
      throw InputError(name + ".velocity_m_s: a wall moves only along itself (normal component must be 0)");
    if (face[f].type == BoundaryType::kVelocityPatch) {
      if (!(face[f].patch.radius_m > 0)) throw InputError(name + ".patch.radius_m: expected a positive number");
      if (!(face[f].patch.duration_s > 0)) throw InputError(name + ".patch.duration_s: expected a positive number");
    }
    if (face[f].type == BoundaryType::kInflow || face[f].type == BoundaryType::kVelocityPatch) needs_outflow = true;
  }
  if (needs_outflow && !HasOutflow())
    throw InputError("boundaries: an inflow or a velocity patch needs an outflow face to carry the flux away");
}

void SetBoundaryNormalVelocity(const Grid& grid, const Boundaries& bc, double t_s, Array3 vel[3]) {
  for (int f = 0; f < 6; ++f) {
    const FaceBoundary& fb = bc.face[f];
    if (fb.type == BoundaryType::kPeriodic || fb.type == BoundaryType::kOutflow) continue;
    const int d = f / 2, fixed = f % 2 == 0 ? 0 : grid.n(d);
    ForPlane(vel[d], d, fixed, [&](int i, int j, int k) { vel[d](i, j, k) = PrescribedNormal(grid, fb, f, t_s, i, j, k); });
  }
}

void AdvanceOutflow(const Grid& grid, const Boundaries& bc, double dt_s, Array3 vel[3]) {
  for (int f = 0; f < 6; ++f) {
    if (bc.face[f].type != BoundaryType::kOutflow) continue;
    const int d = f / 2, n = grid.n(d);
    const int b = f % 2 == 0 ? 0 : n, inner = f % 2 == 0 ? 1 : n - 1;
    const double sign = f % 2 == 0 ? -1.0 : 1.0;  // outward along the axis
    const double h = grid.axis[d].width(f % 2 == 0 ? 0 : n - 1);
    // U_c: the mean outward speed on the face, never negative (no information travels in).
    double flux = 0, area = 0;
    int t1, t2;
    Tangents(d, &t1, &t2);
    ForPlane(vel[d], d, b, [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const double a = grid.axis[t1].width(idx[t1]) * grid.axis[t2].width(idx[t2]);
      flux += sign * vel[d](i, j, k) * a;
      area += a;
    });
    const double c = std::max(flux / area, 0.0) * dt_s / h;
    int off[3] = {0, 0, 0};
    off[d] = inner - b;
    ForPlane(vel[d], d, b, [&](int i, int j, int k) {
      double& ub = vel[d](i, j, k);
      ub -= c * (ub - vel[d](i + off[0], j + off[1], k + off[2]));
    });
  }
}

double NetOutflux(const Grid& grid, const Array3 vel[3]) {
  double net = 0;
  for (int f = 0; f < 6; ++f) {
    const int d = f / 2;
    if (grid.axis[d].periodic()) continue;
    const int b = f % 2 == 0 ? 0 : grid.n(d);
    const double sign = f % 2 == 0 ? -1.0 : 1.0;
    int t1, t2;
    Tangents(d, &t1, &t2);
    ForPlane(vel[d], d, b, [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      net += sign * vel[d](i, j, k) * grid.axis[t1].width(idx[t1]) * grid.axis[t2].width(idx[t2]);
    });
  }
  return net;
}

double BalanceOutflow(const Grid& grid, const Boundaries& bc, Array3 vel[3]) {
  if (!bc.HasOutflow()) return 0;
  const double net = NetOutflux(grid, vel);
  double area = 0;
  for (int f = 0; f < 6; ++f)
    if (bc.face[f].type == BoundaryType::kOutflow) {
      int t1, t2;
      Tangents(f / 2, &t1, &t2);
      area += grid.axis[t1].length() * grid.axis[t2].length();
    }
  const double du = net / area;  // removed from the outward speed of every outflow face
  for (int f = 0; f < 6; ++f) {
    if (bc.face[f].type != BoundaryType::kOutflow) continue;
    const int d = f / 2, b = f % 2 == 0 ? 0 : grid.n(d);
    const double sign = f % 2 == 0 ? -1.0 : 1.0;
    ForPlane(vel[d], d, b, [&](int i, int j, int k) { vel[d](i, j, k) -= sign * du; });
  }
  return net;
}

void FillVelocityGhosts(const Grid& grid, const Boundaries& bc, Array3 vel[3]) {
  for (int d = 0; d < 3; ++d) {
    const int n = grid.n(d);
    for (int c = 0; c < 3; ++c) {
      Array3& a = vel[c];
      double* v = a.data();
      const std::ptrdiff_t sd = a.stride(d);
      if (grid.axis[d].periodic()) {
        if (c == d) {  // faces 0..n, face n ≡ face 0
          ForPlaneIndex(a, d, 0, [&](std::ptrdiff_t p) {
            v[p + n * sd] = v[p];
            v[p - sd] = v[p + (n - 1) * sd];
            v[p + (n + 1) * sd] = v[p + sd];
          });
        } else {
          ForPlaneIndex(a, d, 0, [&](std::ptrdiff_t p) {
            v[p - sd] = v[p + (n - 1) * sd];
            v[p + n * sd] = v[p];
          });
        }
        continue;
      }
      if (c == d) continue;  // the normal component sits on the face itself
      for (int side = 0; side < 2; ++side) {
        const FaceBoundary& fb = bc.face[2 * d + side];
        const std::ptrdiff_t ghost = (side == 0 ? -1 : n) * sd, inner = (side == 0 ? 0 : n - 1) * sd;
        const double ub = fb.type == BoundaryType::kWall || fb.type == BoundaryType::kInflow ? fb.velocity_m_s[c] : 0.0;
        if (fb.type == BoundaryType::kOutflow)
          ForPlaneIndex(a, d, 0, [&](std::ptrdiff_t p) { v[p + ghost] = v[p + inner]; });
        else
          ForPlaneIndex(a, d, 0, [&](std::ptrdiff_t p) { v[p + ghost] = 2 * ub - v[p + inner]; });
      }
    }
  }
}

}  // namespace hoverlab::cfd
