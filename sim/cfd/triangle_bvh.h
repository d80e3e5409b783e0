// Nearest surface point queries on one triangle mesh through a bounding-volume hierarchy: axis-
// aligned boxes split at the median centroid of their longest axis down to leaves of a few
// triangles; a query descends nearer child first and skips boxes farther than the best point so
// far (the closest point of a triangle is Ericson's, closest_point.h). For a moving rigid part the
// tree is built once in the part's frame and queried with points taken into that frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/model/mesh.h"

namespace hoverlab::cfd {

struct NearestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int triangle = -1;
  double distance_m = 0;
  // NearestAll: the unit mean of the outward normals of the triangles that share the point (one
  // triangle's inside a face; an edge's or a vertex's neighbours there, in no particular order).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const TriangleMesh& mesh);
  NearestPoint Nearest(const Eigen::Vector3d& x) const;
  // The minima of the distance from X over the surface whose distance is within BAND (m) of the
  // nearest: the nearest, and a second one as the mirror image of the nearest on a mirror plane or
  // the other face inside a thin plate; not a neighbouring triangle's point beside the nearest,
  // which lies on the edge or vertex it shares with a nearer triangle. A minimum on an edge or a
  // vertex is counted once, with the unit mean of the normals of the triangles there. Fills up to
  // CAPACITY of OUT, nearest first (then in the order of their coordinates), and returns how many.
  int NearestAll(const Eigen::Vector3d& x, double band, NearestPoint* out, int capacity) const;
  // Unit outward normal of triangle T (counter-clockwise seen from outside).
  Eigen::Vector3d Normal(int t) const { return normals_[t]; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;  // leaf: triangles order_[first, first + count)
    int left = -1, right = -1;
  };
  int Build(int first, int count);
  std::vector<Eigen::Vector3d> a_, b_, c_, centroid_, normals_;
  std::vector<int> order_;
  // Pushes an inner NODE's children onto STACK, the nearer to X last (searched first).
  void PushChildren(const Node& node, const Eigen::Vector3d& x, int* stack, int* top) const;
  std::vector<Node> nodes_;
};

}  // namespace hoverlab::cfd
