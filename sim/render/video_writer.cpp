#include "sim/render/video_writer.h"

#include <cassert>

#include "codecs/codecs.h"
#include "core/input_error.h"

namespace hoverlab {

struct GreyVideoWriter::Impl {
  std::unique_ptr<VideoEncoder> encoder;
  int width = 0, height = 0;
};

GreyVideoWriter::GreyVideoWriter(const std::string& path, double fps, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->encoder = Codecs().open_encoder(path, fps, width_px, height_px, /*lossless=*/path.ends_with(".avi"));
  if (!impl_->encoder) throw InputError::In(path, "cannot open a video for writing (FFmpeg codec missing?)");
}

GreyVideoWriter::~GreyVideoWriter() = default;

void GreyVideoWriter::Write(const GreyImage& frame) {
  assert(frame.width == impl_->width && frame.height == impl_->height);
  impl_->encoder->Write(frame.pixels.data());
}

void GreyVideoWriter::Close() { impl_->encoder->Close(); }

}  // namespace hoverlab
