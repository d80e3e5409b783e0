// Writing grey frames as a video through OpenCV's FFmpeg backend (MPEG-4 Part 2 in .mp4, or
// lossless FFV1 in .avi, chosen by the extension), so that DLTdv and any player open it.
#pragma once

#include <memory>
#include <string>

#include "sim/render/grey_image.h"

namespace hoverlab {

class GreyVideoWriter {
 public:
  // Throws InputError when the codec or the file cannot be opened.
  GreyVideoWriter(const std::string& path, double frames_per_s, int width_px, int height_px);
  ~GreyVideoWriter();
  GreyVideoWriter(const GreyVideoWriter&) = delete;
  GreyVideoWriter& operator=(const GreyVideoWriter&) = delete;
  void Write(const GreyImage& frame);
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoverlab
