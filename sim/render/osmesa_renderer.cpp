#include "sim/render/osmesa_renderer.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace hoverlab {

struct OsmesaRenderer::Context {
  OSMesaContext gl = nullptr;
  std::vector<std::uint8_t> rgba;
};

OsmesaRenderer::OsmesaRenderer(int width_px, int height_px)
    : context_(std::make_unique<Context>()), width_(width_px), height_(height_px) {
  context_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_->gl) throw std::runtime_error("OSMesaCreateContextExt failed");
  context_->rgba.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  if (!OSMesaMakeCurrent(context_->gl, context_->rgba.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(context_->gl);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

OsmesaRenderer::~OsmesaRenderer() {
  if (!context_->gl) return;
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);  // release the framebuffer first
  OSMesaDestroyContext(context_->gl);
}

GreyImage OsmesaRenderer::Render(const Scene& scene, const GlCamera& camera, const RenderStyle& style) {
  assert(camera.width_px == width_ && camera.height_px == height_);
  OSMesaMakeCurrent(context_->gl, context_->rgba.data(), GL_UNSIGNED_BYTE, width_, height_);
  glViewport(0, 0, width_, height_);
  glClearColor(style.background, style.background, style.background, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d column_major = camera.clip_from_lab;  // Eigen is column-major, as GL wants
  glLoadMatrixd(column_major.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  std::vector<double> positions;
  std::vector<float> colours;
  for (const SceneObject& object : scene.objects) {
    const std::vector<Eigen::Vector3d> vertices = LabVertices(object);
    // Area-weighted vertex normals; orientation does not matter (|n·l| below).
    std::vector<Eigen::Vector3d> normals(vertices.size(), Eigen::Vector3d::Zero());
    for (const auto& t : object.mesh->triangles) {
      const Eigen::Vector3d n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
      for (int k = 0; k < 3; ++k) normals[t[k]] += n;
    }
    positions.clear();
    colours.clear();
    for (const auto& t : object.mesh->triangles) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = vertices[t[k]];
        const Eigen::Vector3d to_light = (camera.center_in_lab - p).normalized();
        const double n_norm = normals[t[k]].norm();
        const double lambert = n_norm > 0 ? std::abs(normals[t[k]].dot(to_light)) / n_norm : 1.0;
        const float grey = std::min(1.0f, object.grey * (style.ambient + (1 - style.ambient) * static_cast<float>(lambert)));
        positions.insert(positions.end(), {p.x(), p.y(), p.z()});
        colours.insert(colours.end(), {grey, grey, grey});
      }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_DOUBLE, 0, positions.data());
    glColorPointer(3, GL_FLOAT, 0, colours.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(positions.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glColor3f(style.line_grey, style.line_grey, style.line_grey);
  for (const auto& line : scene.polylines) {
    glBegin(GL_LINE_STRIP);
    for (const auto& p : line) glVertex3d(p.x(), p.y(), p.z());
    glEnd();
  }
  glFinish();

  // OSMesa's rows run bottom-up; images run top-down.
  GreyImage image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = context_->rgba.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    for (int x = 0; x < width_; ++x) image.pixels[static_cast<std::size_t>(y) * width_ + x] = row[4 * x];
  }
  return image;
}

}  // namespace hoverlab
