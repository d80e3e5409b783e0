#include "tracking/point_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>

#include "calib/triangulation.h"
#include "core/constants.h"
#include "core/input_error.h"
#include "tracking/wingtip_finder.h"

namespace hoverlab {
namespace {

// A template cut at a seed counts as placed by this many cameras: better reconstructions never
// replace it (only the others rejecting its matches do).
constexpr int kSeeded = 1000;

// One camera's frame as the tracker sees it: grey in [0, 1], with the background level (the
// median: most of a frame is background) and the bright level (the 99.9th percentile).
struct CameraFrame {
  cv::Mat image;  // CV_32F
  float background = 0, peak = 1;
};

CameraFrame ToCameraFrame(const VideoFrame& frame) {
  CameraFrame out;
  out.image.create(frame.height, frame.width, CV_32F);
  const int levels = 1 << frame.bit_depth;
  const float scale = 1.0f / static_cast<float>(levels - 1);
  std::vector<int> histogram(levels, 0);
  for (int y = 0; y < frame.height; ++y) {
    float* row = out.image.ptr<float>(y);
    for (int x = 0; x < frame.width; ++x) {
      const int value = std::min<int>(frame.at(x, y), levels - 1);
      row[x] = static_cast<float>(value) * scale;
      ++histogram[value];
    }
  }
  // Percentiles from the histogram (a sort of every pixel costs more than the tracking itself).
  const auto level_at = [&](std::size_t rank) {
    std::size_t seen = 0;
    for (int v = 0; v < levels; ++v) {
      seen += histogram[v];
      if (seen > rank) return static_cast<float>(v) * scale;
    }
    return 1.0f;
  };
  const std::size_t n = static_cast<std::size_t>(frame.width) * frame.height;
  out.background = level_at(n / 2);
  out.peak = level_at(n - 1 - n / 1000);
  return out;
}

// The frames f − lag … f + lag of every camera, decoded once each and in order (the OpenCV
// sources decode sequentially; going back would reopen the file).
class FrameWindow {
 public:
  FrameWindow(const std::vector<VideoSource*>& videos, int lag) : videos_(videos), lag_(lag) {}
  // References stay valid until Advance drops the frame (std::map nodes do not move).
  const std::vector<CameraFrame>& At(int f) {
    if (auto it = frames_.find(f); it != frames_.end()) return it->second;
    if (frames_.empty() || f < next_) return Load(f);  // a jump: decode just that frame
    while (next_ < f) Load(next_);                     // in order, so no source seeks back
    return Load(f);
  }
  void Advance(int f) { frames_.erase(frames_.begin(), frames_.lower_bound(f - lag_)); }

 private:
  const std::vector<CameraFrame>& Load(int f) {
    std::vector<CameraFrame> cameras;
    for (VideoSource* video : videos_) cameras.push_back(ToCameraFrame(video->Frame(f)));
    next_ = std::max(next_, f + 1);
    return frames_.insert_or_assign(f, std::move(cameras)).first->second;
  }
  const std::vector<VideoSource*>& videos_;
  int lag_;
  int next_ = 0;
  std::map<int, std::vector<CameraFrame>> frames_;
};

// The vertex offset in (−1, 1) of the parabola through (−1, a), (0, b), (1, c).
double ParabolaPeak(double a, double b, double c) {
  const double denominator = a - 2 * b + c;
  if (std::abs(denominator) < 1e-12) return 0;
  return std::clamp(0.5 * (a - c) / denominator, -1.0, 1.0);
}

// A template: the patch around the point's nearest pixel, and where the point lies in it.
struct Template {
  cv::Mat patch;
  Eigen::Vector2d point_from_centre_px = Eigen::Vector2d::Zero();  // sub-pixel: the seed is not on a pixel centre
};

std::optional<Template> CutTemplate(const cv::Mat& image, const Eigen::Vector2d& uv, int half) {
  const cv::Rect r = PixelWindow(image, uv, half);
  if (r.width != 2 * half + 1 || r.height != 2 * half + 1) return std::nullopt;
  const Eigen::Vector2d centre = ToDltdv(r.x + half, r.y + half);
  return Template{image(r).clone(), uv - centre};
}

// NCC of the patch at UV in IMAGE with the same pixels in OTHER (0 for a flat patch: nothing
// there to track).
double SamePlaceCorrelation(const cv::Mat& image, const cv::Mat& other, const Eigen::Vector2d& uv, int half) {
  const cv::Rect r = PixelWindow(image, uv, half);
  if (r.width != 2 * half + 1 || r.height != 2 * half + 1) return 0;
  cv::Scalar mean_a, sd_a, mean_b, sd_b;
  cv::meanStdDev(image(r), mean_a, sd_a);
  cv::meanStdDev(other(r), mean_b, sd_b);
  if (sd_a[0] < 1e-4 || sd_b[0] < 1e-4) return 0;
  cv::Mat score;
  cv::matchTemplate(other(r), image(r), score, cv::TM_CCOEFF_NORMED);
  return score.at<float>(0, 0);
}

// Normalised cross-correlation search; returns the sub-pixel match (DLTdv coordinates) and score.
std::optional<std::pair<Eigen::Vector2d, double>> MatchTemplate(const cv::Mat& image, const Template& templ,
                                                                const Eigen::Vector2d& center_uv, int search_half) {
  const int t = templ.patch.cols / 2;
  const cv::Rect window = PixelWindow(image, center_uv, search_half + t);
  if (window.width <= templ.patch.cols + 2 || window.height <= templ.patch.rows + 2) return std::nullopt;
  cv::Mat score;
  cv::matchTemplate(image(window), templ.patch, score, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
  if (at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) return std::nullopt;  // on the edge
  const double dx =
      ParabolaPeak(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x), score.at<float>(at.y, at.x + 1));
  const double dy =
      ParabolaPeak(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x), score.at<float>(at.y + 1, at.x));
  return std::make_pair(ToDltdv(window.x + at.x + t + dx, window.y + at.y + t + dy) + templ.point_from_centre_px, best);
}

struct PointState {
  std::vector<std::optional<Template>> templates;        // per camera; empty until one is cut
  std::vector<int> template_cameras;                     // per camera: cameras that placed its template
  std::vector<Eigen::Vector2d> last_uv;                  // per camera
  std::vector<std::pair<int, Eigen::Vector3d>> history;  // (frame, 3D) of the last reconstructions
  bool started = false;
};

}  // namespace

void TrackerOptions::Check() const {
  if (template_half_px < 2) throw InputError("template_half_px: expected at least 2");
  if (search_half_px < 1) throw InputError("search_half_px: expected at least 1");
  if (!(min_correlation > 0 && min_correlation < 1)) throw InputError("min_correlation: expected (0, 1)");
  if (!(stable_correlation > 0 && stable_correlation < 1)) throw InputError("stable_correlation: expected (0, 1)");
  if (stability_lag_frames < 1) throw InputError("stability_lag_frames: expected at least 1");
  if (!(max_residual_px > 0)) throw InputError("max_residual_px: expected a positive number");
  if (!(acquire_residual_px > 0)) throw InputError("acquire_residual_px: expected a positive number");
  if (!(max_jump_px > 0)) throw InputError("max_jump_px: expected a positive number");
  if (!(foreground_threshold > 0 && foreground_threshold < 1))
    throw InputError("foreground_threshold: expected (0, 1)");
}

PointTracks2d TrackPoints(const std::vector<VideoSource*>& videos, const std::vector<DltCamera>& cameras,
                          const PointTracks2d& seeds, const std::vector<PointKind>& kinds,
                          const TrackerOptions& options, TrackerSummary* summary, const TrackerProgress& progress) {
  options.Check();
  const int num_cameras = seeds.num_cameras, num_points = seeds.num_points(), num_frames = seeds.num_frames;
  const int half = options.template_half_px, lag = options.stability_lag_frames;
  PointTracks2d out = seeds;
  out.Resize(num_frames);
  summary->frames = num_frames;
  summary->reconstructed_frames.assign(num_points, 0);
  summary->rejected_candidates.assign(num_points, 0);
  std::vector<PointState> states(num_points);
  for (auto& s : states) {
    s.templates.resize(num_cameras);
    s.template_cameras.assign(num_cameras, 0);
    s.last_uv.assign(num_cameras, Eigen::Vector2d(kNan, kNan));
  }
  // Body points first in each frame: the wingtip search looks from the body centre.
  std::vector<int> order(num_points);
  for (int p = 0; p < num_points; ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return kinds[a] < kinds[b]; });

  FrameWindow window(videos, lag);
  for (int f = 0; f < num_frames; ++f) {
    bool any_active = false;
    for (int p = 0; p < num_points; ++p) {
      bool seeded = false;
      for (int c = 0; c < num_cameras; ++c) seeded |= Seen(seeds.at(f, p, c));
      states[p].started |= seeded;
      any_active |= states[p].started;
    }
    if (!any_active) {
      if (progress) progress(f + 1, num_frames);
      continue;
    }
    window.Advance(f);
    const std::vector<CameraFrame>& frames = window.At(f);
    // The frame a patch is compared with to tell the slow body from the sweeping wings.
    const int other_f = f + lag < num_frames ? f + lag : f - lag;
    const std::vector<CameraFrame>* other = other_f >= 0 ? &window.At(other_f) : nullptr;
    const auto stable_template = [&](int c, const Eigen::Vector2d& uv) -> std::optional<Template> {
      if (other == nullptr) return std::nullopt;
      if (SamePlaceCorrelation(frames[c].image, (*other)[c].image, uv, half) < options.stable_correlation)
        return std::nullopt;
      return CutTemplate(frames[c].image, uv, half);
    };

    std::vector<Eigen::Vector3d> body_points;
    for (int p : order) {
      PointState& state = states[p];
      if (!state.started) continue;
      const bool body_point = kinds[p] == PointKind::kBodyFeature;
      // 1. Prediction.
      Eigen::Vector3d predicted = Eigen::Vector3d::Constant(kNan);
      const auto& h = state.history;
      if (!h.empty() && f - h.back().first <= 3) {
        predicted = h.back().second;
        if (h.size() >= 2 && h[h.size() - 1].first - h[h.size() - 2].first == 1) {
          predicted += (f - h.back().first) * (h.back().second - h[h.size() - 2].second);
        }
      }
      // 2. Candidates per camera.
      bool seeded_frame = false;
      std::vector<Eigen::Vector2d> candidates(num_cameras, Eigen::Vector2d(kNan, kNan));
      for (int c = 0; c < num_cameras; ++c) {
        const Eigen::Vector2d seed = seeds.at(f, p, c);
        if (Seen(seed)) {
          candidates[c] = seed;
          seeded_frame = true;
          if (body_point) {
            if (auto t = stable_template(c, seed)) {
              state.templates[c] = std::move(t);
              state.template_cameras[c] = kSeeded;
            }
          }
          continue;
        }
        const Eigen::Vector2d center = predicted.allFinite() ? cameras[c].Project(predicted) : state.last_uv[c];
        if (!Seen(center)) continue;
        if (body_point) {
          if (!state.templates[c]) continue;
          const auto match = MatchTemplate(frames[c].image, *state.templates[c], center, options.search_half_px);
          if (match && match->second >= options.min_correlation) candidates[c] = match->first;
        } else {
          if (body_points.empty()) continue;
          Eigen::Vector3d body = Eigen::Vector3d::Zero();
          for (const auto& b : body_points) body += b;
          body /= static_cast<double>(body_points.size());
          const auto tip =
              FindWingtip(WingtipImage{&frames[c].image, frames[c].background, frames[c].peak}, center,
                          2 * options.search_half_px, cameras[c].Project(body), options.foreground_threshold);
          if (tip) candidates[c] = *tip;
        }
      }
      // 3. Triangulate; drop the worst camera while the residual is too high, or while one camera
      // alone is off by more than twice the bound (the residual spreads one outlier over all).
      std::vector<Eigen::Vector2d> used = candidates;
      std::vector<bool> rejected(num_cameras, false);
      TriangulatedPoint point = Triangulate(cameras, used);
      while (point.cameras_used >= 3) {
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
        if (worst < 0 || (point.residual_px <= options.max_residual_px && worst_error <= 2 * options.max_residual_px))
          break;
        used[worst] = Eigen::Vector2d(kNan, kNan);
        rejected[worst] = true;
        ++summary->rejected_candidates[p];
        point = Triangulate(cameras, used);
      }
      bool accepted = point.cameras_used >= 2 && point.residual_px <= options.max_residual_px;
      // The body moves a fraction of a pixel per frame: a jump away from the prediction is two
      // cameras agreeing on the wrong thing along their epipolar line, not motion.
      if (accepted && body_point && !seeded_frame && predicted.allFinite()) {
        for (int c = 0; c < num_cameras; ++c) {
          if ((cameras[c].Project(point.x_in_lab) - cameras[c].Project(predicted)).norm() > options.max_jump_px)
            accepted = false;
        }
      }
      for (int c = 0; c < num_cameras; ++c) {
        const bool keep = Seen(seeds.at(f, p, c)) || (accepted && Seen(used[c]));
        out.at(f, p, c) = keep ? used[c] : Eigen::Vector2d(kNan, kNan);
        if (keep) state.last_uv[c] = used[c];
      }
      if (accepted) {
        state.history.emplace_back(f, point.x_in_lab);
        if (state.history.size() > 3) state.history.erase(state.history.begin());
        ++summary->reconstructed_frames[p];
        if (body_point) body_points.push_back(point.x_in_lab);
        // A camera still without a template takes one where the others place the point; so does a
        // camera whose match they rejected (its template shows something else: a wing over a
        // seed the user clicked through it), once three or more agree; and one whose template
        // was placed by two cameras only takes a better one once four or more agree. Templates
        // are never re-cut from matches that agree, so they do not drift.
        if (body_point && point.residual_px <= options.acquire_residual_px) {
          for (int c = 0; c < num_cameras; ++c) {
            const bool replace = !state.templates[c] || (rejected[c] && point.cameras_used >= 3) ||
                                 state.template_cameras[c] + 2 <= point.cameras_used;
            if (Seen(seeds.at(f, p, c)) || !replace) continue;
            if (auto t = stable_template(c, cameras[c].Project(point.x_in_lab))) {
              state.templates[c] = std::move(t);
              state.template_cameras[c] = point.cameras_used;
            }
          }
        }
      }
    }
    if (progress) progress(f + 1, num_frames);
  }
  return out;
}

}  // namespace hoverlab
