#include "sim/flight/aero_derivatives.h"

#include <nlohmann/json.hpp>

#include "core/json_reader.h"

namespace hoverlab {

AeroDerivatives ReadAeroDerivatives(const std::string& path) {
  const JsonObject root = JsonObject::Load(path);
  AeroDerivatives d;
  d.aero = root.String("aero");
  if (d.aero != "quasi-steady" && d.aero != "cfd") root.Fail("aero", "expected \"quasi-steady\" or \"cfd\"");
  d.model = root.String("model", "");
  d.reference_point = root.String("reference_point");
  if (d.reference_point != "hinge") root.Fail("reference_point", "expected \"hinge\" (the point the reduced model uses)");
  d.frame = root.String("frame");
  if (d.frame != "stroke_plane") root.Fail("frame", "expected \"stroke_plane\"");
  const JsonObject trim = root.Object("trim");
  d.trim_force_N = trim.Vector2("F_s");
  d.trim_moment_Nm = trim.Number("M");
  trim.Finish();
  d.D_F = root.Matrix("D_F", 2, 3);
  d.D_M = root.Matrix("D_M", 1, 3);
  const JsonObject deltas = root.Object("deltas");
  d.delta_u_m_s = deltas.PositiveNumber("u_m_s");
  d.delta_w_m_s = deltas.PositiveNumber("w_m_s");
  d.delta_q_rad_s = deltas.PositiveNumber("q_rad_s");
  deltas.Finish();
  if (root.Has("units")) root.String("units");
  if (root.Has("notes")) root.String("notes");
  root.Finish();
  return d;
}

std::string AeroDerivativesToJson(const AeroDerivatives& d) {
  nlohmann::ordered_json root;
  root["aero"] = d.aero;
  root["model"] = d.model;
  root["reference_point"] = d.reference_point;
  root["frame"] = d.frame;
  root["trim"] = {{"F_s", {d.trim_force_N.x(), d.trim_force_N.y()}}, {"M", d.trim_moment_Nm}};
  root["D_F"] = {{d.D_F(0, 0), d.D_F(0, 1), d.D_F(0, 2)}, {d.D_F(1, 0), d.D_F(1, 1), d.D_F(1, 2)}};
  root["D_M"] = {{d.D_M(0, 0), d.D_M(0, 1), d.D_M(0, 2)}};
  root["deltas"] = {{"u_m_s", d.delta_u_m_s}, {"w_m_s", d.delta_w_m_s}, {"q_rad_s", d.delta_q_rad_s}};
  root["units"] = "F_s N, M N*m (nose-up positive) about the hinge in the stroke-plane frame; D_F N/(m/s) for u, w "
                  "and N/(rad/s) for q; D_M N*m/(m/s) and N*m/(rad/s)";
  return root.dump(2) + "\n";
}

}  // namespace hoverlab
