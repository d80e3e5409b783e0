#include "sim/render/osmesa_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calib/pinhole.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

const MothModel& RenderedMoth() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

// Coverage of the DLT-projected mesh at pixel centres, and which centres lie within 0.25 px of a
// projected triangle edge (where a 0.25 px error could legitimately flip a pixel).
struct ProjectedCoverage {
  std::vector<bool> inside, near_edge;
};

double EdgeDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

ProjectedCoverage Project(const Scene& scene, const DltCamera& dlt, int w, int h) {
  ProjectedCoverage c{std::vector<bool>(w * h, false), std::vector<bool>(w * h, false)};
  for (const auto& object : scene.objects) {
    const auto vertices = LabVertices(object);
    std::vector<Eigen::Vector2d> uv;
    for (const auto& v : vertices) uv.push_back(dlt.Project(v));
    for (const auto& t : object.mesh->triangles) {
      const Eigen::Vector2d a = uv[t[0]], b = uv[t[1]], d = uv[t[2]];
      const double cross = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), d.x()}) - 2)));
      const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), d.x()}))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), d.y()}) - 2)));
      const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), d.y()}))));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector2d p(x + 1.0, y + 1.0);  // DLTdv pixel centre of pixel (x, y)
          const std::size_t i = static_cast<std::size_t>(y) * w + x;
          if (std::min({EdgeDistance(p, a, b), EdgeDistance(p, b, d), EdgeDistance(p, d, a)}) < 0.25) c.near_edge[i] = true;
          if (std::abs(cross) < 1e-12) continue;
          auto side = [&](const Eigen::Vector2d& e0, const Eigen::Vector2d& e1) {
            return ((e1 - e0).x() * (p - e0).y() - (e1 - e0).y() * (p - e0).x()) * cross;
          };
          if (side(a, b) > 0 && side(b, d) > 0 && side(d, a) > 0) c.inside[i] = true;
        }
    }
  }
  return c;
}

TEST(OsmesaRendererTest, SilhouetteFollowsTheDltToAQuarterPixelAcrossTheImage) {
  // Three cameras zoomed in (f ≈ 3600 px, the moth ≈ 300 px long) and three placements of the
  // moth that move its image over most of the 1024 × 1024 frame.
  auto rig = testing::MakeRig(3, 93);
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    rig.pinholes[c].principal_distance_px *= 3;
    rig.cameras[c] = DltFromPinhole(rig.pinholes[c]);
  }
  const MothMeshes meshes = MakeMothMeshes(RenderedMoth());
  const int w = 1024, h = 1024;
  OsmesaRenderer renderer(w, h);
  const RenderStyle style;
  const int background = static_cast<int>(std::lround(style.background * 255));
  int checked = 0, foreground = 0;
  for (const Eigen::Vector3d& hinge : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.04, 0.03, 0.03),
                                       Eigen::Vector3d(-0.04, -0.03, -0.03)}) {
    const Scene scene = BuildMothScene(RenderedMoth(), meshes, MothPose{hinge, 0.6, 0.35, 0.013});
    for (const DltCamera& dlt : rig.cameras) {
      const GreyImage image = renderer.Render(scene, GlCameraFromDlt(dlt, w, h, hinge), style);
      const ProjectedCoverage coverage = Project(scene, dlt, w, h);
      int mismatches = 0;
      for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        if (coverage.near_edge[i]) continue;
        const bool drawn = std::abs(image.pixels[i] - background) > 3;
        mismatches += drawn != coverage.inside[i] ? 1 : 0;
        ++checked;
        foreground += coverage.inside[i] ? 1 : 0;
      }
      EXPECT_EQ(mismatches, 0);
    }
  }
  EXPECT_GT(foreground, 50000);  // the moth covers many pixels: the comparison means something
  EXPECT_GT(checked, 9 * 1000000);
}

TEST(OsmesaRendererTest, DeterministicAndShaded) {
  const auto rig = testing::MakeRig(1, 94);
  const MothMeshes meshes = MakeMothMeshes(RenderedMoth());
  OsmesaRenderer renderer(256, 256);
  DltCamera small = rig.cameras[0];  // the 1024-px camera scaled to 256 px
  for (int k = 0; k < 8; ++k) small.L[k] /= 4;
  const Scene scene = BuildMothScene(RenderedMoth(), meshes, MothPose{Eigen::Vector3d::Zero(), 0.6, 0.35, 0.0});
  const GlCamera camera = GlCameraFromDlt(small, 256, 256, Eigen::Vector3d::Zero());
  GreyImage a = renderer.Render(scene, camera), b = renderer.Render(scene, camera);
  EXPECT_EQ(a.pixels, b.pixels);
  AddSensorNoise(&a, 2.0, 7);
  AddSensorNoise(&b, 2.0, 7);
  EXPECT_EQ(a.pixels, b.pixels);  // same seed, same noise
  const auto [lo, hi] = std::minmax_element(a.pixels.begin(), a.pixels.end());
  EXPECT_GT(*hi - *lo, 100);  // not blank: shaded moth on a dark background
}

}  // namespace
}  // namespace hoverlab
