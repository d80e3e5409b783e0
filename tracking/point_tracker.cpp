#include "tracking/point_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "calib/triangulation.h"
#include "core/input_error.h"

namespace hoverlab {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool Seen(const Eigen::Vector2d& uv) { return std::isfinite(uv.x()) && std::isfinite(uv.y()); }

cv::Mat ToFloat(const VideoFrame& frame) {
  cv::Mat mat(frame.height, frame.width, CV_32F);
  const float scale = 1.0f / static_cast<float>((1 << frame.bit_depth) - 1);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) mat.at<float>(y, x) = static_cast<float>(frame.at(x, y)) * scale;
  return mat;
}

// The vertex offset in (−1, 1) of the parabola through (−1, a), (0, b), (1, c).
double ParabolaPeak(double a, double b, double c) {
  const double denominator = a - 2 * b + c;
  if (std::abs(denominator) < 1e-12) return 0;
  return std::clamp(0.5 * (a - c) / denominator, -1.0, 1.0);
}

// Pixel centre (x, y) 0-based ↔ DLTdv (u, v) = (x + 1, y + 1).
Eigen::Vector2d ToDltdv(double x, double y) { return {x + 1, y + 1}; }

struct Camera {
  cv::Mat image;
  float background = 0, peak = 1;
};

struct PointState {
  std::vector<cv::Mat> templates;               // per camera; empty until seeded
  std::vector<cv::Mat> seed_templates;          // per camera, as cut at the last seed
  std::vector<Eigen::Vector2d> last_uv;         // per camera
  std::vector<std::pair<int, Eigen::Vector3d>> history;  // (frame, 3D) of the last reconstructions
  bool started = false;
};

cv::Rect Window(const cv::Mat& image, const Eigen::Vector2d& center_uv, int half) {
  const int cx = static_cast<int>(std::lround(center_uv.x() - 1)), cy = static_cast<int>(std::lround(center_uv.y() - 1));
  return cv::Rect(cx - half, cy - half, 2 * half + 1, 2 * half + 1) & cv::Rect(0, 0, image.cols, image.rows);
}

std::optional<cv::Mat> CutTemplate(const cv::Mat& image, const Eigen::Vector2d& uv, int half) {
  const cv::Rect r = Window(image, uv, half);
  if (r.width != 2 * half + 1 || r.height != 2 * half + 1) return std::nullopt;
  return image(r).clone();
}

// Normalised cross-correlation search; returns the sub-pixel match (DLTdv coordinates) and score.
std::optional<std::pair<Eigen::Vector2d, double>> MatchTemplate(const cv::Mat& image, const cv::Mat& templ,
                                                                const Eigen::Vector2d& center_uv, int search_half) {
  const int t = templ.cols / 2;
  const cv::Rect window = Window(image, center_uv, search_half + t);
  if (window.width <= templ.cols + 2 || window.height <= templ.rows + 2) return std::nullopt;
  cv::Mat score;
  cv::matchTemplate(image(window), templ, score, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
  if (at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) return std::nullopt;  // on the edge
  const double dx = ParabolaPeak(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x), score.at<float>(at.y, at.x + 1));
  const double dy = ParabolaPeak(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x), score.at<float>(at.y + 1, at.x));
  return std::make_pair(ToDltdv(window.x + at.x + t + dx, window.y + at.y + t + dy), best);
}

// The far end of the bright wing silhouette in the window, seen from the body centre.
std::optional<Eigen::Vector2d> FindWingtip(const Camera& camera, const Eigen::Vector2d& center_uv, int search_half,
                                           const Eigen::Vector2d& body_uv, double threshold_fraction) {
  const cv::Rect window = Window(camera.image, center_uv, search_half);
  const float threshold = camera.background + static_cast<float>(threshold_fraction) * (camera.peak - camera.background);
  double farthest = -1;
  for (int y = window.y; y < window.y + window.height; ++y)
    for (int x = window.x; x < window.x + window.width; ++x) {
      if (camera.image.at<float>(y, x) <= threshold) continue;
      farthest = std::max(farthest, (ToDltdv(x, y) - body_uv).norm());
    }
  if (farthest < 0) return std::nullopt;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  bool touches_border = false;
  for (int y = window.y; y < window.y + window.height; ++y)
    for (int x = window.x; x < window.x + window.width; ++x) {
      const float value = camera.image.at<float>(y, x);
      if (value <= threshold) continue;
      const Eigen::Vector2d uv = ToDltdv(x, y);
      if ((uv - body_uv).norm() < farthest - 1.5) continue;
      const double w = value - threshold;
      sum += w * uv;
      weight += w;
      touches_border |= x == window.x || y == window.y || x == window.x + window.width - 1 || y == window.y + window.height - 1;
    }
  if (weight <= 0 || touches_border) return std::nullopt;  // the wing runs out of the window: not its tip
  return Eigen::Vector2d(sum / weight);
}

}  // namespace

void TrackerOptions::Check() const {
  if (template_half_px < 2) throw InputError("template_half_px: expected at least 2");
  if (search_half_px < 1) throw InputError("search_half_px: expected at least 1");
  if (!(min_correlation > 0 && min_correlation < 1)) throw InputError("min_correlation: expected (0, 1)");
  if (!(max_residual_px > 0)) throw InputError("max_residual_px: expected a positive number");
  if (!(foreground_threshold > 0 && foreground_threshold < 1)) throw InputError("foreground_threshold: expected (0, 1)");
}

PointTracks2d TrackPoints(const std::vector<VideoSource*>& videos, const std::vector<DltCamera>& cameras,
                          const PointTracks2d& seeds, const std::vector<PointKind>& kinds,
                          const TrackerOptions& options, TrackerSummary* summary, const TrackerProgress& progress) {
  options.Check();
  const int num_cameras = seeds.num_cameras, num_points = seeds.num_points(), num_frames = seeds.num_frames;
  PointTracks2d out = seeds;
  out.Resize(num_frames);
  summary->frames = num_frames;
  summary->reconstructed_frames.assign(num_points, 0);
  summary->rejected_candidates.assign(num_points, 0);
  std::vector<PointState> states(num_points);
  for (auto& s : states) {
    s.templates.resize(num_cameras);
    s.seed_templates.resize(num_cameras);
    s.last_uv.assign(num_cameras, Eigen::Vector2d(kNan, kNan));
  }
  // Body points first in each frame: the wingtip search looks from the body centre.
  std::vector<int> order(num_points);
  for (int p = 0; p < num_points; ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return kinds[a] < kinds[b]; });

  std::vector<Camera> frames(num_cameras);
  for (int f = 0; f < num_frames; ++f) {
    bool any_active = false;
    for (int p = 0; p < num_points; ++p) {
      bool seeded = false;
      for (int c = 0; c < num_cameras; ++c) seeded |= Seen(seeds.at(f, p, c));
      states[p].started |= seeded;
      any_active |= states[p].started;
    }
    if (any_active) {
      for (int c = 0; c < num_cameras; ++c) {
        frames[c].image = ToFloat(videos[c]->Frame(f));
        cv::Mat sorted = frames[c].image.reshape(1, 1).clone();
        cv::sort(sorted, sorted, cv::SORT_ASCENDING);
        frames[c].background = sorted.at<float>(0, sorted.cols / 2);  // most of the frame is background
        frames[c].peak = sorted.at<float>(0, sorted.cols - 1 - sorted.cols / 1000);
      }
    }
    std::vector<Eigen::Vector3d> body_points;
    for (int p : order) {
      PointState& state = states[p];
      if (!state.started) continue;
      // 1. Prediction.
      Eigen::Vector3d predicted = Eigen::Vector3d::Constant(kNan);
      const auto& h = state.history;
      if (!h.empty() && f - h.back().first <= 3) {
        predicted = h.back().second;
        if (h.size() >= 2 && h[h.size() - 1].first - h[h.size() - 2].first == 1) {
          predicted += (f - h.back().first) * (h.back().second - h[h.size() - 2].second);
        }
      }
      std::vector<Eigen::Vector2d> candidates(num_cameras, Eigen::Vector2d(kNan, kNan));
      for (int c = 0; c < num_cameras; ++c) {
        const Eigen::Vector2d seed = seeds.at(f, p, c);
        if (Seen(seed)) {
          candidates[c] = seed;
          if (kinds[p] == PointKind::kBodyFeature) {
            if (auto t = CutTemplate(frames[c].image, seed, options.template_half_px)) {
              state.templates[c] = *t;
              state.seed_templates[c] = t->clone();
            }
          }
          continue;
        }
        const Eigen::Vector2d center = predicted.allFinite() ? cameras[c].Project(predicted) : state.last_uv[c];
        if (!Seen(center)) continue;
        if (kinds[p] == PointKind::kBodyFeature) {
          if (state.templates[c].empty()) continue;
          auto match = MatchTemplate(frames[c].image, state.templates[c], center, options.search_half_px);
          if (match && match->second >= options.min_correlation) {
            // The refreshed template follows slow changes of view but drifts; where the seed's
            // own template still matches well near that spot, it pins the point back.
            const auto anchored = MatchTemplate(frames[c].image, state.seed_templates[c], match->first, 3);
            if (anchored && anchored->second >= options.anchor_correlation) match = anchored;
            candidates[c] = match->first;
          }
        } else {
          if (body_points.empty()) continue;
          Eigen::Vector3d body = Eigen::Vector3d::Zero();
          for (const auto& b : body_points) body += b;
          body /= static_cast<double>(body_points.size());
          const auto tip = FindWingtip(frames[c], center, 2 * options.search_half_px, cameras[c].Project(body),
                                       options.foreground_threshold);
          if (tip) candidates[c] = *tip;
        }
      }
      // 3. Triangulate; drop the worst camera while the residual is too high.
      std::vector<Eigen::Vector2d> used = candidates;
      TriangulatedPoint point = Triangulate(cameras, used);
      while (point.cameras_used >= 3 && point.residual_px > options.max_residual_px) {
        int worst = -1;
        double worst_error = -1;
        for (int c = 0; c < num_cameras; ++c) {
          if (!Seen(used[c]) || Seen(seeds.at(f, p, c))) continue;  // seeds are trusted
          const double error = (cameras[c].Project(point.x_in_lab) - used[c]).norm();
          if (error > worst_error) {
            worst_error = error;
            worst = c;
          }
        }
        if (worst < 0) break;
        used[worst] = Eigen::Vector2d(kNan, kNan);
        ++summary->rejected_candidates[p];
        point = Triangulate(cameras, used);
      }
      const bool accepted = point.cameras_used >= 2 && point.residual_px <= options.max_residual_px;
      for (int c = 0; c < num_cameras; ++c) {
        const bool keep = Seen(seeds.at(f, p, c)) || (accepted && Seen(used[c]));
        out.at(f, p, c) = keep ? used[c] : Eigen::Vector2d(kNan, kNan);
        if (keep) state.last_uv[c] = used[c];
        // Refresh body templates from confident, consistent matches so slow changes of view follow.
        if (keep && kinds[p] == PointKind::kBodyFeature && !Seen(seeds.at(f, p, c)) && !state.templates[c].empty()) {
          if (auto t = CutTemplate(frames[c].image, used[c], options.template_half_px)) {
            cv::addWeighted(state.templates[c], 1.0 - options.template_refresh, *t, options.template_refresh, 0.0, state.templates[c]);
          }
        }
      }
      if (accepted) {
        state.history.emplace_back(f, point.x_in_lab);
        if (state.history.size() > 3) state.history.erase(state.history.begin());
        ++summary->reconstructed_frames[p];
        if (kinds[p] == PointKind::kBodyFeature) body_points.push_back(point.x_in_lab);
      }
    }
    if (progress) progress(f + 1, num_frames);
  }
  return out;
}

}  // namespace hoverlab
