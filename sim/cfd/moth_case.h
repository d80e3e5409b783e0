// The "moth" section of a CFD case (case_file.h): the flapping moth of sim/model as moving
// immersed bodies, with its body held fixed or free in the longitudinal plane under a controller.
//   "moth": { "model": "../moth/manduca_trimmed.json",     the moth model, relative to the case
//             "hinge_m": [0, 0, 0],                          initial hinge position, lab
//             "motion": "fixed" | "free" | "prescribed",     body held, free and coupled, or a steady
//                                                            motion (below)
//             "dof": 3 | 6,                                  free only: 3 = longitudinal (x, z, pitch),
//                                                            6 = the body free in space, the stroke
//                                                            plane on the hinge about its y axis
//                                                            (six_dof_dynamics.h); default 3
//             "velocity_m_s": [vx, vz], "pitch_rate_rad_s": q,   prescribed: the hinge moves at
//                                                            this lab velocity, body and stroke plane
//                                                            pitch together at q about the hinge;
//                                                            free: the hinge's velocity at t = 0
//                                                            (velocity only; default at rest)
//             "controller": { "type": "open_loop" | "idealised" | "neurosensory",
//                             "G_C_star", "G_V_star", "t_C_star", "t_V_star" },   free only
//             "initial_tilt_deg": 0,                         pitch-up of body and wings at t = 0
//             "wing_thickness_cells": 2,                     plate thickness in finest cells (≥ 2)
//             "mesh": { "body_stations": 40, "body_ring": 24, "wing_stations": 40 } }
// The time step should resolve the wingbeat (the study: 700 steps per wingbeat at 128³).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/json_reader.h"
#include "sim/cfd/grid.h"
#include "sim/cfd/moth_bodies.h"
#include "sim/flight/controller.h"

namespace hoverlab::cfd {

struct MothCfdSetup {
  enum class Motion { kFixed, kFree, kPrescribed };
  std::string model_path;  // resolved against the case file's folder
  Eigen::Vector3d hinge_m = Eigen::Vector3d::Zero();
  Motion motion = Motion::kFixed;
  ControllerSettings controller;  // free motion only
  int dof = 3;                    // free motion only: 3 (CoupledMothFlight) or 6 (CoupledMothFlight6Dof)
  // Prescribed motion (the CFD derivatives, cfd_derivatives.h): from the hover posture (plus the
  // initial tilt) at t = 0, hinge velocity (x, z) in the lab and pitch rate, both constant. Free
  // motion: the hinge velocity at t = 0 (a moth released from rest at phase 0 drifts at minus the
  // mean of its within-wingbeat velocity oscillation; data/cases/PROVENANCE.md).
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();
  double pitch_rate_rad_s = 0;
  // The time the prescribed motion starts from the hover posture (a run continued from a
  // developed flow, cfd_derivatives.h); not a case-file key.
  double motion_start_s = 0;
  double initial_tilt_deg = 0;
  double wing_thickness_cells = 2;
  MothMeshOptions mesh;  // wing_thickness_m is set from the grid (WingThickness)

  // The wings' thickness on GRID: wing_thickness_cells times the finest spacing.
  double WingThickness(const Grid& grid) const { return wing_thickness_cells * grid.min_width(); }
};

const char* MothMotionName(MothCfdSetup::Motion motion);  // as in the case file
// Throws InputError naming the key (paths relative to FOLDER).
MothCfdSetup ParseMothSetup(const JsonObject& moth, const std::filesystem::path& folder);
nlohmann::json MothSetupToJson(const MothCfdSetup& setup);

}  // namespace hoverlab::cfd
