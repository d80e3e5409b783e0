#include "sim/cfd/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sim/cfd/closest_point.h"

namespace hoverlab::cfd {
namespace {

constexpr int kLeafTriangles = 4;

double BoxDistanceSquared(const Eigen::Vector3d& x, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - x).cwiseMax(x - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    a_.push_back(mesh.vertices[t[0]]);
    b_.push_back(mesh.vertices[t[1]]);
    c_.push_back(mesh.vertices[t[2]]);
    centroid_.push_back((a_.back() + b_.back() + c_.back()) / 3);
    const Eigen::Vector3d cross = (b_.back() - a_.back()).cross(c_.back() - a_.back());
    normals_.push_back(cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::UnitZ());
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * n / kLeafTriangles + 2);
  if (n > 0) Build(0, n);
}

int TriangleBvh::Build(int first, int count) {
  Node node;
  node.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  node.hi = -node.lo;
  for (int k = first; k < first + count; ++k) {
    const int t = order_[k];
    node.lo = node.lo.cwiseMin(a_[t]).cwiseMin(b_[t]).cwiseMin(c_[t]);
    node.hi = node.hi.cwiseMax(a_[t]).cwiseMax(b_[t]).cwiseMax(c_[t]);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (count <= kLeafTriangles) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (node.hi - node.lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int p, int q) { return centroid_[p][axis] < centroid_[q][axis]; });
  const int left = Build(first, half);
  const int right = Build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

NearestPoint TriangleBvh::Nearest(const Eigen::Vector3d& x) const {
  NearestPoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (BoxDistanceSquared(x, node.lo, node.hi) >= best_d2) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int t = order_[k];
        const Eigen::Vector3d q = ClosestPointOnTriangle(x, a_[t], b_[t], c_[t]);
        const double d2 = (q - x).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best.point = q;
          best.triangle = t;
        }
      }
      continue;
    }
    PushChildren(node, x, stack, &top);
  }
  best.distance_m = std::sqrt(best_d2);
  return best;
}

void TriangleBvh::PushChildren(const Node& node, const Eigen::Vector3d& x, int* stack, int* top) const {
  // Nearer child last on the stack, so it is searched first.
  const Node& l = nodes_[node.left];
  const Node& r = nodes_[node.right];
  const bool left_first = BoxDistanceSquared(x, l.lo, l.hi) <= BoxDistanceSquared(x, r.lo, r.hi);
  stack[(*top)++] = left_first ? node.right : node.left;
  stack[(*top)++] = left_first ? node.left : node.right;
}

int TriangleBvh::NearestAll(const Eigen::Vector3d& x, double band, NearestPoint* out, int capacity) const {
  if (nodes_.empty() || capacity <= 0) return 0;
  // Every triangle whose closest point is within BAND of the best distance so far (when the list
  // is full, a nearer one replaces the farthest).
  struct Candidate {
    Eigen::Vector3d point;
    int triangle;
    double distance;
  };
  constexpr int kCandidates = 64;
  Candidate found[kCandidates];
  int count = 0;
  double best = std::numeric_limits<double>::infinity();
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (std::sqrt(BoxDistanceSquared(x, node.lo, node.hi)) > best + band) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int t = order_[k];
        const Eigen::Vector3d q = ClosestPointOnTriangle(x, a_[t], b_[t], c_[t]);
        const double d = (q - x).norm();
        if (d > best + band) continue;
        if (d < best) {
          best = d;
          int kept = 0;
          for (int m = 0; m < count; ++m)
            if (found[m].distance <= best + band) found[kept++] = found[m];
          count = kept;
        }
        if (count < kCandidates) {
          found[count++] = {q, t, d};
          continue;
        }
        int farthest = 0;
        for (int m = 1; m < count; ++m)
          if (found[m].distance > found[farthest].distance) farthest = m;
        if (d < found[farthest].distance) found[farthest] = {q, t, d};
      }
      continue;
    }
    PushChildren(node, x, stack, &top);
  }
  // Nearest first, then by coordinates and triangle, so that the result does not depend on the
  // traversal. A triangle's point that lies on a nearer candidate's triangle (on their shared edge
  // or vertex) is not a minimum of the distance over the surface, so it is dropped; the points
  // several triangles share, where the minimum lies on an edge or a vertex, merge their normals.
  std::sort(found, found + count, [](const Candidate& p, const Candidate& q) {
    if (p.distance != q.distance) return p.distance < q.distance;
    for (int d = 0; d < 3; ++d)
      if (p.point[d] != q.point[d]) return p.point[d] < q.point[d];
    return p.triangle < q.triangle;
  });
  const double same = 1e-7 * band;
  auto on_triangle = [&](const Eigen::Vector3d& q, int t) {
    return (ClosestPointOnTriangle(q, a_[t], b_[t], c_[t]) - q).norm() <= same;
  };
  int n = 0;
  for (int m = 0; m < count; ++m) {
    int coincident = -1;
    for (int o = 0; o < n && coincident < 0; ++o)
      if ((out[o].point - found[m].point).norm() <= same) coincident = o;
    if (coincident >= 0) {
      out[coincident].normal += normals_[found[m].triangle];
      continue;
    }
    bool beside = false;
    for (int o = 0; o < m && !beside; ++o)
      beside = found[o].distance < found[m].distance - same && on_triangle(found[m].point, found[o].triangle);
    if (beside || n == capacity) continue;
    out[n].point = found[m].point;
    out[n].triangle = found[m].triangle;
    out[n].distance_m = found[m].distance;
    out[n].normal = normals_[found[m].triangle];
    ++n;
  }
  for (int o = 0; o < n; ++o) {
    const double norm = out[o].normal.norm();
    out[o].normal = norm > 0 ? Eigen::Vector3d(out[o].normal / norm) : normals_[out[o].triangle];
  }
  return n;
}

}  // namespace hoverlab::cfd
