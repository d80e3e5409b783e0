// Image and video files through OpenCV's codecs (DESIGN.md §7), in a module opened on first use.
// DESIGN.md §2 does not list the folder yet; README.md's layout does.
// OpenCV's imgcodecs and videoio bring ≈ 250 shared libraries (FFmpeg, GDAL, GDCM, GStreamer, ...)
// whose loading took 0.23 s of the 0.34 s that every `hoverlab` start cost before main, whether or
// not the command touched an image (2026-12-14); linked into the module
// (libhoverlab_opencv_codecs.so, codecs/opencv_codecs.cpp) instead, they load the first time a
// command reads or writes an image or a video.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hoverlab {

// A decoded grey frame, as the tracking reads every source (tracking/video_source.h).
struct VideoFrame {
  int width = 0, height = 0;
  int bit_depth = 8;                   // significant bits per pixel (8, 10, 12, 14, 16)
  std::vector<std::uint16_t> pixels;   // row-major, top row first, grey
  std::uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// A video opened for sequential decoding (OpenCV's FFmpeg backend).
class VideoDecoder {
 public:
  virtual ~VideoDecoder() = default;
  // Skips the next frame; false at the end or where it cannot be decoded.
  virtual bool Grab() = 0;
  // Decodes the next frame into FRAME (colour made grey); false with ERROR set where it cannot.
  virtual bool Read(VideoFrame* frame, std::string* error) = 0;
  virtual double FramesPerS() const = 0;  // the container's rate, 0 when it does not say
  virtual std::string Backend() const = 0;
};

// A grey video being written (OpenCV's FFmpeg backend).
class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  virtual void Write(const std::uint8_t* grey_pixels) = 0;  // width × height, row-major, top row first
  virtual void Close() = 0;
};

struct CodecModule {
  // nullptr when FFmpeg cannot open PATH as a video.
  std::unique_ptr<VideoDecoder> (*open_decoder)(const std::string& path);
  // An image file (PNG, TIFF, BMP, JPEG, PGM) as a grey frame; false with ERROR set when PATH
  // cannot be read or holds a pixel type other than 8- or 16-bit grey or colour.
  bool (*read_image)(const std::string& path, VideoFrame* frame, std::string* error);
  // An 8-bit grey image, its format chosen by PATH's extension; false with ERROR set on failure.
  bool (*write_image)(const std::string& path, int width, int height, const std::uint8_t* grey_pixels,
                      std::string* error);
  // nullptr when the codec or the file cannot be opened. FFV1 (lossless) when LOSSLESS, else
  // MPEG-4 Part 2.
  std::unique_ptr<VideoEncoder> (*open_encoder)(const std::string& path, double frames_per_s, int width, int height,
                                               bool lossless);
};

// The module, opened on the first call (thread-safe) from beside the running executable or, for
// the test binaries, from where the build put it. Throws std::runtime_error naming the file when it
// cannot be loaded (an incomplete installation, not bad input).
const CodecModule& Codecs();

}  // namespace hoverlab
