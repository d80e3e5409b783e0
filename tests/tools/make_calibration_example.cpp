// Writes the shipped example in data/examples/calibration/: a synthetic 4-camera rig, a DLT
// calibration frame digitized with 0.3 px noise, and a 200-frame trial of four moth points
// (head, abdomen tip, both wingtips) digitized with 0.5 px noise, with occlusions. Everything is
// deterministic for the seed below; PROVENANCE.md there explains every number.
//   build/tests/make_calibration_example data/examples/calibration
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "calib/dltdv_files.h"
#include "core/csv_writer.h"
#include "tests/support/synthetic_rig.h"

using namespace hoverlab;

namespace {

// Hover at 25 Hz filmed at 1000 fps: body pitched up 34°, wings sweeping ±55° in a stroke plane
// tilted 20° from the horizontal, the body bobbing 1 mm at the wingbeat frequency.
std::vector<Eigen::Vector3d> MothPoints(int frame) {
  const double pi = std::numbers::pi;
  const double t = frame / 1000.0, T = 0.04;
  const double pitch = 34.0 * pi / 180.0, beta = 20.0 * pi / 180.0;
  const double phi = 55.0 * pi / 180.0 * std::cos(2 * pi * t / T);
  const Eigen::Vector3d hinge(0.002 * std::sin(2 * pi * t / 1.0), 0.0, 0.001 * std::sin(2 * pi * t / T));
  const Eigen::Vector3d axis(std::cos(pitch), 0.0, std::sin(pitch));
  // Stroke plane: spanned by the lateral Y axis and the stroke direction, tilted by β.
  const Eigen::Vector3d stroke_direction(std::cos(beta), 0.0, std::sin(beta));
  auto wingtip = [&](double side) {
    const double span = 0.044;
    return Eigen::Vector3d(hinge + span * (std::sin(phi) * stroke_direction + side * std::cos(phi) * Eigen::Vector3d::UnitY()));
  };
  return {hinge + 0.012 * axis, hinge - 0.030 * axis, wingtip(+1.0), wingtip(-1.0)};
}

void Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_calibration_example OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  const auto rig = testing::MakeRig(4, 2026);
  std::mt19937 rng(20261212);

  std::ostringstream coefs;
  WriteDltCoefficients(coefs, rig.cameras);
  Write(out / "coefs_true.csv", coefs.str());

  const auto object = testing::MakeCalibrationObject();
  std::ostringstream frame, cal;
  frame << "x,y,z\n";
  cal << "cam1_X,cam1_Y,cam2_X,cam2_Y,cam3_X,cam3_Y,cam4_X,cam4_Y\n";
  for (std::size_t i = 0; i < object.size(); ++i) {
    WriteCsvRow(frame, {object[i].x(), object[i].y(), object[i].z()});
    std::vector<double> row;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      Eigen::Vector2d uv = testing::AddNoise(rig.cameras[c].Project(object[i]), 0.3, rng);
      if (c == 1 && i == 7) uv = Eigen::Vector2d(NAN, NAN);  // a point hidden from camera 2
      row.push_back(uv.x());
      row.push_back(uv.y());
    }
    WriteCsvRow(cal, row);
  }
  Write(out / "frame.csv", frame.str());
  Write(out / "cal_xypts.csv", cal.str());

  const int frames = 200;
  PointTracks2d tracks;
  tracks.point_names = {"head", "abdomen", "wingtip_left", "wingtip_right"};
  tracks.num_cameras = 4;
  tracks.Resize(frames);
  PointTracks3d truth;
  truth.point_names = tracks.point_names;
  truth.Resize(frames);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int f = 0; f < frames; ++f) {
    const auto points = MothPoints(f);
    for (int p = 0; p < 4; ++p) {
      truth.x_in_lab[truth.index(f, p)] = points[p];
      for (int c = 0; c < 4; ++c) {
        // Wingtips are hidden from a camera about 10 % of the time (behind the body, or blurred).
        if (p >= 2 && uniform(rng) < 0.1) continue;
        tracks.at(f, p, c) = testing::AddNoise(rig.cameras[c].Project(points[p]), 0.5, rng);
      }
    }
  }
  std::ostringstream xypts, xyz;
  WriteXypts(xypts, tracks, XyptsDialect::kDltdv8);
  WriteXyzpts(xyz, truth);
  Write(out / "trial_xypts.csv", xypts.str());
  Write(out / "truth_xyzpts.csv", xyz.str());
  return 0;
}
