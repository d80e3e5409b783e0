// A scenario file (MODEL.md, "Scenarios"): which moth and derivatives, the controller and its
// normalised parameters, the perturbation, the duration and the step. Strict JSON (unknown keys
// refused with their path, ranges checked), parsed once here; relative paths are relative to the
// scenario file's folder.
//
//   {"name": "Case 1", "model": "../moth/manduca_trimmed.json",
//    "derivatives": "../moth/derivatives_quasi_steady.json", "aerodynamics": "linearised",
//    "controller": {"type": "neurosensory", "G_C_star": 0.2, "G_V_star": 0.1, "t_C_star": 0.1, "t_V_star": 1},
//    "perturbation": {"initial_tilt_deg": 10, "release_velocity_m_s": [0, 0],
//                     "pulse": {"force_N": [0, 0], "moment_Nm": 1e-5, "onset_wingbeats": 1, "width_wingbeats": 1}},
//    "duration_wingbeats": 20, "steps_per_wingbeat": 50, "divergence_cap_deg": 90, "notes": "..."}
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/json_reader.h"
#include "sim/flight/aero_derivatives.h"
#include "sim/flight/controller.h"
#include "sim/flight/flight_run.h"
#include "sim/flight/perturbation.h"
#include "sim/flight/reduced_model.h"

namespace hoverlab {

struct PulseSpec {
  Eigen::Vector2d force_in_lab_N = Eigen::Vector2d::Zero();
  double moment_Nm = 0;
  double onset_wingbeats = 0;
  double width_wingbeats = 1;
};

struct PerturbationSpec {
  double initial_tilt_deg = 0;  // body and wings together, nose-up positive
  Eigen::Vector2d release_velocity_m_s = Eigen::Vector2d::Zero();  // the hinge's lab (x, z) velocity at t = 0
  std::optional<PulseSpec> pulse;
};

// Ranges accepted for the normalised controller parameters: well beyond the study's maps
// (G_C* ≤ 0.29, G_V* ≤ 4.35, t_C* ≤ 1, t_V* ≤ 20), but bounded so that the step stays meaningful.
inline constexpr double kMaxRateGainStar = 1.0;
inline constexpr double kMaxAngleGainStar = 20.0;
inline constexpr double kMaxLatencyStar = 100.0;
// A release velocity (m/s, each lab component) is a hovering moth's: its within-wingbeat
// oscillation is ≈ 0.1 m/s.
inline constexpr double kMaxReleaseSpeed_m_s = 2.0;

struct Scenario {
  std::string path;  // the file it came from
  std::string name;
  std::string notes;
  std::string model_path, derivatives_path;  // resolved
  std::string aerodynamics = "linearised";
  ControllerSettings controller;
  PerturbationSpec perturbation;
  double duration_wingbeats = 20;
  int steps_per_wingbeat = 50;
  double divergence_cap_deg = 90;

  FlightRunOptions RunOptions() const;
  Perturbation<double> PerturbationInSi(double period_s) const;
};

// Throws InputError naming the file and the key.
Scenario LoadScenario(const std::string& path);
// The "controller" object of a scenario (type, and for neurosensory the four normalised gains and
// latencies), also read by the CFD's moth cases; throws InputError naming the key.
ControllerSettings ReadControllerSettings(const JsonObject& controller);
// The same object written back (what ReadControllerSettings reads).
nlohmann::ordered_json ControllerSettingsToJson(const ControllerSettings& controller);
// The effective scenario, as written next to every output.
nlohmann::ordered_json ScenarioToJson(const Scenario& scenario);

// The moth and derivatives files of SCENARIO as a reduced model; DERIVATIVES (optional) receives
// the file as read, for its trim values and provenance.
ReducedModel LoadScenarioModel(const Scenario& scenario, AeroDerivatives* derivatives = nullptr);

}  // namespace hoverlab
