// Triangle meshes: Wavefront OBJ in and out, and the mass properties of the closed solid a mesh
// bounds, by the divergence theorem: summing over triangles (a, b, c) the signed tetrahedra with
// the origin, v = a·(b × c)/6, the volume is Σv, the first moment Σ v (a + b + c)/4 and the second
// moment Σ (v/20)(Σ_p p pᵀ + s sᵀ), s = a + b + c (exact for the polyhedron; Eberly 2002).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoverlab {

struct TriangleMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // 0-based, counter-clockwise seen from outside
};

struct SolidProperties {
  double volume_m3 = 0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment_about_centroid_m5 = Eigen::Matrix3d::Zero();  // ∫ (x − x̄)(x − x̄)ᵀ dV
  double surface_area_m2 = 0;
  // Pitch (about y) inertia per unit density about the centroid: ∫ (x² + z²) dV.
  double pitch_inertia_per_density_m5() const {
    return second_moment_about_centroid_m5(0, 0) + second_moment_about_centroid_m5(2, 2);
  }
};

SolidProperties ComputeSolidProperties(const TriangleMesh& mesh);

// Every edge shared by exactly two triangles, in opposite directions (closed and consistently
// oriented): what a solid needs.
bool IsClosedAndOriented(const TriangleMesh& mesh);

std::string MeshToObj(const TriangleMesh& mesh, const std::string& comment);
// Reads v and f lines (f may be "i", "i/j", "i/j/k" or "i//k"; polygons are fanned into
// triangles; negative indices count from the end). Throws InputError naming the file and line.
TriangleMesh ReadObj(const std::string& path);

}  // namespace hoverlab
