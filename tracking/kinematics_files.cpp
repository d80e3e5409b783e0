#include "tracking/kinematics_files.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <ostream>

#include "core/csv_writer.h"
#include "core/input_error.h"

namespace hoverlab {
namespace {

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

int ResolvePoint(const PointTracks3d& tracks, const std::string& name_or_index, const std::string& role,
                 const std::string& path) {
  for (int p = 0; p < tracks.num_points(); ++p) {
    if (tracks.point_names[p] == name_or_index) return p;
  }
  int index = 0;
  const char* end = name_or_index.data() + name_or_index.size();
  auto [ptr, ec] = std::from_chars(name_or_index.data(), end, index);
  if (ec == std::errc() && ptr == end) {
    if (index >= 1 && index <= tracks.num_points()) return index - 1;
    throw InputError::In(path, role + ": point index " + name_or_index + " is out of range 1.." +
                                   std::to_string(tracks.num_points()));
  }
  std::string names;
  for (const auto& name : tracks.point_names) names += (names.empty() ? "" : ", ") + name;
  throw InputError::In(path, role + ": unknown point name '" + name_or_index + "'; the file has " + names +
                                 " (or give a 1-based index)");
}

std::vector<Eigen::Vector3d> PointTrack(const PointTracks3d& tracks, int point) {
  std::vector<Eigen::Vector3d> track(tracks.num_frames);
  for (int f = 0; f < tracks.num_frames; ++f) track[f] = tracks.x_in_lab[tracks.index(f, point)];
  return track;
}

void WriteKinematicsCsv(std::ostream& out, const Kinematics& kinematics) {
  out << "time_s,frame,body_pitch_deg,stroke_plane_deg,stroke_plane_rel_body_deg,positional_left_deg,"
         "elevation_left_deg,positional_right_deg,elevation_right_deg,flags\n";
  for (std::size_t k = 0; k < kinematics.frames.size(); ++k) {
    const KinematicsFrame& f = kinematics.frames[k];
    WriteCsvRow(out, {f.time_s, static_cast<double>(k + 1), Degrees(f.body_pitch_rad), Degrees(f.stroke_plane_rad),
                      Degrees(f.stroke_plane_rad - f.body_pitch_rad), Degrees(f.positional_left_rad),
                      Degrees(f.elevation_left_rad), Degrees(f.positional_right_rad), Degrees(f.elevation_right_rad),
                      static_cast<double>(f.flags)});
  }
}

void WriteHalfStrokesCsv(std::ostream& out, const Kinematics& kinematics) {
  out << "index,wing,kind,start_s,mid_s,end_s,stroke_plane_deg,bridged\n";
  int index = 1;
  for (std::size_t i = 0; i < kinematics.half_strokes.size(); ++i) {
    const HalfStroke& h = kinematics.half_strokes[i];
    out << index++ << ',' << WingName(h.wing) << ',' << StrokeKindName(h.kind) << ',' << FormatNumber(h.start.time_s)
        << ',' << FormatNumber(h.mid_s()) << ',' << FormatNumber(h.end.time_s) << ','
        << FormatNumber(Degrees(kinematics.half_stroke_plane_rad[i])) << ','
        << ((h.start.bridged || h.end.bridged) ? 1 : 0) << '\n';
  }
  for (const MeanHalfStroke& m : kinematics.mean_half_strokes) {
    out << index++ << ",mean," << StrokeKindName(m.kind) << ',' << FormatNumber(m.start_s) << ','
        << FormatNumber(m.mid_s) << ',' << FormatNumber(m.end_s) << ',' << FormatNumber(Degrees(m.stroke_plane_rad))
        << ',' << (m.bridged ? 1 : 0) << '\n';
  }
}

}  // namespace hoverlab
