#include "tracking/kinematics_files.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/csv.h"
#include "core/input_error.h"
#include "tests/support/synthetic_moth.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

TEST(KinematicsFilesTest, ResolvesNamesAndIndicesAndListsNamesOnError) {
  PointTracks3d tracks;
  tracks.point_names = {"head", "abdomen", "lwt"};
  tracks.Resize(1);
  EXPECT_EQ(ResolvePoint(tracks, "lwt", "--wingtip-left", "x.csv"), 2);
  EXPECT_EQ(ResolvePoint(tracks, "2", "--abdomen", "x.csv"), 1);
  try {
    ResolvePoint(tracks, "rwt", "--wingtip-right", "x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.csv: --wingtip-right: unknown point name 'rwt'; the file has head, abdomen, lwt (or give a 1-based index)");
  }
  EXPECT_THROW(ResolvePoint(tracks, "4", "--head", "x.csv"), InputError);
}

TEST(KinematicsFilesTest, CsvColumnsAndUnits) {
  const auto m = testing::MakeSyntheticMoth();
  KinematicsOptions options;
  options.frame_rate_hz = 1000;
  const Kinematics k = ComputeKinematics(m.head, m.abdomen, m.wingtip_left, m.wingtip_right, options);
  std::ostringstream kin, halves;
  WriteKinematicsCsv(kin, k);
  WriteHalfStrokesCsv(halves, k);
  testing::TempDir dir;
  const CsvTable table = ReadCsv(dir.Write("k.csv", kin.str()));
  ASSERT_EQ(table.header.size(), 10u);
  EXPECT_EQ(table.header[2], "body_pitch_deg");
  ASSERT_EQ(table.rows.size(), 400u);
  EXPECT_EQ(table.rows[0][1], 1.0);   // frame is DLTdv's 1-based row
  EXPECT_EQ(table.rows[10][0], 0.01);  // time_s = (frame − 1)/f_s
  EXPECT_NEAR(table.rows[200][2], m.body_pitch_rad[200] * 180 / 3.141592653589793, 0.1);
  EXPECT_NEAR(table.rows[200][4], table.rows[200][3] - table.rows[200][2], 1e-9);
  const std::string text = halves.str();
  EXPECT_EQ(text.substr(0, text.find('\n')), "index,wing,kind,start_s,mid_s,end_s,stroke_plane_deg,bridged");
  EXPECT_NE(text.find(",left,downstroke,"), std::string::npos);
  EXPECT_NE(text.find(",mean,upstroke,"), std::string::npos);
}

}  // namespace
}  // namespace hoverlab
