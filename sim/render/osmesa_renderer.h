// The OSMesa backend: off-screen OpenGL (Mesa's software rasteriser, no display). A handful of
// functions, as in Basilisk's gl/framebuffer.h: make a context of a size, draw a Scene through a
// GlCamera, read back an 8-bit grey image. Shading is done here per vertex (Lambert with a light
// at the camera, like an IR lamp beside the lens, plus ambient), so the image does not depend on
// GL's fixed-function lighting.
#pragma once

#include <memory>

#include "sim/render/gl_camera.h"
#include "sim/render/grey_image.h"
#include "sim/render/moth_scene.h"

namespace hoverlab {

struct RenderStyle {
  float background = 0.12f;  // grey of empty space, 0..1
  float ambient = 0.25f;
  float line_grey = 1.0f;    // trails
};

class OsmesaRenderer {
 public:
  OsmesaRenderer(int width_px, int height_px);  // throws std::runtime_error if OSMesa fails
  ~OsmesaRenderer();
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  GreyImage Render(const Scene& scene, const GlCamera& camera, const RenderStyle& style = {});

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  int width_, height_;
};

}  // namespace hoverlab
