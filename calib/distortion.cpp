#include "calib/distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "core/csv.h"
#include "core/csv_writer.h"
#include "core/input_error.h"

namespace hoverlab {
namespace {

// The distortion of normalised coordinates.
Eigen::Vector2d DistortNormalised(const CameraProfile& p, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (p.k1 + r2 * (p.k2 + r2 * p.k3));
  return {x * radial + 2 * p.t1 * x * y + p.t2 * (r2 + 2 * x * x),
          y * radial + p.t1 * (r2 + 2 * y * y) + 2 * p.t2 * x * y};
}

}  // namespace

Eigen::Vector2d CameraProfile::Distort(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy((uv.x() - cx_px) / f_px, (uv.y() - cy_px) / f_px);
  const Eigen::Vector2d d = DistortNormalised(*this, xy);
  return {d.x() * f_px + cx_px, d.y() * f_px + cy_px};
}

Eigen::Vector2d CameraProfile::Undistort(const Eigen::Vector2d& uv) const {
  if (!HasDistortion() || std::isnan(uv.x()) || std::isnan(uv.y())) return uv;
  const Eigen::Vector2d xy_d((uv.x() - cx_px) / f_px, (uv.y() - cy_px) / f_px);
  // x ← (x_d − tangential(x)) / radial(x), easyWand's fixed point; it contracts wherever the
  // model is invertible, and we stop once the step is far below a pixel.
  Eigen::Vector2d xy = xy_d;
  const double tolerance = 1e-12 / std::max(1.0, f_px);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double x = xy.x(), y = xy.y();
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const Eigen::Vector2d tangential(2 * t1 * x * y + t2 * (r2 + 2 * x * x), t1 * (r2 + 2 * y * y) + 2 * t2 * x * y);
    const Eigen::Vector2d next = (xy_d - tangential) / radial;
    const double step = (next - xy).norm();
    xy = next;
    if (!xy.allFinite()) break;
    if (step < tolerance) {
      return {xy.x() * f_px + cx_px, xy.y() * f_px + cy_px};
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan};
}

std::vector<CameraProfile> ReadCameraProfiles(const std::string& path, int num_cameras) {
  const CsvTable table = ReadCsv(path, {.has_header = false, .empty_is_nan = false, .whitespace_separates = true});
  std::vector<CameraProfile> profiles;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const long line = table.line_of_row[r];
    if (row.size() != 12) {
      throw InputError::At(path, line, "expected 12 columns (camNo f width height cx cy AR k1 k2 t1 t2 k3), found " +
                                           std::to_string(row.size()));
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!std::isfinite(row[c])) throw InputError::At(path, line, "column " + std::to_string(c + 1) + " is NaN");
    }
    CameraProfile p;
    p.camera_number = static_cast<int>(row[0]);
    p.f_px = row[1];
    p.width_px = static_cast<int>(row[2]);
    p.height_px = static_cast<int>(row[3]);
    p.cx_px = row[4];
    p.cy_px = row[5];
    p.column7 = row[6];
    p.k1 = row[7];
    p.k2 = row[8];
    p.t1 = row[9];
    p.t2 = row[10];
    p.k3 = row[11];
    if (p.camera_number != row[0] || p.camera_number < 1) {
      throw InputError::At(path, line, "column 1 (camNo) must be a positive whole number");
    }
    if (!(p.f_px > 0)) throw InputError::At(path, line, "column 2 (f) must be a positive focal length in pixels");
    if (p.width_px <= 0 || p.height_px <= 0) {
      throw InputError::At(path, line, "columns 3-4 (width, height) must be positive pixel counts");
    }
    profiles.push_back(p);
  }
  if (profiles.empty()) throw InputError::In(path, "no camera rows");
  std::sort(profiles.begin(), profiles.end(),
            [](const CameraProfile& a, const CameraProfile& b) { return a.camera_number < b.camera_number; });
  if (num_cameras > 0) {
    if (static_cast<int>(profiles.size()) != num_cameras) {
      throw InputError::In(path, "has " + std::to_string(profiles.size()) + " camera rows; the DLT coefficients have " +
                                     std::to_string(num_cameras) + " cameras");
    }
    for (int c = 0; c < num_cameras; ++c) {
      if (profiles[c].camera_number != c + 1) {
        throw InputError::In(path, "camera numbers must be 1.." + std::to_string(num_cameras) + " once each");
      }
    }
  }
  return profiles;
}

void WriteCameraProfiles(std::ostream& out, const std::vector<CameraProfile>& profiles) {
  for (const auto& p : profiles) {
    const double cells[] = {static_cast<double>(p.camera_number), p.f_px, static_cast<double>(p.width_px),
                            static_cast<double>(p.height_px), p.cx_px, p.cy_px, p.column7, p.k1, p.k2, p.t1, p.t2, p.k3};
    for (std::size_t i = 0; i < 12; ++i) out << (i ? " " : "") << FormatNumber(cells[i]);
    out << '\n';
  }
}

}  // namespace hoverlab
