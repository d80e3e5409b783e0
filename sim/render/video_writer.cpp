#include "sim/render/video_writer.h"

#include <cassert>
#include <opencv2/videoio.hpp>

#include "core/input_error.h"

namespace hoverlab {

struct GreyVideoWriter::Impl {
  cv::VideoWriter writer;
  std::string path;
  int width = 0, height = 0;
};

GreyVideoWriter::GreyVideoWriter(const std::string& path, double fps, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->width = width_px;
  impl_->height = height_px;
  const bool lossless = path.ends_with(".avi");
  const int fourcc = lossless ? cv::VideoWriter::fourcc('F', 'F', 'V', '1') : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  impl_->writer.open(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width_px, height_px), false);
  if (!impl_->writer.isOpened()) throw InputError::In(path, "cannot open a video for writing (FFmpeg codec missing?)");
}

GreyVideoWriter::~GreyVideoWriter() = default;

void GreyVideoWriter::Write(const GreyImage& frame) {
  assert(frame.width == impl_->width && frame.height == impl_->height);
  const cv::Mat mat(frame.height, frame.width, CV_8UC1, const_cast<std::uint8_t*>(frame.pixels.data()));
  impl_->writer.write(mat);
}

void GreyVideoWriter::Close() { impl_->writer.release(); }

}  // namespace hoverlab
