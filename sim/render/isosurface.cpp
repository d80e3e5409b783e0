#include "sim/render/isosurface.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cassert>
#include <cmath>

namespace hoverlab {
namespace {

// The cube's corners (bit 0: +x, bit 1: +y, bit 2: +z) and its six tetrahedra around the 0–7 diagonal.
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};

void EmitTetrahedron(const std::array<Eigen::Vector3d, 4>& p, const std::array<double, 4>& f, double level,
                     TriangleMesh* mesh) {
  int inside[4], outside[4], n_in = 0, n_out = 0;
  for (int k = 0; k < 4; ++k) (f[k] > level ? inside[n_in++] : outside[n_out++]) = k;
  if (n_in == 0 || n_in == 4) return;
  auto cut = [&](int a, int b) {
    const double t = (level - f[a]) / (f[b] - f[a]);
    mesh->vertices.push_back(p[a] + t * (p[b] - p[a]));
    return static_cast<int>(mesh->vertices.size()) - 1;
  };
  // Orient triangles so their normal points from inside (above the level) to outside.
  auto add = [&](int a, int b, int c, const Eigen::Vector3d& towards_outside) {
    const Eigen::Vector3d n = (mesh->vertices[b] - mesh->vertices[a]).cross(mesh->vertices[c] - mesh->vertices[a]);
    if (n.dot(towards_outside) < 0) std::swap(b, c);
    mesh->triangles.emplace_back(a, b, c);
  };
  Eigen::Vector3d c_in = Eigen::Vector3d::Zero(), c_out = Eigen::Vector3d::Zero();
  for (int k = 0; k < n_in; ++k) c_in += p[inside[k]] / n_in;
  for (int k = 0; k < n_out; ++k) c_out += p[outside[k]] / n_out;
  const Eigen::Vector3d out_dir = c_out - c_in;
  if (n_in == 1 || n_in == 3) {
    const int lone = n_in == 1 ? inside[0] : outside[0];
    const int* others = n_in == 1 ? outside : inside;
    add(cut(lone, others[0]), cut(lone, others[1]), cut(lone, others[2]), out_dir);
  } else {
    const int a = cut(inside[0], outside[0]), b = cut(inside[0], outside[1]);
    const int c = cut(inside[1], outside[1]), d = cut(inside[1], outside[0]);
    add(a, b, c, out_dir);
    add(a, c, d, out_dir);
  }
}

double Derivative(const RectilinearScalar& f, std::size_t i, std::size_t j, std::size_t k, int axis) {
  const std::vector<double>& x = axis == 0 ? f.x : axis == 1 ? f.y : f.z;
  const std::size_t n = x.size(), index = axis == 0 ? i : axis == 1 ? j : k;
  const std::size_t lo = index == 0 ? 0 : index - 1, hi = index + 1 == n ? index : index + 1;
  auto value = [&](std::size_t m) {
    return axis == 0 ? f.at(m, j, k) : axis == 1 ? f.at(i, m, k) : f.at(i, j, m);
  };
  return (value(hi) - value(lo)) / (x[hi] - x[lo]);
}

template <typename Reduce>
RectilinearScalar FromGradient(const RectilinearScalar& u, const RectilinearScalar& v, const RectilinearScalar& w,
                               Reduce reduce) {
  RectilinearScalar out{u.x, u.y, u.z, std::vector<double>(u.values.size())};
  for (std::size_t k = 0; k < u.z.size(); ++k)
    for (std::size_t j = 0; j < u.y.size(); ++j)
      for (std::size_t i = 0; i < u.x.size(); ++i) {
        Eigen::Matrix3d g;  // g(a, b) = ∂u_a/∂x_b
        const RectilinearScalar* c[3] = {&u, &v, &w};
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) g(a, b) = Derivative(*c[a], i, j, k, b);
        out.values[(k * u.y.size() + j) * u.x.size() + i] = reduce(g);
      }
  return out;
}

}  // namespace

TriangleMesh Isosurface(const RectilinearScalar& field, double level) {
  assert(field.values.size() == field.x.size() * field.y.size() * field.z.size());
  TriangleMesh mesh;
  mesh.name = "isosurface";
  for (std::size_t k = 0; k + 1 < field.z.size(); ++k)
    for (std::size_t j = 0; j + 1 < field.y.size(); ++j)
      for (std::size_t i = 0; i + 1 < field.x.size(); ++i) {
        std::array<Eigen::Vector3d, 8> corner;
        std::array<double, 8> value;
        for (int c = 0; c < 8; ++c) {
          const std::size_t ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          corner[c] = Eigen::Vector3d(field.x[ci], field.y[cj], field.z[ck]);
          value[c] = field.at(ci, cj, ck);
        }
        for (const auto& t : kTetrahedra) {
          EmitTetrahedron({corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]},
                          {value[t[0]], value[t[1]], value[t[2]], value[t[3]]}, level, &mesh);
        }
      }
  return mesh;
}

RectilinearScalar QCriterion(const RectilinearScalar& u, const RectilinearScalar& v, const RectilinearScalar& w) {
  return FromGradient(u, v, w, [](const Eigen::Matrix3d& g) {
    const Eigen::Matrix3d s = 0.5 * (g + g.transpose()), o = 0.5 * (g - g.transpose());
    return 0.5 * (o.squaredNorm() - s.squaredNorm());
  });
}

RectilinearScalar VorticityMagnitude(const RectilinearScalar& u, const RectilinearScalar& v, const RectilinearScalar& w) {
  return FromGradient(u, v, w, [](const Eigen::Matrix3d& g) {
    return Eigen::Vector3d(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1)).norm();
  });
}

}  // namespace hoverlab
