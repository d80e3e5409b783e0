#include "sim/render/grey_image.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>

#include "codecs/codecs.h"
#include "core/input_error.h"

namespace hoverlab {

void AddSensorNoise(GreyImage* image, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (auto& p : image->pixels) p = static_cast<std::uint8_t>(std::clamp(std::lround(p + noise(rng)), 0L, 255L));
}

GreyImage AverageImages(const std::vector<GreyImage>& images) {
  assert(!images.empty());
  GreyImage mean = images.front();
  std::vector<double> sum(mean.pixels.size(), 0.0);
  for (const auto& image : images) {
    assert(image.width == mean.width && image.height == mean.height);
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += image.pixels[i];
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    mean.pixels[i] = static_cast<std::uint8_t>(std::lround(sum[i] / static_cast<double>(images.size())));
  }
  return mean;
}

void WritePng(const GreyImage& image, const std::string& path) {
  std::string error;
  if (!Codecs().write_image(path, image.width, image.height, image.pixels.data(), &error)) {
    throw InputError::In(path, error);
  }
}

}  // namespace hoverlab
