#include "sim/cfd/poisson_solver.h"

#include "core/input_error.h"
#include "sim/cfd/multigrid.h"
#ifdef HOVERLAB_HAVE_HYPRE
#include "sim/cfd/hypre_poisson.h"
#endif

namespace hoverlab::cfd {

std::unique_ptr<PoissonSolver> MakePoissonSolver(const Grid& grid, const PoissonOptions& options) {
  switch (options.solver) {
    case PoissonSolverType::kMultigrid:
      return std::make_unique<PoissonMultigrid>(grid, options);
    case PoissonSolverType::kHypre:
#ifdef HOVERLAB_HAVE_HYPRE
      return std::make_unique<HyprePoisson>(grid, options);
#else
      throw InputError("poisson.solver: \"hypre\" is not built in (configure with -DHOVERLAB_HYPRE=ON)");
#endif
  }
  return nullptr;
}

}  // namespace hoverlab::cfd
