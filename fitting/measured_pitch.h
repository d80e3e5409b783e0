// The measured series a controller fit matches: body pitch and stroke-plane angle against time, as
// `hoverlab kinematics` writes them (kinematics.csv: time_s, body_pitch_deg, stroke_plane_deg, ...;
// NaN where a value is missing, for example the stroke plane before the first and after the last
// half-stroke midpoint). Read here into radians, times from the first row.
#pragma once

#include <string>
#include <vector>

namespace hoverlab {

struct MeasuredPitch {
  std::string path;               // the file, for messages
  double start_time_s = 0;        // time_s of the first row in the file
  std::vector<double> time_s;     // from the first row, strictly increasing
  std::vector<double> body_pitch_rad, stroke_plane_rad;  // NaN: missing
  std::vector<long> line;         // 1-based line of each row

  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back(); }
  int finite_body() const;
  int finite_stroke() const;
};

// Throws InputError naming the file and the missing column ("stroke_plane_deg"), the line of a time
// that does not increase, or a file with no finite value of a series.
MeasuredPitch ReadMeasuredPitch(const std::string& path);

}  // namespace hoverlab
