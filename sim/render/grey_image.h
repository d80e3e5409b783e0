// 8-bit grey images as the high-speed cameras record them (rows top to bottom), with the sensor
// effects the synthetic footage can add: Gaussian read noise and a PNG writer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hoverlab {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first
  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// Adds N(0, σ²) grey levels per pixel from a generator seeded with SEED (deterministic).
void AddSensorNoise(GreyImage* image, double sigma_grey_levels, unsigned seed);
// The pixel-wise mean of several images of one size (motion blur from sub-frame renders).
GreyImage AverageImages(const std::vector<GreyImage>& images);
// Throws InputError when the file cannot be written.
void WritePng(const GreyImage& image, const std::string& path);

}  // namespace hoverlab
