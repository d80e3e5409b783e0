// Phantom .cine files read natively (DESIGN.md §2, tracking/): grey 8-bit, 16-bit (RealBPP
// significant bits) and 10-bit packed "P10" cines, as Vision Research's Phantom cameras and PCC
// write them, and the simpler files dicengine/hypercine writes. The format and its sources are
// described at the top of cine_video_source.cpp.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tracking/video_source.h"

namespace hoverlab {

// The header fields a reader needs, as the file states them (for messages and tests).
struct CineHeaderFields {
  bool hypercine_layout = false;  // Type 0 and no SETUP: hypercine's writer (no annotations)
  int compression = 0;            // CINEFILEHEADER.Compression (0: grey or interpolated)
  int version = 0;
  long first_movie_image = 0;     // first image number recorded in camera memory
  long total_image_count = 0;     // images recorded in camera memory
  long first_image_no = 0;        // image number of the file's first image (trigger = 0)
  long image_count = 0;           // images in this file
  int bi_width = 0, bi_height = 0;  // biHeight < 0: rows stored top-down
  int bi_bit_count = 0;           // 8 or 16 (P10 files say 16)
  long bi_compression = 0;        // 0: BI_RGB (uncompressed), 256: BI_PACKED (P10)
  long bi_size_image = 0;         // bytes of one image
  long bi_clr_important = 0;      // 2^RealBPP in Phantom files
  int setup_length = 0;           // SETUP.Length, 0 without a SETUP
  long setup_frame_rate_hz = 0;   // SETUP.FrameRate (FrameRate16 in files too old for it)
  int real_bpp = 0;               // SETUP.RealBPP: significant bits as stored (0 when absent)
  bool has_timestamps = false;    // a time-only block (type 1002) gives each image's time
};

class CineVideoSource : public VideoSource {
 public:
  // Reads and checks the headers, the SETUP, the tagged blocks and the image-offset table. Throws
  // InputError naming PATH when the file cannot be opened, is truncated or corrupt, or uses a
  // format this reader does not decode (colour, JPEG, 12-bit packed).
  explicit CineVideoSource(const std::string& path);

  const VideoInfo& info() const override { return info_; }
  const CineHeaderFields& header() const { return header_; }

  // Linear grey values, top row first: 8-bit as stored, 16-bit with RealBPP significant bits,
  // P10 through Vision Research's 10-to-12-bit table (bit_depth 12).
  VideoFrame Frame(int index) override;

  // The values as stored: for P10 the 10-bit codes before the table (bit_depth 10), which is
  // what hypercine scales to 8 bits; for the other formats the same as Frame().
  VideoFrame StoredFrame(int index);

  // From the time-only block where the file has one, else from the frame rate.
  double TimeOfFrameS(int index) const override;

  // The file's own number of image INDEX (FirstImageNo + INDEX).
  long ImageNumber(int index) const { return header_.first_image_no + index; }

 private:
  enum class PixelFormat { kGrey8, kGrey16, kPacked10 };

  void ReadHeaders();
  void ReadSetup();
  void ReadTaggedBlocks(std::uint64_t begin, std::uint64_t end);
  void ReadImageOffsets(std::uint64_t table_offset);
  void DeriveInfo();
  VideoFrame Decode(int index, bool apply_table);
  void CheckIndex(int index) const;
  std::vector<std::uint8_t> ReadBytes(std::uint64_t offset, std::uint64_t count, const std::string& what);
  [[noreturn]] void Fail(const std::string& what) const;
  std::string FrameName(int index) const;

  std::string path_;
  std::ifstream file_;
  std::uint64_t file_size_ = 0;
  CineHeaderFields header_;
  VideoInfo info_;
  PixelFormat format_ = PixelFormat::kGrey8;
  bool bottom_up_ = true;
  std::uint64_t row_stride_ = 0;     // bytes per stored row (8- and 16-bit formats)
  std::uint64_t image_bytes_ = 0;    // bytes one image's pixels take
  std::uint32_t off_setup_ = 0;
  std::vector<std::int64_t> image_offsets_;
  std::vector<std::uint64_t> timestamps_;  // TIME64 per image: seconds << 32 | fractions
};

// For OpenVideo: the .cine reader as a VideoSource.
std::unique_ptr<VideoSource> OpenCineVideo(const std::string& path);

}  // namespace hoverlab
