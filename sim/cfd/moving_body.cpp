#include "sim/cfd/moving_body.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sim/cfd/ray_parity.h"

namespace hoverlab::cfd {
namespace {

// Index arithmetic of an Array3 of G's size, without allocating one.
struct Shape {
  explicit Shape(const LocationGrid& g) : n{g.n(0), g.n(1), g.n(2)}, s1(n[0] + 2), s2(s1 * (n[1] + 2)) {}
  std::ptrdiff_t Index(int i, int j, int k) const { return (i + 1) + s1 * (j + 1) + s2 * (k + 1); }
  std::ptrdiff_t Stride(int d) const { return d == 0 ? 1 : d == 1 ? s1 : s2; }
  int n[3];
  std::ptrdiff_t s1, s2;
};

// The local spacing of G's points at (i, j, k): the cube root of the product of the three
// centred spacings (an axis of one point contributes the others' mean).
double LocalSpacing(const LocationGrid& g, const int idx[3]) {
  double product = 1, known = 0;
  int count = 0;
  double h[3] = {0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const auto& c = g.coord[d];
    if (c.size() < 2) continue;
    const int i = idx[d];
    const int lo = std::max(i - 1, 0), hi = std::min(i + 1, static_cast<int>(c.size()) - 1);
    h[d] = (c[hi] - c[lo]) / (hi - lo);
    known += h[d];
    ++count;
  }
  for (int d = 0; d < 3; ++d) product *= h[d] > 0 ? h[d] : known / count;
  return std::cbrt(product);
}

}  // namespace

void MovingGhostCells::PointBox::Add(int i, int j, int k) {
  const int idx[3] = {i, j, k};
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::min(lo[d], idx[d]);
    hi[d] = std::max(hi[d], idx[d] + 1);
  }
}

void MovingGhostCells::PointBox::Add(const PointBox& other) {
  if (other.empty()) return;
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::min(lo[d], other.lo[d]);
    hi[d] = std::max(hi[d], other.hi[d]);
  }
}

void MovingGhostCells::PointBox::Grow(int points, const int n[3]) {
  if (empty()) return;
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(lo[d] - points, 0);
    hi[d] = std::min(hi[d] + points, n[d]);
  }
}

MovingGhostCells::MovingGhostCells(const Grid& grid, std::vector<TriangleMesh> parts)
    : grid_(grid), parts_(std::move(parts)) {
  assert(parts_.size() < 127);
  for (const TriangleMesh& m : parts_) trees_.emplace_back(m);
  surfaces_in_lab_ = parts_;
  motions_.assign(parts_.size(), RigidMotion{});
  for (int c = 0; c < 3; ++c) {
    Location loc{LocationGrid(grid, c), {}, {}, {}, {}, {}, {}, {}, {}};
    const Shape shape(loc.points);
    const std::size_t size = static_cast<std::size_t>(shape.s2) * (shape.n[2] + 2);
    loc.solid.assign(size, 0);
    loc.owner.assign(size, -1);
    location_.push_back(std::move(loc));
  }
}

PlacementStats MovingGhostCells::Place(const std::vector<RigidMotion>& motions, FlowState* state) {
  assert(motions.size() == parts_.size());
  motions_ = motions;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    surfaces_in_lab_[k].name = parts_[k].name;
    for (std::size_t v = 0; v < parts_[k].vertices.size(); ++v)
      surfaces_in_lab_[k].vertices[v] = motions_[k].ToLab(parts_[k].vertices[v]);
  }
  PlacementStats stats;
  for (int c = 0; c < 3; ++c) PlaceLocation(c, state, &stats);
  return stats;
}

void MovingGhostCells::PlaceLocation(int c, FlowState* state, PlacementStats* stats) {
  Location& loc = location_[c];
  const LocationGrid& g = loc.points;
  const Shape shape(g);
  // Only the points in the box of the parts now, and of the solid points of the last placement,
  // can be solid, fresh or dead; everything outside is fluid and stays so.
  for (int k = loc.box.lo[2]; k < loc.box.hi[2]; ++k)
    for (int j = loc.box.lo[1]; j < loc.box.hi[1]; ++j) {
      std::int8_t* row = &loc.owner[shape.Index(0, j, k)];
      std::fill(row + loc.box.lo[0], row + loc.box.hi[0], -1);
    }
  PointBox now;
  for (int part = static_cast<int>(parts_.size()) - 1; part >= 0; --part)
    for (const std::ptrdiff_t p : InsidePoints(g, surfaces_in_lab_[part])) {
      loc.owner[p] = static_cast<std::int8_t>(part);  // the lowest-numbered part wins
      now.Add(static_cast<int>(p % shape.s1) - 1, static_cast<int>((p % shape.s2) / shape.s1) - 1,
              static_cast<int>(p / shape.s2) - 1);
    }
  // The points to visit: both boxes and their neighbours (a ghost's fluid neighbour).
  PointBox visit = loc.box;
  visit.Add(now);
  visit.Grow(1, shape.n);
  loc.box = now;

  auto nearest_in = [&](int part, const Eigen::Vector3d& x) {
    const RigidMotion& m = motions_[part];
    NearestPoint q = trees_[part].Nearest(m.ToPart(x));
    q.point = m.ToLab(q.point);
    return q;
  };
  auto stencil = [&](const Eigen::Vector3d& x, std::ptrdiff_t* nodes, double* weights) {
    const Stencil s = TrilinearStencil(g, x);
    for (int m = 0; m < 8; ++m) {
      nodes[m] = shape.Index(s.node[m][0], s.node[m][1], s.node[m][2]);
      weights[m] = s.weight[m];
    }
  };

  // The planes of the box in parallel, each into its own lists, joined in plane order (the
  // order of a serial sweep, which the fixed-point sweeps below and ImposeVelocity follow).
  const int planes = visit.empty() ? 0 : visit.hi[2] - visit.lo[2];
  std::vector<PlaneLists> lists(planes);
#pragma omp parallel for schedule(dynamic, 1) if (planes > 1)
  for (int plane = 0; plane < planes; ++plane) {
    PlaneLists& out = lists[plane];
    const int k = visit.lo[2] + plane;
    for (int j = visit.lo[1]; j < visit.hi[1]; ++j)
      for (int i = visit.lo[0]; i < visit.hi[0]; ++i) {
        const std::ptrdiff_t p = shape.Index(i, j, k);
        const int idx[3] = {i, j, k};
        const bool was_solid = loc.solid[p] != 0;  // solid is still that of the last placement
        if (loc.owner[p] < 0) {
          if (!was_solid || state == nullptr) continue;
          const Eigen::Vector3d x = g.Point(i, j, k);
          // Fresh: on the normal from the nearest surface point of any part.
          NearestPoint best;
          best.distance_m = std::numeric_limits<double>::infinity();
          int best_part = 0;
          for (int part = 0; part < part_count(); ++part) {
            const NearestPoint q = nearest_in(part, x);
            if (q.distance_m < best.distance_m) best = q, best_part = part;
          }
          const RigidMotion& m = motions_[best_part];
          const Eigen::Vector3d n = m.rotation * trees_[best_part].Normal(best.triangle);
          const double h = LocalSpacing(g, idx);
          Fresh f;
          f.index = p;
          f.wall_velocity = m.PointVelocity(best.point)[c];
          f.lambda = best.distance_m / (best.distance_m + h);
          stencil(best.point + (best.distance_m + h) * n, f.nodes, f.weights);
          out.fresh.push_back(f);
          continue;
        }
        if (!was_solid) ++out.dead;
        ++out.solid;
        bool ghost = false;
        for (int d = 0; d < 3 && !ghost; ++d)
          for (int side = -1; side <= 1 && !ghost; side += 2) {
            const int q = idx[d] + side;
            if (q < 0 || q >= g.n(d)) continue;
            ghost = loc.owner[p + side * shape.Stride(d)] < 0;
          }
        const Eigen::Vector3d x = g.Point(i, j, k);
        const RigidMotion& m = motions_[loc.owner[p]];
        if (!ghost) {
          out.deep.push_back(p);
          out.deep_velocity.push_back(m.PointVelocity(x)[c]);
          continue;
        }
        const NearestPoint bi = nearest_in(loc.owner[p], x);
        Ghost gh;
        gh.index = p;
        gh.wall_velocity = m.PointVelocity(bi.point)[c];
        stencil(2 * bi.point - x, gh.nodes, gh.weights);
        out.ghosts.push_back(gh);
      }
  }
  loc.deep.clear();
  loc.deep_velocity.clear();
  loc.ghosts.clear();
  loc.fresh.clear();
  std::vector<Fresh> fresh;
  for (const PlaneLists& l : lists) {
    loc.deep.insert(loc.deep.end(), l.deep.begin(), l.deep.end());
    loc.deep_velocity.insert(loc.deep_velocity.end(), l.deep_velocity.begin(), l.deep_velocity.end());
    loc.ghosts.insert(loc.ghosts.end(), l.ghosts.begin(), l.ghosts.end());
    fresh.insert(fresh.end(), l.fresh.begin(), l.fresh.end());
    for (const Fresh& f : l.fresh) loc.fresh.push_back(f.index);
    stats->solid += l.solid;
    stats->dead += l.dead;
  }
  for (int plane = 0; plane < planes; ++plane)
    for (int j = visit.lo[1]; j < visit.hi[1]; ++j)
      for (int i = visit.lo[0]; i < visit.hi[0]; ++i) {
        const std::ptrdiff_t p = shape.Index(i, j, visit.lo[2] + plane);
        loc.solid[p] = loc.owner[p] >= 0;
      }
  std::vector<ImagePointRow> rows;
  for (const Ghost& gh : loc.ghosts) rows.push_back(GhostRow(gh.index, gh.nodes, gh.weights, gh.wall_velocity));
  loc.ghost_system = ImagePointSystem(std::move(rows));
  stats->ghosts += static_cast<long>(loc.ghosts.size());
  stats->fresh += static_cast<long>(fresh.size());
  if (state == nullptr || fresh.empty()) return;
  // u_F = u_w + λ (u_P − u_w), other fresh points in the stencil unknowns of the same system.
  std::vector<ImagePointRow> fresh_rows;
  for (const Fresh& f : fresh) fresh_rows.push_back(FreshRow(f.index, f.nodes, f.weights, f.wall_velocity, f.lambda));
  ImagePointSystem(std::move(fresh_rows)).Solve(state->vel[c].data());
}

void MovingGhostCells::AdjustHistory(const Array3 explicit_now[3], Array3 explicit_prev[3]) const {
  for (int c = 0; c < 3; ++c)
    for (std::ptrdiff_t p : location_[c].fresh) explicit_prev[c].data()[p] = explicit_now[c].data()[p];
}

void MovingGhostCells::ImposeVelocity(Array3 vel[3]) const {
  for (int c = 0; c < 3; ++c) {
    const Location& loc = location_[c];
    double* v = vel[c].data();
    for (std::size_t q = 0; q < loc.deep.size(); ++q) v[loc.deep[q]] = loc.deep_velocity[q];
    loc.ghost_system.Solve(v);
  }
}

std::vector<std::uint8_t> MovingGhostCells::CellSolidFlags() const {
  return TagInside(LocationGrid(grid_, 3), surfaces_in_lab_);
}

}  // namespace hoverlab::cfd
