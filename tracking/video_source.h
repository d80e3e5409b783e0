// Video sources for tracking (DESIGN.md §2, tracking/): anything OpenCV decodes, image folders,
// and Phantom .cine files read natively. Frames are indexed exactly: frame k is the k-th frame of
// the file (0-based inside the code), never a seek by time — the classic MP4 trouble of
// digitizing tools, where a timestamp seek lands a frame early or late.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "codecs/codecs.h"  // VideoFrame

namespace hoverlab {

struct VideoInfo {
  int width = 0, height = 0;
  int frame_count = 0;
  int bit_depth = 8;
  double frame_rate_hz = 0;    // 0 when the file does not say
  long first_frame_number = 0;  // the file's own number of frame 0 (a .cine's FirstImageNo), else 0
  std::string description;     // format and codec, for messages
};

class VideoSource {
 public:
  virtual ~VideoSource() = default;
  virtual const VideoInfo& info() const = 0;
  // Frame INDEX (0 ≤ INDEX < frame_count). Throws InputError naming the file for an index out of
  // range or a frame that cannot be decoded (truncated or corrupt file).
  virtual VideoFrame Frame(int index) = 0;
  // Seconds from frame 0 (from the file's own timestamps where it has them).
  virtual double TimeOfFrameS(int index) const;
};

// Chooses by path: a folder of images, a .cine file, else OpenCV's decoders. Throws InputError
// when the path does not exist or cannot be opened.
std::unique_ptr<VideoSource> OpenVideo(const std::string& path);

// Camera CAMERA's (1-based) recording in a trial folder (DESIGN.md §4): videos/camN.* (any extension
// OpenCV or the .cine reader takes) or a frames/camN/ folder. Throws InputError naming the folder.
std::string FindTrialVideo(const std::string& trial_dir, int camera);

// 8-bit view of a frame: the top 8 significant bits (value >> (bit_depth − 8)).
std::vector<std::uint8_t> ToEightBit(const VideoFrame& frame);

}  // namespace hoverlab
