// Files of `hoverlab kinematics`: kinematics.csv (one row per frame), halfstrokes.csv (one row
// per half-stroke of each wing, and one per wing-averaged half-stroke), and picking the four
// points out of an xyzpts file by name or 1-based index.
#pragma once

#include <iosfwd>
#include <string>

#include "calib/point_tracks.h"
#include "tracking/kinematics.h"

namespace hoverlab {

// NAME_OR_INDEX is a point name of TRACKS or its 1-based position ("3"); ROLE names the flag or
// key for the message. Throws InputError listing the available names.
int ResolvePoint(const PointTracks3d& tracks, const std::string& name_or_index, const std::string& role,
                 const std::string& path);

std::vector<Eigen::Vector3d> PointTrack(const PointTracks3d& tracks, int point);

// Columns: time_s,frame,body_pitch_deg,stroke_plane_deg,stroke_plane_rel_body_deg,
// positional_left_deg,elevation_left_deg,positional_right_deg,elevation_right_deg,flags.
// frame is the 1-based row of the xyzpts file (DLTdv's numbering); time_s = (frame − 1)/f_s.
void WriteKinematicsCsv(std::ostream& out, const Kinematics& kinematics);

// Columns: index,wing,kind,start_s,mid_s,end_s,stroke_plane_deg,bridged; wing is left, right or
// mean (the wing average that the spline goes through).
void WriteHalfStrokesCsv(std::ostream& out, const Kinematics& kinematics);

}  // namespace hoverlab
