// Zero-phase low-pass filtering of 3D tracks: a Gaussian FIR filter (GSL's gsl_filter_gaussian)
// applied forwards and symmetric in time, run by run over the finite stretches of the track.
// The Gaussian's −3 dB point is f_c = √(ln 2)/(2π σ_t) ≈ 0.1325/σ_t, so a cutoff sets σ_t; at
// 1000 fps and f_c = 25 Hz, σ_t = 5.3 ms and white noise falls by a factor 1/√(2σ√π) ≈ 0.23.
// At the ends the track is extended by its end values (GSL_FILTER_END_PADVALUE), so a constant
// passes unchanged; within 3σ_t of an end the output leans towards the end value.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoverlab {

// Returns the filtered track; CUTOFF_HZ <= 0 returns it unchanged.
std::vector<Eigen::Vector3d> LowPassGaussian(const std::vector<Eigen::Vector3d>& points, double cutoff_hz,
                                             double frame_rate_hz);

}  // namespace hoverlab
