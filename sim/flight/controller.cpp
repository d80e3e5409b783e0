#include "sim/flight/controller.h"

namespace hoverlab {

std::string ControllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::kOpenLoop:
      return "open_loop";
    case ControllerType::kIdealised:
      return "idealised";
    case ControllerType::kNeurosensory:
      return "neurosensory";
  }
  return "?";
}

HingeMode HingeModeOf(ControllerType type) {
  switch (type) {
    case ControllerType::kOpenLoop:
      return HingeMode::kLocked;
    case ControllerType::kIdealised:
      return HingeMode::kStrokePlaneHeld;
    case ControllerType::kNeurosensory:
      return HingeMode::kFree;
  }
  return HingeMode::kFree;
}

NeurosensoryGains<double> GainsInSi(const ControllerSettings& settings, const ReducedModel& model) {
  NeurosensoryGains<double> gains;
  gains.G_C = settings.G_C_star * model.rate_gain_scale();
  gains.G_V = settings.G_V_star * model.angle_gain_scale();
  gains.t_C_s = settings.t_C_star * model.period_s;
  gains.t_V_s = settings.t_V_star * model.period_s;
  return gains;
}

}  // namespace hoverlab
