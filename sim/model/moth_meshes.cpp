#include "sim/model/moth_meshes.h"

#include <cmath>
#include <numbers>

#include "sim/model/body_shape.h"

namespace hoverlab {
namespace {

// Makes the mesh's orientation outward (positive volume).
void OrientOutward(TriangleMesh* mesh) {
  if (ComputeSolidProperties(*mesh).volume_m3 < 0) {
    for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
  }
}

}  // namespace

TriangleMesh BodyMesh(const MothModel& model, int stations, int ring) {
  const double pi = std::numbers::pi;
  TriangleMesh mesh;
  mesh.name = "body";
  const auto [tail, nose] = BodyExtent(model);
  // The tips: the sections shrink to a point there.
  const auto tail_section = BodySectionAt(model, tail + 1e-12);
  const auto nose_section = BodySectionAt(model, nose - 1e-12);
  mesh.vertices.emplace_back(tail, 0.0, tail_section ? tail_section->center_z_m : 0.0);
  for (int i = 1; i < stations; ++i) {
    const double x = tail + (nose - tail) * 0.5 * (1 - std::cos(pi * i / stations));
    const BodySection section = BodySectionAt(model, x).value_or(BodySection{});
    for (int j = 0; j < ring; ++j) {
      const double angle = 2 * pi * j / ring;
      mesh.vertices.emplace_back(x, section.half_width_m * std::cos(angle),
                                 section.center_z_m + section.half_height_m * std::sin(angle));
    }
  }
  mesh.vertices.emplace_back(nose, 0.0, nose_section ? nose_section->center_z_m : 0.0);
  const int last = static_cast<int>(mesh.vertices.size()) - 1;
  auto ring_vertex = [&](int station, int j) { return 1 + (station - 1) * ring + (j % ring); };
  for (int j = 0; j < ring; ++j) mesh.triangles.emplace_back(0, ring_vertex(1, j + 1), ring_vertex(1, j));
  for (int i = 1; i + 1 < stations; ++i) {
    for (int j = 0; j < ring; ++j) {
      // Ring vertex j mirrors in y to ring/2 − j, which maps one diagonal of a quad to the other
      // diagonal of its mirror quad: split the quads on the −y side along the other diagonal, so
      // the surface (not only its vertices) is mirror-symmetric, as the wings are.
      const int a = ring_vertex(i, j), b = ring_vertex(i, j + 1), c = ring_vertex(i + 1, j + 1), d = ring_vertex(i + 1, j);
      if (std::cos(2 * pi * (j + 0.5) / ring) >= 0) {
        mesh.triangles.emplace_back(a, b, c);
        mesh.triangles.emplace_back(a, c, d);
      } else {
        mesh.triangles.emplace_back(a, b, d);
        mesh.triangles.emplace_back(b, c, d);
      }
    }
  }
  for (int j = 0; j < ring; ++j) mesh.triangles.emplace_back(last, ring_vertex(stations - 1, j), ring_vertex(stations - 1, j + 1));
  OrientOutward(&mesh);
  return mesh;
}

TriangleMesh WingMesh(const MothModel& model, int stations, int edge_segments) {
  const double pi = std::numbers::pi;
  const WingDescription& wing = model.wing;
  TriangleMesh mesh;
  mesh.name = "wing";
  const double half_t = wing.thickness_m / 2;
  // Per station a convex section, its vertices in order around it: square edges are the four corners
  // (leading edge top/bottom, trailing edge bottom/top); round edges are half circles of the
  // thickness's diameter, each of EDGE_SEGMENTS segments, whose extremes are the leading and
  // trailing edges. Chords are kept at least a thickness long so that the tip closes without
  // zero-area triangles (and the two half circles do not cross).
  const int ring = edge_segments > 0 ? 2 * (edge_segments + 1) : 4;
  for (int i = 0; i <= stations; ++i) {
    const double r_hat = static_cast<double>(i) / stations;
    const double c = std::max(wing.mean_chord_m * wing.planform.ChordOverMean(r_hat), wing.thickness_m);
    const double y = r_hat * wing.length_m;
    const double le = wing.feathering_axis_chords * c, te = -(1 - wing.feathering_axis_chords) * c;
    if (edge_segments == 0) {
      mesh.vertices.emplace_back(le, y, half_t);
      mesh.vertices.emplace_back(le, y, -half_t);
      mesh.vertices.emplace_back(te, y, -half_t);
      mesh.vertices.emplace_back(te, y, half_t);
      continue;
    }
    for (int k = 0; k <= edge_segments; ++k) {  // the leading edge, from the top through the front
      const double a = pi / 2 - pi * k / edge_segments;
      mesh.vertices.emplace_back(le - half_t + half_t * std::cos(a), y, half_t * std::sin(a));
    }
    for (int k = 0; k <= edge_segments; ++k) {  // the trailing edge, from the bottom through the back
      const double a = -pi / 2 - pi * k / edge_segments;
      mesh.vertices.emplace_back(te + half_t + half_t * std::cos(a), y, half_t * std::sin(a));
    }
  }
  auto v = [ring](int station, int k) { return ring * station + k; };
  for (int i = 0; i < stations; ++i) {
    for (int k = 0; k < ring; ++k) {  // the strip's faces around the section
      const int k1 = (k + 1) % ring;
      mesh.triangles.emplace_back(v(i, k), v(i + 1, k), v(i + 1, k1));
      mesh.triangles.emplace_back(v(i, k), v(i + 1, k1), v(i, k1));
    }
  }
  // End caps at root and tip: fans over the convex sections.
  for (int k = 1; k + 1 < ring; ++k) {
    mesh.triangles.emplace_back(v(0, 0), v(0, k), v(0, k + 1));
    mesh.triangles.emplace_back(v(stations, 0), v(stations, k + 1), v(stations, k));
  }
  OrientOutward(&mesh);
  return mesh;
}

}  // namespace hoverlab
