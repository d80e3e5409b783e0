// The default moth of data/moth (the trimmed model and its quasi-steady derivatives) as a reduced
// model, for the flight-dynamics tests.
#pragma once

#include "sim/flight/aero_derivatives.h"
#include "sim/flight/reduced_model.h"
#include "sim/model/mass_properties.h"
#include "sim/model/moth_model.h"

namespace hoverlab::testing {

inline ReducedModel DefaultReducedModel() {
  const MothModel moth = LoadMothModel(HOVERLAB_DATA_DIR "/moth/manduca_trimmed.json");
  return MakeReducedModel(moth, ComputeMassProperties(moth),
                          ReadAeroDerivatives(HOVERLAB_DATA_DIR "/moth/derivatives_quasi_steady.json"));
}

}  // namespace hoverlab::testing
