// The codec module (codecs/codecs.h): OpenCV's image codecs and FFmpeg video backend, loaded by
// Codecs() on first use. Nothing here throws across the module's edge: OpenCV's exceptions become
// the functions' error results.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "codecs/codecs.h"

namespace hoverlab {
namespace {

bool FromMat(const cv::Mat& input, VideoFrame* frame, std::string* error) {
  cv::Mat grey;
  if (input.channels() == 3) {
    cv::cvtColor(input, grey, cv::COLOR_BGR2GRAY);
  } else if (input.channels() == 4) {
    cv::cvtColor(input, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = input;
  }
  if (grey.depth() != CV_8U && grey.depth() != CV_16U) {
    *error = "has an unsupported pixel type (expected 8- or 16-bit grey or colour)";
    return false;
  }
  frame->width = grey.cols;
  frame->height = grey.rows;
  frame->bit_depth = grey.depth() == CV_8U ? 8 : 16;
  frame->pixels.resize(static_cast<std::size_t>(frame->width) * frame->height);
  for (int y = 0; y < frame->height; ++y) {
    for (int x = 0; x < frame->width; ++x) {
      frame->pixels[static_cast<std::size_t>(y) * frame->width + x] =
          frame->bit_depth == 8 ? grey.at<std::uint8_t>(y, x) : grey.at<std::uint16_t>(y, x);
    }
  }
  return true;
}

class OpenCvDecoder : public VideoDecoder {
 public:
  bool Open(const std::string& path) {
    // FFmpeg only: OpenCV's other backends (GStreamer, camera drivers) probe devices and plugins
    // for a file FFmpeg refused, which is slow and leaks inside those libraries.
    return capture_.open(path, cv::CAP_FFMPEG);
  }
  bool Grab() override { return capture_.grab(); }
  bool Read(VideoFrame* frame, std::string* error) override {
    cv::Mat mat;
    if (!capture_.read(mat) || mat.empty()) {
      *error = "cannot be decoded (truncated or corrupt file?)";
      return false;
    }
    return FromMat(mat, frame, error);
  }
  double FramesPerS() const override { return capture_.get(cv::CAP_PROP_FPS); }
  std::string Backend() const override { return capture_.getBackendName(); }

 private:
  cv::VideoCapture capture_;
};

std::unique_ptr<VideoDecoder> OpenDecoder(const std::string& path) {
  auto decoder = std::make_unique<OpenCvDecoder>();
  if (!decoder->Open(path)) return nullptr;
  return decoder;
}

bool ReadImage(const std::string& path, VideoFrame* frame, std::string* error) {
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    *error = std::string("cannot be read as an image: ") + e.what();
    return false;
  }
  if (mat.empty()) {
    *error = "cannot be read as an image";
    return false;
  }
  return FromMat(mat, frame, error);
}

bool WriteImage(const std::string& path, int width, int height, const std::uint8_t* grey_pixels, std::string* error) {
  const cv::Mat mat(height, width, CV_8UC1, const_cast<std::uint8_t*>(grey_pixels));
  try {
    if (cv::imwrite(path, mat)) return true;
    *error = "cannot write the image";
  } catch (const cv::Exception& e) {
    *error = std::string("cannot write the image: ") + e.what();
  }
  return false;
}

class OpenCvEncoder : public VideoEncoder {
 public:
  OpenCvEncoder(int width, int height) : width_(width), height_(height) {}
  bool Open(const std::string& path, double frames_per_s, bool lossless) {
    const int fourcc = lossless ? cv::VideoWriter::fourcc('F', 'F', 'V', '1') : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    writer_.open(path, cv::CAP_FFMPEG, fourcc, frames_per_s, cv::Size(width_, height_), false);
    return writer_.isOpened();
  }
  void Write(const std::uint8_t* grey_pixels) override {
    writer_.write(cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(grey_pixels)));
  }
  void Close() override { writer_.release(); }

 private:
  int width_, height_;
  cv::VideoWriter writer_;
};

std::unique_ptr<VideoEncoder> OpenEncoder(const std::string& path, double frames_per_s, int width, int height,
                                          bool lossless) {
  auto encoder = std::make_unique<OpenCvEncoder>(width, height);
  if (!encoder->Open(path, frames_per_s, lossless)) return nullptr;
  return encoder;
}

}  // namespace
}  // namespace hoverlab

extern "C" const hoverlab::CodecModule* hoverlab_codec_module() {
  static const hoverlab::CodecModule module{hoverlab::OpenDecoder, hoverlab::ReadImage, hoverlab::WriteImage,
                                            hoverlab::OpenEncoder};
  return &module;
}
