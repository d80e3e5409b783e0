#include "tracking/cine_video_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

// ---------------------------------------------------------------------------------------------
// Real camera files (../shared/data/cine, see its PROVENANCE.md); tests skip when absent.

std::string Sample(const std::string& relative) {
  const std::string path = std::string(HOVERLAB_SHARED_DATA_DIR) + "/cine/" + relative;
  return std::filesystem::exists(path) ? path : std::string();
}

#define SAMPLE_OR_SKIP(var, relative)                                          \
  const std::string var = Sample(relative);                                    \
  if (var.empty()) GTEST_SKIP() << "sample " << relative << " is absent (see shared/data/cine/PROVENANCE.md)"

cv::Mat Reference(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(image.empty()) << path;
  return image;
}

// Largest |ours - reference| over the image; -1 when the geometry differs.
int MaxDifference(const std::vector<int>& ours, int width, int height, const cv::Mat& reference) {
  if (reference.cols != width || reference.rows != height || ours.size() != static_cast<std::size_t>(width) * height) return -1;
  int worst = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      worst = std::max(worst, std::abs(ours[static_cast<std::size_t>(y) * width + x] - reference.at<std::uint8_t>(y, x)));
    }
  }
  return worst;
}

double Correlation(const std::vector<int>& ours, const cv::Mat& reference) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = static_cast<double>(ours.size());
  for (int y = 0; y < reference.rows; ++y) {
    for (int x = 0; x < reference.cols; ++x) {
      const double a = ours[static_cast<std::size_t>(y) * reference.cols + x], b = reference.at<std::uint8_t>(y, x);
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
    }
  }
  return (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
}

// Spearman's: the correlation of the ranks (ties share their mean rank), for images that should
// agree up to a monotone change of levels.
std::vector<int> Ranks(const std::vector<int>& values) {
  std::vector<std::size_t> order(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<int> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = static_cast<int>(i + j);  // twice the mean rank
    i = j;
  }
  return ranks;
}

double RankCorrelation(const std::vector<int>& ours, const cv::Mat& reference) {
  std::vector<int> theirs(ours.size());
  for (int y = 0; y < reference.rows; ++y) {
    for (int x = 0; x < reference.cols; ++x) theirs[static_cast<std::size_t>(y) * reference.cols + x] = reference.at<std::uint8_t>(y, x);
  }
  const std::vector<int> a = Ranks(ours), b = Ranks(theirs);
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa += a[i], sb += b[i], saa += 1.0 * a[i] * a[i], sbb += 1.0 * b[i] * b[i], sab += 1.0 * a[i] * b[i];
  }
  return (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
}

std::vector<int> Map(const VideoFrame& frame, const std::function<int(int)>& to_eight_bit) {
  std::vector<int> out(frame.pixels.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = to_eight_bit(frame.pixels[i]);
  return out;
}

std::vector<int> EightBit(const VideoFrame& frame) {
  const std::vector<std::uint8_t> bytes = ToEightBit(frame);
  return {bytes.begin(), bytes.end()};
}

std::vector<int> FlippedRows(const std::vector<int>& image, int width, int height) {
  std::vector<int> out(image.size());
  for (int y = 0; y < height; ++y) {
    std::copy_n(image.begin() + static_cast<std::ptrdiff_t>(height - 1 - y) * width, width,
                out.begin() + static_cast<std::ptrdiff_t>(y) * width);
  }
  return out;
}

// Pixels that differ between two frames of the same source.
long DifferingPixels(const VideoFrame& a, const VideoFrame& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

// Every frame decodes, has the stated geometry, stays within its bit depth and differs from the
// next one in more than MIN_DIFFERING pixels (a reader that returned one image twice would not).
void ExpectEveryFrameDecodesAndDiffers(CineVideoSource& video, long min_differing) {
  const VideoInfo& info = video.info();
  VideoFrame previous;
  for (int k = 0; k < info.frame_count; ++k) {
    const VideoFrame frame = video.Frame(k);
    ASSERT_EQ(frame.width, info.width);
    ASSERT_EQ(frame.height, info.height);
    ASSERT_EQ(frame.pixels.size(), static_cast<std::size_t>(info.width) * info.height);
    ASSERT_EQ(frame.bit_depth, info.bit_depth);
    const int top = *std::max_element(frame.pixels.begin(), frame.pixels.end());
    EXPECT_LT(top, 1 << info.bit_depth) << "frame " << k;
    if (k > 0) {
      EXPECT_GT(DifferingPixels(frame, previous), min_differing) << "frame " << k;
    }
    previous = frame;
  }
}

// hypercine's example_8bpp.cine, written by its own HyperCine::write_frame: Type 0, no SETUP, no
// annotations, 8-bit rows stored bottom-up. The reference is "frame_11", but hypercine's test
// makes it from data(10): image number 10, the 11th and last image (the file numbers them 0-10).
TEST(CineVideoSource, EightBitFileEqualsHypercineReference) {
  SAMPLE_OR_SKIP(path, "hypercine/example_8bpp.cine");
  CineVideoSource video(path);
  const VideoInfo& info = video.info();
  EXPECT_TRUE(video.header().hypercine_layout);
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 128);
  EXPECT_EQ(info.frame_count, 11);
  EXPECT_EQ(info.first_frame_number, 0);
  EXPECT_EQ(info.bit_depth, 8);
  EXPECT_EQ(info.frame_rate_hz, 0.0);  // no SETUP: the file does not say
  const cv::Mat reference = Reference(Sample("hypercine/example_8bpp_frame_11.tiff"));
  const VideoFrame frame = video.Frame(10);
  const std::vector<int> ours = EightBit(frame);
  // 8-bit data needs no mapping: identical, pixel for pixel.
  EXPECT_EQ(MaxDifference(ours, frame.width, frame.height, reference), 0);
  // The orientation is what makes it so: read top-down, the same bytes differ by 87 levels.
  EXPECT_GT(MaxDifference(FlippedRows(ours, frame.width, frame.height), frame.width, frame.height, reference), 50);
  EXPECT_EQ(video.StoredFrame(10).pixels, frame.pixels);
  // One picture under different captions (hypercine's test writes "image_0.png" ... on it): the
  // captions change 86 to 1815 pixels between neighbours.
  ExpectEveryFrameDecodesAndDiffers(video, 50);
}

// A Phantom v7's 16-bit cine with 12 significant bits, bottom-up rows, images 238292-238297.
TEST(CineVideoSource, SixteenBitFileEqualsHypercineReference) {
  SAMPLE_OR_SKIP(path, "hypercine/phantom_v7_raw_16bpp.cine");
  CineVideoSource video(path);
  const VideoInfo& info = video.info();
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 128);
  EXPECT_EQ(info.frame_count, 6);
  EXPECT_EQ(info.first_frame_number, 238292);
  EXPECT_EQ(video.header().first_movie_image, 237767);
  EXPECT_EQ(video.header().total_image_count, 824);
  EXPECT_EQ(video.header().real_bpp, 12);
  EXPECT_EQ(info.bit_depth, 12);
  EXPECT_EQ(info.frame_rate_hz, 80.0);  // SETUP.FrameRate; hypercine's test asserts 80 too
  EXPECT_TRUE(video.header().has_timestamps);
  // 12.5 ms apart by the camera's clock, whose stamps scatter by 0.2 us here.
  EXPECT_NEAR(video.TimeOfFrameS(5), 5 * 0.0125, 2e-6);

  const cv::Mat reference = Reference(Sample("hypercine/phantom_v7_raw_16bpp_frame_238292.tiff"));
  const VideoFrame frame = video.Frame(238292 - 238292);
  // hypercine made the reference by value * 255 / (biClrImportant - 1), truncated: reproduced
  // exactly, which pins the frame position, the annotation skip and the bottom-up rows.
  const std::vector<int> hypercine_scale = Map(frame, [](int v) { return static_cast<int>(static_cast<float>(v) * 255.0f / 4095.0f); });
  EXPECT_EQ(MaxDifference(hypercine_scale, frame.width, frame.height, reference), 0);
  // The project's 8-bit view keeps the top 8 of the 12 bits (v >> 4): one level at most apart
  // from a 255/4095 scale, as measured (1).
  EXPECT_LE(MaxDifference(EightBit(frame), frame.width, frame.height, reference), 1);
  EXPECT_GT(MaxDifference(FlippedRows(hypercine_scale, frame.width, frame.height), frame.width, frame.height, reference), 20);
  // Sensor noise changes 98 % of the pixels between two exposures here: half is a safe floor.
  ExpectEveryFrameDecodesAndDiffers(video, 128 * 256 / 2);
}

// Ten-bit packed "P10" (biCompression 256, RealBPP 10), images 60-65, 100 fps, rows top-down.
TEST(CineVideoSource, PackedFileEqualsHypercineReference) {
  SAMPLE_OR_SKIP(path, "hypercine/packed_12bpp.cine");
  CineVideoSource video(path);
  const VideoInfo& info = video.info();
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 128);
  EXPECT_EQ(info.frame_count, 6);
  EXPECT_EQ(info.first_frame_number, 60);
  EXPECT_EQ(video.header().bi_compression, 256);
  EXPECT_EQ(video.header().real_bpp, 10);
  EXPECT_EQ(info.bit_depth, 12);  // the codes are linearised to the sensor's 12 bits
  EXPECT_EQ(info.frame_rate_hz, 100.0);
  EXPECT_NEAR(video.TimeOfFrameS(5), 0.05, 2e-6);

  const cv::Mat reference = Reference(Sample("hypercine/packed_12bpp_frame_60.tiff"));
  const VideoFrame codes = video.StoredFrame(60 - 60);
  ASSERT_EQ(codes.bit_depth, 10);
  // hypercine's reference is the 10-bit codes scaled linearly, round(code * 255 / 1023) (its
  // lin_10bit_to_8bit table), not through the companding table: reproduced exactly, which pins
  // the bit order of the 5-byte groups and the top-down rows.
  const std::vector<int> linear = Map(codes, [](int v) { return static_cast<int>(std::lround(v * 255.0 / 1023.0)); });
  EXPECT_EQ(MaxDifference(linear, codes.width, codes.height, reference), 0);
  EXPECT_LE(MaxDifference(EightBit(codes), codes.width, codes.height, reference), 1);  // top 8 of 10 bits
  // Bottom-up, as biHeight > 0 would suggest for an uncompressed file, is far off (109 levels).
  EXPECT_GT(MaxDifference(FlippedRows(linear, codes.width, codes.height), codes.width, codes.height, reference), 50);

  // Frame() maps each code through Vision Research's table: one 12-bit value per code, rising
  // with the code, with the table's printed values where this image has those codes.
  const VideoFrame frame = video.Frame(0);
  ASSERT_EQ(frame.pixels.size(), codes.pixels.size());
  std::map<int, int> table;
  for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
    const auto [it, fresh] = table.emplace(codes.pixels[i], frame.pixels[i]);
    ASSERT_EQ(it->second, frame.pixels[i]) << "code " << codes.pixels[i] << " gave two values";
  }
  int last = -1;
  for (const auto& [code, value] : table) {
    EXPECT_GE(value, last) << "code " << code;
    last = value;
  }
  const std::map<int, int> printed = {{0, 2}, {2, 6}, {64, 64}, {100, 98}, {160, 156}, {300, 374}};
  for (const auto& [code, value] : printed) {
    if (table.count(code)) {
      EXPECT_EQ(table[code], value) << "code " << code;
    }
  }
  // Its 8-bit view is the reference bent by the table's convex curve: the same geometry and
  // orientation, not the same levels, so the linear correlation is only 0.972. The curve keeps
  // the order of the levels, and the rank correlation shows it: measured 0.99.
  const std::vector<int> ours = EightBit(frame);
  EXPECT_GT(Correlation(ours, reference), 0.95);
  EXPECT_GT(RankCorrelation(ours, reference), 0.99);
  // Noise changes nearly every code (97-99 %).
  ExpectEveryFrameDecodesAndDiffers(video, 128 * 256 / 2);
}

// PCC 3.3.781, recorded at 90 kfps and saved with decimation 10 (pims's test says so): SETUP
// keeps FrameRate 90000 while the timestamps are 1/9000 s apart.
TEST(CineVideoSource, PimsFileFromPcc781) {
  SAMPLE_OR_SKIP(path, "pims/cine_781.cine");
  CineVideoSource video(path);
  const VideoInfo& info = video.info();
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 256);
  EXPECT_EQ(info.frame_count, 15);
  EXPECT_EQ(info.first_frame_number, -5417);
  EXPECT_EQ(video.ImageNumber(14), -5403);
  EXPECT_EQ(video.header().first_movie_image, -698036);
  EXPECT_EQ(video.header().total_image_count, 698037);
  EXPECT_EQ(video.header().setup_length, 10412);
  EXPECT_EQ(video.header().setup_frame_rate_hz, 90000);
  EXPECT_EQ(video.header().real_bpp, 12);
  EXPECT_EQ(info.bit_depth, 12);
  EXPECT_EQ(info.frame_rate_hz, 9000.0);
  // The camera clock runs 0.04 % fast of the nominal 9000 fps over these 14 intervals.
  EXPECT_NEAR(video.TimeOfFrameS(14) / (14.0 / 9000.0), 1.0, 1e-3);
  // 91-92 % of the pixels change between neighbours.
  ExpectEveryFrameDecodesAndDiffers(video, 256 * 256 / 2);
}

// A 2008 file with the shorter SETUP of its time (Length 5692: RealBPP present, WhiteLevel not).
TEST(CineVideoSource, PimsLegacyFile) {
  SAMPLE_OR_SKIP(path, "pims/cine_legacy.cine");
  CineVideoSource video(path);
  const VideoInfo& info = video.info();
  EXPECT_EQ(info.width, 128);
  EXPECT_EQ(info.height, 128);
  EXPECT_EQ(info.frame_count, 97);  // pims's test asserts 97
  EXPECT_EQ(info.first_frame_number, -7722);
  EXPECT_EQ(video.header().total_image_count, 149028);
  EXPECT_EQ(video.header().setup_length, 5692);
  EXPECT_EQ(video.header().real_bpp, 14);
  EXPECT_EQ(info.bit_depth, 14);
  EXPECT_EQ(info.frame_rate_hz, 35087.0);
  EXPECT_NEAR(video.TimeOfFrameS(96) / (96.0 / 35087.0), 1.0, 1e-3);
  // Large black and saturated areas hold still: 7 % (1141 pixels) change at least.
  ExpectEveryFrameDecodesAndDiffers(video, 128 * 128 / 20);
}

// Copies of a real file cut short anywhere from the header to the last pixel: InputError, never a
// crash (these tests run under AddressSanitizer), and every frame before the cut still decodes.
TEST(CineVideoSource, TruncatedCopiesOfARealFileGiveInputError) {
  SAMPLE_OR_SKIP(path, "hypercine/packed_12bpp.cine");
  const std::string bytes = testing::ReadText(path);
  testing::TempDir dir;
  for (const std::size_t keep : {std::size_t{0}, std::size_t{30}, std::size_t{60}, std::size_t{5000}, std::size_t{10500},
                                 std::size_t{10640}, std::size_t{10664}, std::size_t{60000}, bytes.size() - 1}) {
    const std::string cut = dir.Write("cut.cine", bytes.substr(0, keep));
    try {
      CineVideoSource video(cut);
      int decoded = 0;
      for (int k = 0; k < video.info().frame_count; ++k, ++decoded) {
        try {
          video.Frame(k);
        } catch (const InputError& error) {
          EXPECT_NE(std::string(error.what()).find("runs past the end of the file"), std::string::npos) << error.what();
          break;
        }
      }
      EXPECT_LT(decoded, video.info().frame_count) << "a copy cut to " << keep << " bytes decoded in full";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(cut), std::string::npos) << error.what();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Synthetic files, written here byte by byte, so that every branch is tested without samples.

void Put(std::string& b, std::size_t at, std::uint64_t value, int bytes) {
  if (b.size() < at + bytes) b.resize(at + bytes, '\0');
  for (int i = 0; i < bytes; ++i) b[at + i] = static_cast<char>((value >> (8 * i)) & 0xFF);
}

struct SyntheticCine {
  int width = 7, height = 3;
  int bit_count = 16;
  std::uint32_t bi_compression = 0;
  int real_bpp = 12;
  bool top_down = false;
  std::int32_t first_image_no = -3;
  std::uint32_t frame_rate = 1000;
  double stamp_rate = 1000;  // 0: no time-only block
  int frames = 4;

  static constexpr std::size_t kSetup = 84, kSetupLength = 1000;

  std::uint16_t Value(int k, int x, int y) const {
    const int limit = bi_compression == 256 ? 1024 : 1 << (bit_count == 8 ? 8 : real_bpp);
    return static_cast<std::uint16_t>((k * 977 + y * 131 + x * 37 + (x * y) % 5) % limit);
  }
  std::size_t ImageBytes() const {
    if (bi_compression == 256) return (static_cast<std::size_t>(width) * height * 10 + 7) / 8;
    return static_cast<std::size_t>(width) * height * (bit_count / 8);
  }
  std::size_t TableAt() const { return kSetup + kSetupLength + (stamp_rate > 0 ? 8 + 8 * frames : 0); }

  std::string Bytes() const {
    std::string b;
    b += "CI";
    Put(b, 2, 44, 2);
    Put(b, 4, 0, 2);
    Put(b, 6, 1, 2);
    Put(b, 8, static_cast<std::uint32_t>(first_image_no - 100), 4);
    Put(b, 12, 500, 4);
    Put(b, 16, static_cast<std::uint32_t>(first_image_no), 4);
    Put(b, 20, static_cast<std::uint64_t>(frames), 4);
    Put(b, 24, 44, 4);
    Put(b, 28, kSetup, 4);
    Put(b, 32, TableAt(), 4);
    Put(b, 36, 0, 8);
    Put(b, 44, 40, 4);
    Put(b, 48, static_cast<std::uint32_t>(width), 4);
    Put(b, 52, static_cast<std::uint32_t>(top_down ? -height : height), 4);
    Put(b, 56, 1, 2);
    Put(b, 58, static_cast<std::uint64_t>(bit_count), 2);
    Put(b, 60, bi_compression, 4);
    Put(b, 64, ImageBytes(), 4);
    Put(b, 80, std::uint64_t{1} << (bit_count == 8 ? 8 : real_bpp), 4);
    Put(b, kSetup + 0, std::min<std::uint32_t>(frame_rate, 65535), 2);
    Put(b, kSetup + 140, 'S', 1);
    Put(b, kSetup + 141, 'T', 1);
    Put(b, kSetup + 142, kSetupLength, 2);
    Put(b, kSetup + 768, frame_rate, 4);
    Put(b, kSetup + 808, 0, 4);
    Put(b, kSetup + 896, static_cast<std::uint64_t>(real_bpp), 4);
    Put(b, kSetup + kSetupLength - 1, 0, 1);
    if (stamp_rate > 0) {
      const std::size_t at = kSetup + kSetupLength;
      Put(b, at, 8 + 8 * static_cast<std::uint64_t>(frames), 4);
      Put(b, at + 4, 1002, 2);
      Put(b, at + 6, 0, 2);
      for (int k = 0; k < frames; ++k) {
        const auto ticks = (std::uint64_t{1600000000} << 32) + static_cast<std::uint64_t>(std::llround(k * 4294967296.0 / stamp_rate));
        Put(b, at + 8 + 8 * static_cast<std::size_t>(k), ticks, 8);
      }
    }
    // Images stored last-first with annotations of different sizes: only the offset table and
    // AnnotationSize can find them.
    std::size_t at = TableAt() + 8 * static_cast<std::size_t>(frames);
    for (int k = frames - 1; k >= 0; --k) {
      Put(b, TableAt() + 8 * static_cast<std::size_t>(k), at, 8);
      const std::size_t annotation = 8 + 4 * static_cast<std::size_t>(k);
      Put(b, at, annotation, 4);
      for (std::size_t i = 4; i + 4 < annotation; ++i) b.push_back(static_cast<char>(0xA5));
      Put(b, at + annotation - 4, ImageBytes(), 4);
      std::string pixels(ImageBytes(), '\0');
      if (bi_compression == 256) {
        for (int i = 0; i < width * height; ++i) {
          const int code = Value(k, i % width, i / width);
          for (int bit = 0; bit < 10; ++bit) {
            if (code & (1 << (9 - bit))) pixels[static_cast<std::size_t>(10 * i + bit) / 8] |= static_cast<char>(0x80 >> ((10 * i + bit) % 8));
          }
        }
      } else {
        for (int y = 0; y < height; ++y) {
          const int stored_row = top_down ? y : height - 1 - y;
          for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(stored_row * width + x) * (bit_count / 8);
            pixels[i] = static_cast<char>(Value(k, x, y) & 0xFF);
            if (bit_count == 16) pixels[i + 1] = static_cast<char>(Value(k, x, y) >> 8);
          }
        }
      }
      b.resize(at + annotation);
      b += pixels;
      at = b.size();
    }
    return b;
  }
};

void ExpectPixels(CineVideoSource& video, const SyntheticCine& cine, bool stored) {
  for (int k = 0; k < cine.frames; ++k) {
    const VideoFrame frame = stored ? video.StoredFrame(k) : video.Frame(k);
    for (int y = 0; y < cine.height; ++y) {
      for (int x = 0; x < cine.width; ++x) ASSERT_EQ(frame.at(x, y), cine.Value(k, x, y)) << "frame " << k << " at " << x << "," << y;
    }
  }
}

TEST(CineVideoSource, SyntheticSixteenBitBottomUpWithAnnotations) {
  testing::TempDir dir;
  const SyntheticCine cine;
  CineVideoSource video(dir.Write("a.cine", cine.Bytes()));
  EXPECT_EQ(video.info().width, 7);
  EXPECT_EQ(video.info().height, 3);
  EXPECT_EQ(video.info().frame_count, 4);
  EXPECT_EQ(video.info().first_frame_number, -3);
  EXPECT_EQ(video.info().bit_depth, 12);
  EXPECT_EQ(video.info().frame_rate_hz, 1000.0);
  EXPECT_NEAR(video.TimeOfFrameS(3), 0.003, 1e-9);  // stamps are exact to 2^-32 s, flags cleared
  ExpectPixels(video, cine, false);
  EXPECT_THROW(video.Frame(4), InputError);
  EXPECT_THROW(video.Frame(-1), InputError);
  EXPECT_THROW(video.TimeOfFrameS(4), InputError);
  const auto opened = OpenCineVideo(dir.File("a.cine"));
  EXPECT_EQ(opened->info().frame_count, 4);
}

TEST(CineVideoSource, SyntheticEightBitTopDown) {
  testing::TempDir dir;
  SyntheticCine cine;
  cine.bit_count = 8;
  cine.real_bpp = 8;
  cine.top_down = true;  // negative biHeight
  CineVideoSource video(dir.Write("a.cine", cine.Bytes()));
  EXPECT_EQ(video.info().height, 3);
  EXPECT_EQ(video.info().bit_depth, 8);
  ExpectPixels(video, cine, false);
}

TEST(CineVideoSource, SyntheticPackedCodesAndTable) {
  testing::TempDir dir;
  SyntheticCine cine;
  cine.bi_compression = 256;
  cine.real_bpp = 10;
  cine.width = 7;  // 21 pixels: the last 5-byte group is incomplete
  CineVideoSource video(dir.Write("a.cine", cine.Bytes()));
  EXPECT_EQ(video.info().bit_depth, 12);
  ExpectPixels(video, cine, true);

  // Every code once, to check the table's printed ends and its knee at the sensor's white.
  SyntheticCine ramp = cine;
  ramp.width = 32;
  ramp.height = 32;
  ramp.frames = 1;
  std::string bytes = ramp.Bytes();
  const std::size_t pixels_at = ramp.TableAt() + 8 + 8;  // one image, annotation 8 bytes
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(pixels_at), bytes.end(), '\0');
  for (int code = 0; code < 1024; ++code) {
    for (int bit = 0; bit < 10; ++bit) {
      if (code & (1 << (9 - bit))) bytes[pixels_at + static_cast<std::size_t>(10 * code + bit) / 8] |= static_cast<char>(0x80 >> ((10 * code + bit) % 8));
    }
  }
  CineVideoSource all(dir.Write("ramp.cine", bytes));
  const VideoFrame codes = all.StoredFrame(0), linear = all.Frame(0);
  for (int code = 0; code < 1024; ++code) ASSERT_EQ(codes.pixels[static_cast<std::size_t>(code)], code);
  EXPECT_EQ(linear.pixels[0], 2);        // Appendix 1 starts at 2 ...
  EXPECT_EQ(linear.pixels[64], 64);      // ... meets the black level 64 of 12-bit files at code 64 ...
  EXPECT_EQ(linear.pixels[1014], 4064);  // ... maps P10's white 1014 to the 12-bit white 4064 ...
  EXPECT_EQ(linear.pixels[1015], 4095);  // ... and saturates above it.
  EXPECT_EQ(linear.pixels[1023], 4095);
  for (int code = 1; code < 1024; ++code) ASSERT_GE(linear.pixels[static_cast<std::size_t>(code)], linear.pixels[static_cast<std::size_t>(code) - 1]);
}

TEST(CineVideoSource, FrameRateFollowsADecimatedSave) {
  testing::TempDir dir;
  SyntheticCine decimated;
  decimated.frame_rate = 10000;  // recorded at 10 kfps, every 10th image saved
  EXPECT_EQ(CineVideoSource(dir.Write("a.cine", decimated.Bytes())).info().frame_rate_hz, 1000.0);
  SyntheticCine odd = decimated;
  odd.stamp_rate = 1234;  // 8.1 images per stamp interval: no decimation explains it, the stamps win
  // (to 1e-3 Hz: stamps keep 2^-30 s once the two flag bits are cleared, 1 ns in 2.4 ms here).
  EXPECT_NEAR(CineVideoSource(dir.Write("b.cine", odd.Bytes())).info().frame_rate_hz, 1234.0, 1e-3);
  SyntheticCine unstamped = decimated;
  unstamped.stamp_rate = 0;
  CineVideoSource plain(dir.Write("c.cine", unstamped.Bytes()));
  EXPECT_FALSE(plain.header().has_timestamps);
  EXPECT_EQ(plain.info().frame_rate_hz, 10000.0);
  EXPECT_NEAR(plain.TimeOfFrameS(3), 3e-4, 1e-12);
  ExpectPixels(plain, unstamped, false);
}

// Opens the file and decodes everything; the InputError it must throw names the file and WHAT.
void ExpectInputError(const std::string& path, const std::string& what) {
  try {
    CineVideoSource video(path);
    for (int k = 0; k < video.info().frame_count; ++k) {
      video.Frame(k);
      video.TimeOfFrameS(k);
    }
    ADD_FAILURE() << "no InputError for " << what;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

std::uint64_t ImageOffset(const std::string& b, std::size_t table, int k) {
  std::uint64_t offset = 0;
  for (int i = 0; i < 8; ++i) {
    offset |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[table + 8 * static_cast<std::size_t>(k) + i])) << (8 * i);
  }
  return offset;
}

TEST(CineVideoSource, CorruptFilesGiveInputErrorNamingTheProblem) {
  testing::TempDir dir;
  SyntheticCine stamped, unstamped;
  unstamped.stamp_rate = 0;
  constexpr std::size_t kSetup = SyntheticCine::kSetup, kBlock = SyntheticCine::kSetup + SyntheticCine::kSetupLength;
  struct Case {
    std::string what;  // a phrase the message must hold
    const SyntheticCine* cine;
    std::function<void(std::string&, std::size_t table)> corrupt;
  };
  const std::vector<Case> cases = {
      {"not \"CI\"", &stamped, [](std::string& b, std::size_t) { b[0] = 'X'; }},
      {"Headersize 2", &stamped, [](std::string& b, std::size_t) { Put(b, 2, 2, 2); }},
      {"Compression 1", &stamped, [](std::string& b, std::size_t) { Put(b, 4, 1, 2); }},
      {"ImageCount is 0", &stamped, [](std::string& b, std::size_t) { Put(b, 20, 0, 4); }},
      {"the image-offset table (100000 entries)", &unstamped, [](std::string& b, std::size_t) { Put(b, 20, 100000, 4); }},
      {"4 timestamps for 100000 images", &stamped, [](std::string& b, std::size_t) { Put(b, 20, 100000, 4); }},
      // Blocks are read up to OffImageOffsets, so a wild one finds no block end inside the file.
      {"runs past the end of the file", &unstamped, [](std::string& b, std::size_t) { Put(b, 32, 0xFFFFFFF0u, 4); }},
      {"the BITMAPINFOHEADER", &stamped, [](std::string& b, std::size_t) { Put(b, 24, 0xFFFFFF00u, 4); }},
      {"image size 0x3", &stamped, [](std::string& b, std::size_t) { Put(b, 48, 0, 4); }},
      {"image size 7x-2147483648", &stamped, [](std::string& b, std::size_t) { Put(b, 52, 0x80000000u, 4); }},
      {"biCompression 0 with biBitCount 12", &stamped, [](std::string& b, std::size_t) { Put(b, 58, 12, 2); }},
      {"12-bit packed", &stamped, [](std::string& b, std::size_t) { Put(b, 60, 1024, 4); }},
      {"biSizeImage 41", &stamped, [](std::string& b, std::size_t) { Put(b, 64, 41, 4); }},
      {"\"ST\" mark", &stamped, [](std::string& b, std::size_t) { b[kSetup + 140] = 'X'; }},
      {"SETUP.Length 10", &stamped, [](std::string& b, std::size_t) { Put(b, kSetup + 142, 10, 2); }},
      {"the SETUP block (65535 bytes", &stamped, [](std::string& b, std::size_t) { Put(b, kSetup + 142, 65535, 2); }},
      {"SETUP.CFA 3", &stamped, [](std::string& b, std::size_t) { Put(b, kSetup + 808, 3, 4); }},
      {"BlockSize 0", &stamped, [](std::string& b, std::size_t) { Put(b, kBlock, 0, 4); }},
      {"runs into the image-offset table", &stamped, [](std::string& b, std::size_t) { Put(b, kBlock, 4000, 4); }},
      // A time block of one stamp, then an exposure block (1003) filling the rest.
      {"holds 1 timestamps for 4 images", &stamped, [](std::string& b, std::size_t) {
         Put(b, kBlock, 16, 4);
         Put(b, kBlock + 16, 24, 4);
         Put(b, kBlock + 20, 1003, 2);
       }},
      {"puts frame 1 (image -2) at byte -8", &stamped, [](std::string& b, std::size_t table) { Put(b, table + 8, static_cast<std::uint64_t>(-8), 8); }},
      {"outside the file", &stamped, [](std::string& b, std::size_t table) { Put(b, table + 16, b.size() + 100, 8); }},
      {"frame 2 (image -1): AnnotationSize 4", &stamped, [](std::string& b, std::size_t table) { Put(b, ImageOffset(b, table, 2), 4, 4); }},
      {"frame 0 (image -3)'s annotation", &stamped, [](std::string& b, std::size_t table) { Put(b, ImageOffset(b, table, 0), 0xFFFFFFF0u, 4); }},
      // Frame 1's annotation is 12 bytes, so its ImageSize sits at +8.
      {"ImageSize 3", &stamped, [](std::string& b, std::size_t table) { Put(b, ImageOffset(b, table, 1) + 8, 3, 4); }},
      // Images are stored last-first: frame 0's pixels end the file.
      {"frame 0 (image -3)'s pixels", &stamped, [](std::string& b, std::size_t) { b.resize(b.size() - 1); }},
  };
  for (const Case& c : cases) {
    std::string bytes = c.cine->Bytes();
    c.corrupt(bytes, c.cine->TableAt());
    SCOPED_TRACE(c.what);
    ExpectInputError(dir.Write("bad.cine", bytes), c.what);
  }
  ExpectInputError(dir.File("missing.cine"), "cannot open");
  ExpectInputError(dir.Write("short.cine", "CI\x2c"), "shorter than the 44-byte cine file header");
}

// Cuts of the synthetic file are InputErrors, at opening or at the first frame they cut: every
// length through the two headers, SETUP's Mark and Length, the tagged block, the offset table and
// the first annotation, and the last bytes; every 11th length elsewhere (unread SETUP fields and
// pixels, where one cut is like the next).
TEST(CineVideoSource, EveryTruncationGivesInputError) {
  testing::TempDir dir;
  const SyntheticCine cine;
  const std::string good = cine.Bytes();
  constexpr std::size_t kSetup = SyntheticCine::kSetup, kBlock = kSetup + SyntheticCine::kSetupLength;
  const auto dense = [&](std::size_t n) {
    return n < kSetup + 8 || (n >= kSetup + 138 && n < kSetup + 146) || (n >= kBlock && n < cine.TableAt() + 8 * 4 + 16) ||
           n + 16 > good.size();
  };
  for (std::size_t keep = 0; keep < good.size(); keep += dense(keep) ? 1 : 11) {
    const std::string path = dir.Write("cut.cine", good.substr(0, keep));
    bool threw = false;
    try {
      CineVideoSource video(path);
      for (int k = 0; k < video.info().frame_count; ++k) video.Frame(k);
    } catch (const InputError&) {
      threw = true;
    }
    ASSERT_TRUE(threw) << "a copy cut to " << keep << " of " << good.size() << " bytes decoded in full";
  }
}

// Random byte damage anywhere: the reader decodes or throws InputError; nothing else escapes and
// nothing is read out of bounds (AddressSanitizer would stop the test).
TEST(CineVideoSource, RandomDamageNeverEscapesAsAnotherError) {
  testing::TempDir dir;
  const std::string good = SyntheticCine().Bytes();
  std::mt19937 random(20240611);
  std::uniform_int_distribution<std::size_t> where(0, good.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  int rejected = 0;
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::string bytes = good;
    for (int n = 0; n < 1 + trial % 4; ++n) bytes[where(random)] = static_cast<char>(byte(random));
    const std::string path = dir.Write("damaged.cine", bytes);
    try {
      CineVideoSource video(path);
      for (int k = 0; k < video.info().frame_count; ++k) {
        video.Frame(k);
        video.StoredFrame(k);
        video.TimeOfFrameS(k);
      }
    } catch (const InputError&) {
      ++rejected;
    }
  }
  // Most bytes are pixels or unused SETUP fields, so most damaged copies still decode.
  EXPECT_GT(rejected, 0);
  EXPECT_LT(rejected, kTrials);
}

}  // namespace
}  // namespace hoverlab
