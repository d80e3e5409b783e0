#include "tracking/video_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "sim/render/grey_image.h"
#include "sim/render/video_writer.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

GreyImage Flat(int value) {
  GreyImage image;
  image.width = image.height = 64;
  image.pixels.assign(64 * 64, static_cast<std::uint8_t>(value));
  return image;
}

double Mean(const VideoFrame& frame) {
  double sum = 0;
  for (auto p : frame.pixels) sum += p;
  return sum / static_cast<double>(frame.pixels.size());
}

// Frame k of the test videos has grey level 20 + 4k: a decoder that is one frame off shows it.
std::string WriteNumberedVideo(const testing::TempDir& dir, const std::string& name, int frames) {
  const std::string path = dir.File(name);
  GreyVideoWriter writer(path, 1000, 64, 64);
  for (int k = 0; k < frames; ++k) writer.Write(Flat(20 + 4 * k));
  writer.Close();
  return path;
}

TEST(VideoSourceTest, FramesAreIndexedExactlyForwardAndBackward) {
  testing::TempDir dir;
  for (const char* name : {"v.mp4", "v.avi"}) {  // MPEG-4 (lossy) and FFV1 (lossless)
    auto video = OpenVideo(WriteNumberedVideo(dir, name, 40));
    ASSERT_EQ(video->info().frame_count, 40) << name;
    EXPECT_EQ(video->info().width, 64);
    EXPECT_NEAR(video->info().frame_rate_hz, 1000, 1);
    for (int k : {0, 17, 39, 3, 38, 0, 21}) {
      EXPECT_NEAR(Mean(video->Frame(k)), 20 + 4 * k, 1.0) << name << " frame " << k;  // frames are 4 levels apart
    }
    EXPECT_THROW(video->Frame(40), InputError);
    EXPECT_NEAR(video->TimeOfFrameS(10), 0.010, 1e-6);
  }
}

TEST(VideoSourceTest, ImageFoldersInNaturalOrder) {
  testing::TempDir dir;
  std::filesystem::create_directory(dir.path() / "frames");
  for (int k : {0, 1, 2, 9, 10, 11}) WritePng(Flat(10 * k + 5), dir.File("frames/img" + std::to_string(k) + ".png"));
  auto video = OpenVideo(dir.File("frames"));
  ASSERT_EQ(video->info().frame_count, 6);
  const int expected[6] = {0, 1, 2, 9, 10, 11};  // img10 after img9, not after img1
  for (int i = 0; i < 6; ++i) EXPECT_EQ(video->Frame(i).at(3, 3), 10 * expected[i] + 5);
}

TEST(VideoSourceTest, CorruptAndTruncatedVideosGiveClearErrors) {
  testing::TempDir dir;
  const std::string garbage = dir.Write("garbage.mp4", std::string(5000, 'x'));
  try {
    OpenVideo(garbage);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.mp4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OpenVideo(dir.File("absent.mp4")), InputError);
  // A lossless video cut in half: what is left either opens with the frames that survive, each
  // decoding to its own number, or is refused with InputError. Never a crash or a wrong frame.
  const std::string whole = WriteNumberedVideo(dir, "whole.avi", 30);
  const std::string text = testing::ReadText(whole);
  const std::string cut = dir.Write("cut.avi", text.substr(0, text.size() / 2));
  try {
    auto video = OpenVideo(cut);
    EXPECT_LT(video->info().frame_count, 30);
    for (int k = 0; k < video->info().frame_count; ++k) EXPECT_NEAR(Mean(video->Frame(k)), 20 + 4 * k, 1.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.avi"), std::string::npos);
  }
}

}  // namespace
}  // namespace hoverlab
