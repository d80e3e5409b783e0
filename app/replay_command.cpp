// hoverlab replay TRIAL --out DIR: the whole chain on one trial folder, each stage run in-process
// exactly as its own command runs it (app/dispatch.h) —
//
//   calibrate (only without calibration/coefs.csv) → track (only without points/xypts.csv, or with
//   --track) → reconstruct → kinematics → fit → simulate the fitted model → gain and latency maps
//   with the fitted point → experiment beside simulation through camera k (snapshots, an MP4) →
//   a report (report.html with the figures, summary.json with the numbers).
//
// Everything is written under DIR.partial and renamed to DIR at the end (an older DIR is replaced
// then), so an interrupted replay leaves no mixture of old and new outputs; a rerun starts by
// removing a leftover DIR.partial.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "app/dispatch.h"
#include "app/progress_bar.h"
#include "app/replay_figures.h"
#include "calib/dltdv_files.h"
#include "core/csv.h"
#include "core/input_error.h"
#include "sim/flight/scenario.h"
#include "sim/render/line_plot.h"
#include "sim/render/replay_views.h"
#include "sim/render/video_writer.h"
#include "tracking/trial.h"

namespace hoverlab::app {
namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string trial_dir, out_dir, scenario_path;
  bool track = false, cfd = false, video = true;
  int camera = 1;
  std::vector<int> snapshots{1, 5, 10, 15};
  int map_cells = 30;
};

std::string Html(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// A number as both files show it: the report prints exactly what summary.json holds.
std::string Number(const nlohmann::json& value) {
  if (!value.is_number()) return "—";
  std::ostringstream out;
  out.precision(6);
  out << value.get<double>();
  return out.str();
}

std::string ReportHtml(const nlohmann::ordered_json& summary, const std::vector<std::string>& snapshots) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>hoverlab replay: "
    << Html(summary["trial"]["name"].get<std::string>()) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}img{max-width:100%}"
       "table{border-collapse:collapse}td,th{border:1px solid #aaa;padding:4px 8px;text-align:right}"
       ".warn{color:#a00}</style></head><body>\n";
  h << "<h1>Replay of " << Html(summary["trial"]["name"].get<std::string>()) << "</h1>\n";
  h << "<p>Trial folder <code>" << Html(summary["trial"]["folder"].get<std::string>()) << "</code>, "
    << Number(summary["trial"]["frames"]) << " frames at " << Number(summary["trial"]["frame_rate_hz"])
    << " fps; points " << Html(summary["stages"]["points"].get<std::string>()) << ".</p>\n";
  h << "<h2>Fitted controller (paper Eq. 15)</h2>\n<table id=\"estimates\"><tr><th>parameter</th><th>estimate</th>"
       "<th>95% interval</th><th>standard error</th></tr>\n";
  for (const auto& [key, value] : summary["fit"]["estimates"].items()) {
    const auto& ci = summary["fit"]["ci95"][key];
    h << "<tr><th>" << key << "</th><td data-key=\"" << key << "\">" << Number(value) << "</td><td>"
      << (ci.is_array() ? "[" + Number(ci[0]) + ", " + Number(ci[1]) + "]" : std::string("—")) << "</td><td>"
      << Number(summary["fit"]["standard_errors"][key]) << "</td></tr>\n";
  }
  h << "</table>\n<p>Identifiable: <b>" << (summary["fit"]["identifiable"].get<bool>() ? "yes" : "no")
    << "</b>; cost " << Number(summary["fit"]["cost"]) << ", residual σ "
    << Number(summary["fit"]["residual_sigma_deg"]) << "°, " << Html(summary["fit"]["termination"].get<std::string>())
    << ".</p>\n";
  for (const auto& w : summary["fit"]["warnings"]) h << "<p class=\"warn\">" << Html(w.get<std::string>()) << "</p>\n";
  h << "<h2>Measured against simulated</h2>\n<p>Body pitch RMS difference <span data-key=\"body_pitch_rms_deg\">"
    << Number(summary["comparison"]["body_pitch_rms_deg"]) << "</span>°, stroke plane "
    << "<span data-key=\"stroke_plane_rms_deg\">" << Number(summary["comparison"]["stroke_plane_rms_deg"])
    << "</span>°; simulated peak stroke-plane tilt <span data-key=\"peak_tilt_deg\">"
    << Number(summary["simulation"]["peak_tilt_deg"]) << "</span>°.</p>\n"
    << "<img src=\"comparison.png\" alt=\"measured and simulated pitch\">\n"
    << "<img src=\"parameters.png\" alt=\"fitted parameters with intervals\">\n";
  h << "<h2>Experiment beside simulation, camera " << Number(summary["views"]["camera"]) << "</h2>\n";
  for (const std::string& s : snapshots) h << "<figure><img src=\"" << s << "\"><figcaption>" << s << "</figcaption></figure>\n";
  if (summary["views"]["video"].is_string())
    h << "<p>Side by side for every frame: <a href=\"" << summary["views"]["video"].get<std::string>() << "\">"
      << summary["views"]["video"].get<std::string>() << "</a></p>\n";
  h << "<h2>Stability maps with the fitted controller (white circle)</h2>\n"
    << "<img src=\"maps/gains/map.png\" alt=\"gain map\"><img src=\"maps/latencies/map.png\" alt=\"latency map\">\n"
    << "<h2>Cost profiles along the latencies</h2>\n<img src=\"fit/profile_t_C.png\"><img src=\"fit/profile_t_V.png\">\n"
    << "<h2>Kinematics</h2>\n<img src=\"kinematics/kinematics.png\">\n"
    << "<p>Every number here is in <a href=\"summary.json\">summary.json</a>; the stages' own outputs are in "
       "their folders (reconstruct/, kinematics/, fit/, simulate/, maps/).</p>\n</body></html>\n";
  return h.str();
}

double RmsDifference(const std::string& fitted_csv, const std::string& residual_column) {
  const CsvTable t = ReadCsv(fitted_csv);
  std::size_t c = 0;
  while (c < t.header.size() && t.header[c] != residual_column) ++c;
  double sum = 0;
  int n = 0;
  for (const auto& row : t.rows) {
    if (std::isfinite(row[c])) sum += row[c] * row[c], ++n;
  }
  return n ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

int RunReplay(const ReplayArgs& args) {
  const fs::path trial(args.trial_dir);
  const TrialConfig config = ReadTrialConfig((trial / "trial.json").string());
  const std::string scenario_path =
      !args.scenario_path.empty() ? args.scenario_path : (trial / "scenario.json").string();
  if (!fs::exists(scenario_path)) {
    throw InputError::In(trial.string(), "no scenario.json (the moth model and the fit's start); give --scenario");
  }
  if (args.cfd) {
    throw InputError("--cfd: the coupled CFD replay of a fitted trial is not available in this build (the flying "
                     "moth in the CFD is issue 8); run without --cfd for the reduced model");
  }
  const fs::path out(args.out_dir);
  const fs::path stage = out.string() + ".partial";
  fs::remove_all(stage);
  fs::create_directories(stage);
  const int total = 10;
  int done = 0;
  ProgressBar bar("replay");
  const auto run = [&](const std::string& what, const std::vector<std::string>& command) {
    std::printf("== replay %d/%d: %s\n", done + 1, total, what.c_str());
    std::fflush(stdout);
    if (RunStage(command) != 0) throw InputError("replay: the stage '" + what + "' failed");
    bar.Update(++done, total);
  };
  const auto skip = [&](const std::string& what) {
    std::printf("== replay %d/%d: %s\n", done + 1, total, what.c_str());
    bar.Update(++done, total);
  };

  nlohmann::ordered_json stages;
  // 1. Calibration.
  std::string coefs = (trial / "calibration" / "coefs.csv").string();
  if (fs::exists(coefs)) {
    skip("calibration: " + coefs);
    stages["calibration"] = coefs;
  } else {
    fs::create_directories(stage / "calibration");
    coefs = (stage / "calibration" / "coefs.csv").string();
    run("calibrate", {"calibrate", "--object", (trial / "calibration" / "frame.csv").string(), "--points",
                      (trial / "calibration" / "cal_xypts.csv").string(), "--out", coefs, "--refine", "--report",
                      (stage / "calibration" / "calibration.json").string()});
    stages["calibration"] = "calibrated from calibration/frame.csv";
  }
  // 2. Points: digitized, or tracked from the seeds.
  std::string points = (trial / "points" / "xypts.csv").string();
  if (!args.track && fs::exists(points)) {
    skip("points: " + points);
    stages["points"] = "digitized (points/xypts.csv)";
  } else {
    points = (stage / "tracked_xypts.csv").string();
    run("track", {"track", "--trial", trial.string(), "--seeds", (trial / "points" / "seeds.csv").string(), "--out",
                  points});
    stages["points"] = "tracked from points/seeds.csv";
  }
  // 3.–7. The stages as their commands.
  fs::create_directories(stage / "reconstruct");
  run("reconstruct", {"reconstruct", "--coefs", coefs, "--points", points, "--origin", config.image_origin, "--out",
                      (stage / "reconstruct").string() + "/"});
  run("kinematics", {"kinematics", "--xyzpts", (stage / "reconstruct" / "xyzpts.csv").string(), "--trial",
                     (trial / "trial.json").string(), "--out", (stage / "kinematics").string()});
  run("fit", {"fit", "--scenario", scenario_path, "--kinematics", (stage / "kinematics" / "kinematics.csv").string(),
              "--out", (stage / "fit").string()});
  const std::string fitted = (stage / "fit" / "fitted_scenario.json").string();
  run("simulate the fitted model", {"simulate", "--scenario", fitted, "--out", (stage / "simulate").string()});
  // The maps run the study's 20 wingbeats per cell (t_V* reaches 20), whatever the trial's length.
  nlohmann::json map_scenario = ReadJsonFile(fitted);
  map_scenario["duration_wingbeats"] = std::max(20.0, map_scenario["duration_wingbeats"].get<double>());
  fs::create_directories(stage / "maps");
  const std::string maps = (stage / "maps" / "scenario.json").string();
  std::ofstream(maps) << map_scenario.dump(2) << '\n';
  const std::string n = std::to_string(args.map_cells);
  run("gain map", {"sweep", "--scenario", maps, "--vary", "gains", "--n", n, "--out", (stage / "maps" / "gains").string()});
  run("latency map",
      {"sweep", "--scenario", maps, "--vary", "latencies", "--n", n, "--out", (stage / "maps" / "latencies").string()});

  // 8. Experiment beside simulation through camera k.
  std::printf("== replay %d/%d: experiment beside simulation (camera %d)\n", done + 1, total, args.camera);
  SideBySideViews views_source(trial.string(), stage.string(), coefs, args.camera);
  const std::vector<FlightSample>& simulated = views_source.simulated();
  const int frames = views_source.frames();
  const double period = views_source.period_s(), fps = views_source.frame_rate_hz();
  const LabPlacement& placement = views_source.placement();
  nlohmann::ordered_json views;
  views["camera"] = args.camera;
  views["placement_origin_in_calibration_m"] = {placement.origin_in_calibration.x(), placement.origin_in_calibration.y(),
                                                placement.origin_in_calibration.z()};
  std::vector<std::string> snapshot_files;
  nlohmann::ordered_json nonblank = nlohmann::ordered_json::array();
  fs::create_directories(stage / "snapshots");
  for (int wingbeat : args.snapshots) {
    const int frame = static_cast<int>(std::lround(wingbeat * period * fps));
    if (frame < 0 || frame >= frames) continue;
    double recorded = 0, rendered = 0;
    const GreyImage view = views_source.Frame(frame, &recorded, &rendered);
    nonblank.push_back({recorded, rendered});
    const std::string name = "snapshots/wingbeat_" + std::to_string(wingbeat) + "_cam" + std::to_string(args.camera) + ".png";
    WritePng(view, (stage / name).string());
    snapshot_files.push_back(name);
  }
  views["snapshots"] = snapshot_files;
  views["snapshot_nonblank_fraction"] = nonblank;
  views["video"] = nullptr;
  if (args.video) {
    GreyVideoWriter writer((stage / "side_by_side.mp4").string(), fps, 2 * views_source.width() + 4,
                           views_source.height());
    for (int frame = 0; frame < frames; ++frame) writer.Write(views_source.Frame(frame));
    writer.Close();
    views["video"] = "side_by_side.mp4";
    views["video_frames"] = frames;
  }
  // The calibration the views used, for `hoverlab figure side-by-side` (relative: inside the replay).
  views["coefs"] = coefs.rfind(stage.string(), 0) == 0 ? fs::relative(coefs, stage).string()
                                                       : fs::absolute(coefs).lexically_normal().string();
  bar.Update(++done, total);

  // 9. Figures and the report.
  std::printf("== replay %d/%d: report\n", done + 1, total);
  const nlohmann::json fit = ReadJsonFile(stage / "fit" / "fit.json");
  WriteLinePlot(ComparisonFigure((stage / "kinematics" / "kinematics.csv").string(), simulated, fit, period),
                (stage / "comparison.png").string());
  WriteLinePlot(ParametersFigure(fit), (stage / "parameters.png").string());
  const nlohmann::json simulation = ReadJsonFile(stage / "simulate" / "summary.json");
  nlohmann::ordered_json summary;
  summary["trial"] = {{"name", config.name.empty() ? trial.filename().string() : config.name},
                      {"folder", fs::absolute(trial).lexically_normal().string()},
                      {"frames", ReadXyzpts((stage / "reconstruct" / "xyzpts.csv").string()).num_frames},
                      {"frame_rate_hz", fps}};
  summary["stages"] = stages;
  summary["scenario"] = fs::absolute(scenario_path).lexically_normal().string();
  summary["fit"] = {{"estimates", fit["estimates"]},     {"ci95", fit["ci95"]},
                    {"standard_errors", fit["standard_errors"]}, {"physical", fit["physical"]},
                    {"identifiable", fit["identifiable"]}, {"warnings", fit["warnings"]},
                    {"cost", fit["cost"]},               {"residual_sigma_deg", fit["residuals"]["sigma_deg"]},
                    {"termination", fit["termination"]}, {"iterations", fit["iterations"]}};
  summary["comparison"] = {
      {"body_pitch_rms_deg", RmsDifference((stage / "fit" / "fitted.csv").string(), "body_pitch_residual_deg")},
      {"stroke_plane_rms_deg", RmsDifference((stage / "fit" / "fitted.csv").string(), "stroke_plane_residual_deg")}};
  summary["simulation"] = {{"peak_tilt_deg", simulation["peak_tilt_deg"]},
                           {"peak_body_tilt_deg", simulation["peak_body_tilt_deg"]},
                           {"diverged", simulation["diverged"]},
                           {"growth_rate_per_s", simulation["growth_rate_per_s"]}};
  summary["views"] = views;
  summary["figures"] = {"comparison.png", "parameters.png", "maps/gains/map.png", "maps/latencies/map.png",
                        "fit/fit.png", "fit/residuals.png", "fit/profile_t_C.png", "fit/profile_t_V.png",
                        "kinematics/kinematics.png"};
  std::ofstream(stage / "summary.json") << summary.dump(2) << '\n';
  std::ofstream(stage / "report.html") << ReportHtml(summary, snapshot_files);
  bar.Update(++done, total);

  fs::remove_all(out);
  fs::rename(stage, out);
  std::printf("replay of %s: G_C* %s, G_V* %s, t_C* %s, t_V* %s%s\n", trial.string().c_str(),
              Number(fit["estimates"]["G_C_star"]).c_str(), Number(fit["estimates"]["G_V_star"]).c_str(),
              Number(fit["estimates"]["t_C_star"]).c_str(), Number(fit["estimates"]["t_V_star"]).c_str(),
              fit["identifiable"].get<bool>() ? "" : " (NOT identified)");
  std::printf("wrote %s/report.html and summary.json (%.1f s)\n", out.string().c_str(), bar.elapsed_s());
  return 0;
}

}  // namespace

Runner AddReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  app.add_option("trial", args->trial_dir, "trial folder (trial.json, calibration/, points/ or videos/)")->required();
  app.add_option("--out", args->out_dir, "output folder (replaced at the end of a successful replay)")->required();
  app.add_option("--scenario", args->scenario_path, "scenario: the model and the fit's start (default TRIAL/scenario.json)");
  app.add_flag("--track", args->track, "track the points from points/seeds.csv even where points/xypts.csv exists");
  app.add_flag("--cfd", args->cfd, "also simulate the fitted controller with the CFD");
  app.add_option("--camera", args->camera, "camera shown beside the simulation (1-based)")->capture_default_str();
  app.add_option("--snapshots", args->snapshots, "wingbeats of the side-by-side snapshots")->delimiter(',');
  app.add_option("--map-cells", args->map_cells, "cells per axis of the gain and latency maps")->capture_default_str();
  app.add_flag("!--no-video", args->video, "skip the side-by-side MP4");
  return [args] { return RunReplay(*args); };
}

}  // namespace hoverlab::app
