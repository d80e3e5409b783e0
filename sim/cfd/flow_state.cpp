#include "sim/cfd/flow_state.h"

namespace hoverlab::cfd {

FlowState MakeFlowState(const Grid& grid) {
  FlowState s;
  for (int d = 0; d < 3; ++d) {
    const int nx = grid.n(0) + (d == 0), ny = grid.n(1) + (d == 1), nz = grid.n(2) + (d == 2);
    s.vel[d] = Array3(nx, ny, nz);
    s.explicit_prev[d] = Array3(nx, ny, nz);
  }
  s.phi = Array3(grid.n(0), grid.n(1), grid.n(2));
  return s;
}

}  // namespace hoverlab::cfd
