#include "tracking/video_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/input_error.h"
#include "tracking/cine_video_source.h"

namespace hoverlab {
namespace {

namespace fs = std::filesystem;

// Sequential decoding: frame k is the k-th frame the decoder returns. Going back reopens the
// file and decodes forward again, which is slow but never off by one.
class DecodedVideoSource : public VideoSource {
 public:
  explicit DecodedVideoSource(const std::string& path) : path_(path) {
    Reopen();
    info_.frame_rate_hz = decoder_->FramesPerS();
    info_.description = "video decoded by OpenCV (" + decoder_->Backend() + ")";
    // The container's frame count is a guess for many codecs: count by decoding.
    while (decoder_->Grab()) ++info_.frame_count;
    if (info_.frame_count == 0) throw InputError::In(path_, "no decodable frames (empty, truncated or not a video)");
    Reopen();
    VideoFrame first;
    std::string error;
    if (!decoder_->Read(&first, &error)) throw InputError::In(path_, "frame 0 " + error);
    info_.width = first.width;
    info_.height = first.height;
    info_.bit_depth = first.bit_depth;
    Reopen();
  }
  const VideoInfo& info() const override { return info_; }

  VideoFrame Frame(int index) override {
    if (index < 0 || index >= info_.frame_count) {
      throw InputError::In(path_, "frame " + std::to_string(index) + " is out of range 0.." +
                                      std::to_string(info_.frame_count - 1));
    }
    if (index < next_) Reopen();
    while (next_ < index) {
      if (!decoder_->Grab()) throw InputError::In(path_, "frame " + std::to_string(next_) + " cannot be decoded");
      ++next_;
    }
    VideoFrame frame;
    std::string error;
    if (!decoder_->Read(&frame, &error)) throw InputError::In(path_, "frame " + std::to_string(index) + " " + error);
    ++next_;
    return frame;
  }

 private:
  void Reopen() {
    decoder_.reset();
    decoder_ = Codecs().open_decoder(path_);
    if (!decoder_) throw InputError::In(path_, "cannot open as a video (FFmpeg)");
    next_ = 0;
  }
  std::string path_;
  std::unique_ptr<VideoDecoder> decoder_;
  VideoInfo info_;
  int next_ = 0;
};

// "frame_10.png" after "frame_9.png": digit runs compare by value.
bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit(static_cast<unsigned char>(a[i_end]))) ++i_end;
      while (j_end < b.size() && std::isdigit(static_cast<unsigned char>(b[j_end]))) ++j_end;
      const std::string na = a.substr(i, i_end - i), nb = b.substr(j, j_end - j);
      const std::string ta = na.substr(std::min(na.find_first_not_of('0'), na.size()));
      const std::string tb = nb.substr(std::min(nb.find_first_not_of('0'), nb.size()));
      if (ta.size() != tb.size()) return ta.size() < tb.size();
      if (ta != tb) return ta < tb;
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

class ImageFolderSource : public VideoSource {
 public:
  explicit ImageFolderSource(const std::string& path) : path_(path) {
    for (const auto& entry : fs::directory_iterator(path)) {
      std::string extension = entry.path().extension().string();
      std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
      if (extension == ".png" || extension == ".tif" || extension == ".tiff" || extension == ".bmp" ||
          extension == ".jpg" || extension == ".jpeg" || extension == ".pgm") {
        files_.push_back(entry.path().string());
      }
    }
    if (files_.empty()) throw InputError::In(path, "no images (.png, .tif, .bmp, .jpg, .pgm) in this folder");
    std::sort(files_.begin(), files_.end(), NaturalLess);
    const VideoFrame first = Frame(0);
    info_.width = first.width;
    info_.height = first.height;
    info_.bit_depth = first.bit_depth;
    info_.frame_count = static_cast<int>(files_.size());
    info_.description = "image folder (" + std::to_string(files_.size()) + " images in natural order)";
  }
  const VideoInfo& info() const override { return info_; }
  VideoFrame Frame(int index) override {
    if (index < 0 || index >= static_cast<int>(files_.size())) {
      throw InputError::In(path_, "frame " + std::to_string(index) + " is out of range");
    }
    VideoFrame frame;
    std::string error;
    if (!Codecs().read_image(files_[index], &frame, &error)) throw InputError::In(files_[index], error);
    if (info_.width > 0 && (frame.width != info_.width || frame.height != info_.height)) {
      throw InputError::In(files_[index], "is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                              "; the folder's first image is " + std::to_string(info_.width) + "x" +
                                              std::to_string(info_.height));
    }
    return frame;
  }

 private:
  std::string path_;
  std::vector<std::string> files_;
  VideoInfo info_;
};

}  // namespace

double VideoSource::TimeOfFrameS(int index) const {
  return info().frame_rate_hz > 0 ? index / info().frame_rate_hz : 0.0;
}

std::unique_ptr<VideoSource> OpenVideo(const std::string& path) {
  if (!fs::exists(path)) throw InputError::In(path, "does not exist");
  if (fs::is_directory(path)) return std::make_unique<ImageFolderSource>(path);
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".cine") return OpenCineVideo(path);
  return std::make_unique<DecodedVideoSource>(path);
}

std::vector<std::uint8_t> ToEightBit(const VideoFrame& frame) {
  std::vector<std::uint8_t> out(frame.pixels.size());
  const int shift = std::max(0, frame.bit_depth - 8);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint8_t>(std::min(255, frame.pixels[i] >> shift));
  return out;
}

std::string FindTrialVideo(const std::string& trial_dir, int camera) {
  namespace fs = std::filesystem;
  const fs::path trial(trial_dir);
  const std::string stem = "cam" + std::to_string(camera);
  for (const char* folder : {"videos", "frames"}) {
    const fs::path dir = trial / folder;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().stem() == stem) return entry.path().string();
    }
  }
  throw InputError::In(trial.string(), "no video for camera " + std::to_string(camera) + " (expected videos/" + stem +
                                           ".mp4, .avi, .cine, ... or frames/" + stem + "/)");
}

}  // namespace hoverlab
