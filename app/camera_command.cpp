// hoverlab camera: each DLT camera as a pinhole camera (DLTdv's DLTcameraPosition).
#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "calib/dltdv_files.h"
#include "calib/image_origin.h"
#include "calib/pinhole.h"
#include "core/input_error.h"

namespace hoverlab::app {
namespace {

struct CameraArgs {
  std::string coefs_path;
  std::string origin = "top-left";
  int image_height_px = 0;
};

int RunCamera(const CameraArgs& args) {
  const ImageOrigin origin = ParseImageOrigin(args.origin, "--origin");
  if (origin == ImageOrigin::kLowerLeft && args.image_height_px <= 0) {
    throw InputError("--origin lower-left needs --image-height (pixels) to bring the coefficients to top-left");
  }
  std::vector<DltCamera> cameras = ReadDltCoefficients(args.coefs_path);
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const DltCamera dlt =
        origin == ImageOrigin::kLowerLeft ? FlipDltVertically(cameras[c], args.image_height_px) : cameras[c];
    PinholeCamera pinhole;
    try {
      pinhole = PinholeFromDlt(dlt);
    } catch (const InputError& e) {
      throw InputError::In(args.coefs_path, "camera " + std::to_string(c + 1) + ": " + e.what());
    }
    const Eigen::Vector3d& C = pinhole.center_in_lab;
    const Eigen::Vector3d axis = pinhole.optical_axis_in_lab();
    const Eigen::Matrix3d& R = pinhole.cam_from_lab;
    std::printf("camera %zu\n", c + 1);
    std::printf("  centre (lab units)            %.9g %.9g %.9g\n", C.x(), C.y(), C.z());
    std::printf("  optical axis (lab)            %.6f %.6f %.6f  (the lab origin is %s the camera)\n", axis.x(),
                axis.y(), axis.z(), axis.dot(-C) > 0 ? "in front of" : "behind");
    std::printf("  cam_from_lab rows (x=+u, y=+v, z=axis)\n");
    for (int r = 0; r < 3; ++r) std::printf("                                %.9f %.9f %.9f\n", R(r, 0), R(r, 1), R(r, 2));
    std::printf("  principal point (px)          %.6f %.6f\n", pinhole.principal_point_px.x(),
                pinhole.principal_point_px.y());
    std::printf("  principal distance (px)       %.6f\n", pinhole.principal_distance_px);
    std::printf("  aspect ratio, skew (px)       %.9f %.6g\n", pinhole.aspect_ratio, pinhole.skew_px);
    // DLTcameraPosition reports the mean of the two axis scales; with skew the u scale is √(f² + s²).
    const double du = std::hypot(pinhole.principal_distance_px, pinhole.skew_px);
    const double dv = pinhole.principal_distance_px * pinhole.aspect_ratio;
    std::printf("  DLTdv principal distance (px) %.6f  (mean of du, dv; DLTdv prints it negative)\n", 0.5 * (du + dv));
  }
  return 0;
}

}  // namespace

Runner AddCameraCommand(CLI::App& app) {
  auto args = std::make_shared<CameraArgs>();
  app.add_option("--coefs", args->coefs_path, "DLT coefficients (11 rows x cameras)")->required();
  app.add_option("--origin", args->origin, "image origin the coefficients use: top-left or lower-left")
      ->capture_default_str();
  app.add_option("--image-height", args->image_height_px, "image height in pixels (needed with --origin lower-left)");
  return [args] { return RunCamera(*args); };
}

}  // namespace hoverlab::app
