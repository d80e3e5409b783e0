#include "sim/render/grey_image.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <random>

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
  const cv::Mat mat(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path, mat);
  } catch (const cv::Exception& e) {
    throw InputError::In(path, std::string("cannot write the image: ") + e.what());
  }
  if (!ok) throw InputError::In(path, "cannot write the image");
}

}  // namespace hoverlab
