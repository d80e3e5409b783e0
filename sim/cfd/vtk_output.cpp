#include "sim/cfd/vtk_output.h"

#include <bit>
#include <cstring>

namespace hoverlab::cfd {
namespace {

void PutFloat(std::string& out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  if constexpr (std::endian::native == std::endian::little) bits = __builtin_bswap32(bits);
  out.append(reinterpret_cast<const char*>(&bits), sizeof bits);
}

}  // namespace

std::string VtkRectilinearGrid(const Grid& grid, const FlowState& state, double density_kg_m3,
                               const std::vector<std::uint8_t>& solid, const std::string& title) {
  const int nx = grid.n(0), ny = grid.n(1), nz = grid.n(2);
  std::string out = "# vtk DataFile Version 3.0\n" + title.substr(0, 200) + "\nBINARY\nDATASET RECTILINEAR_GRID\n";
  out += "DIMENSIONS " + std::to_string(nx + 1) + " " + std::to_string(ny + 1) + " " + std::to_string(nz + 1) + "\n";
  const char* names[3] = {"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};
  for (int d = 0; d < 3; ++d) {
    out += std::string(names[d]) + " " + std::to_string(grid.n(d) + 1) + " float\n";
    for (int i = 0; i <= grid.n(d); ++i) PutFloat(out, grid.axis[d].face(i));
    out += "\n";
  }
  out += "CELL_DATA " + std::to_string(grid.cells()) + "\nVECTORS velocity_m_s float\n";
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        PutFloat(out, 0.5 * (state.vel[0](i, j, k) + state.vel[0](i + 1, j, k)));
        PutFloat(out, 0.5 * (state.vel[1](i, j, k) + state.vel[1](i, j + 1, k)));
        PutFloat(out, 0.5 * (state.vel[2](i, j, k) + state.vel[2](i, j, k + 1)));
      }
  out += "\nSCALARS pressure_Pa float 1\nLOOKUP_TABLE default\n";
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) PutFloat(out, density_kg_m3 * state.phi(i, j, k));
  if (!solid.empty()) {
    out += "\nSCALARS solid float 1\nLOOKUP_TABLE default\n";
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) PutFloat(out, solid[state.phi.index(i, j, k)]);
  }
  out += "\n";
  return out;
}

}  // namespace hoverlab::cfd
