// hoverlab figure: figures on their own. `wingbeat` draws one wingbeat of the quasi-steady moth
// like the study's Fig. 6a: the wingtip path seen from the moth's right side (lab x forward, z
// up, hinge at the origin, hover posture), the instantaneous aerodynamic force of the wing pair
// as arrows from the tip, and the path of the centre of pressure.
#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "core/atomic_output.h"
#include "sim/flight/quasi_steady.h"
#include "sim/model/mass_properties.h"
#include "sim/render/line_plot.h"

namespace hoverlab::app {
namespace {

struct WingbeatArgs {
  std::string model_path, out_path;
  int arrows = 24;
};

int RunWingbeat(const WingbeatArgs& args) {
  const MothModel model = LoadMothModel(args.model_path);
  const double beta = model.stroke_plane_rad;
  auto to_lab = [&](const Eigen::Vector3d& s) {  // stroke-plane (x_s, z_s) → lab (x, z), in mm
    return Eigen::Vector2d(1e3 * (std::cos(beta) * s.x() - std::sin(beta) * s.z()),
                           1e3 * (std::sin(beta) * s.x() + std::cos(beta) * s.z()));
  };
  LinePlot plot;
  plot.title = "one wingbeat: force on the wings along the wingtip path";
  plot.x_label = "x (mm, forward)";
  plot.y_label = "z (mm, up)";
  plot.equal_axes = true;
  PlotSeries tip{"wingtip path", {}, {}, "b-2"}, cop{"centre of pressure", {}, {}, "r-1"};
  const int samples = 200;
  const double weight = model.total_mass_kg * model.gravity_m_s2;
  const double mm_per_weight = 0.5e3 * model.wing.length_m;  // an arrow of the weight is half a wing long
  const PoseFunction pose = ModelPose(model);
  for (int k = 0; k <= samples; ++k) {
    const double t = model.period_s * k / samples;
    const WingPose p = pose(t);
    const WingAxes axes = LeftWingAxes(p.positional_rad, p.elevation_rad, p.feathering_rad);
    const Eigen::Vector2d tip_lab = to_lab(model.wing.length_m * axes.span);
    tip.x.push_back(tip_lab.x());
    tip.y.push_back(tip_lab.y());
    const WingLoads loads = PairLoadsAt(model, t, BodyMotion{});
    const Eigen::Vector2d cop_lab = to_lab(loads.center_of_pressure_m);
    cop.x.push_back(cop_lab.x());
    cop.y.push_back(cop_lab.y());
    if (k < samples && k % (samples / args.arrows) == 0) {
      const Eigen::Vector2d f = to_lab(loads.force_N) * (mm_per_weight / weight / 1e3);
      plot.arrows.push_back({tip_lab.x(), tip_lab.y(), tip_lab.x() + f.x(), tip_lab.y() + f.y(), "k-A"});
    }
  }
  PlotSeries hinge{"hinge", {0.0}, {0.0}, "k s"};
  plot.series = {tip, cop, hinge};
  AtomicOutputGroup outputs;
  WriteLinePlot(plot, outputs.Reserve(args.out_path));
  outputs.Commit();
  std::printf("wrote %s (arrows: force of the wing pair, the weight drawn half a wing long)\n", args.out_path.c_str());
  return 0;
}

}  // namespace

Runner AddFigureCommand(CLI::App& app) {
  app.require_subcommand(1);
  auto args = std::make_shared<WingbeatArgs>();
  CLI::App* wingbeat = app.add_subcommand("wingbeat", "one wingbeat: forces along the wingtip path (Fig. 6a)");
  wingbeat->add_option("--model", args->model_path, "moth model (trimmed)")->required();
  wingbeat->add_option("--out", args->out_path, "figure (.png or .svg)")->required();
  wingbeat->add_option("--arrows", args->arrows, "force arrows per wingbeat")->capture_default_str()->check(CLI::Range(1, 200));
  return [args] { return RunWingbeat(*args); };
}

}  // namespace hoverlab::app
