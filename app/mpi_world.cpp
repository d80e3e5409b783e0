#include "app/mpi_world.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>

namespace hoverlab::app {
namespace {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx launchers (srun --mpi=pmix, prun) set PMIX_RANK.
bool StartedByLauncher() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK"); }

}  // namespace

MpiWorld::MpiWorld() {
  if (!StartedByLauncher()) return;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    owns_init_ = true;
  }
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (!owns_init_) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

std::vector<std::vector<double>> MpiWorld::GatherAtRoot(const std::vector<double>& values) const {
  if (!joined_) return {values};
  int count = static_cast<int>(values.size());
  std::vector<int> counts(root() ? size_ : 0), offsets(root() ? size_ : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (root()) {
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = total;
      total += counts[r];
    }
    all.resize(total);
  }
  MPI_Gatherv(values.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  std::vector<std::vector<double>> by_rank;
  for (int r = 0; r < static_cast<int>(counts.size()); ++r) {
    by_rank.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  }
  return by_rank;
}

void MpiWorld::Abort(const std::string& message, int status) const {
  std::fprintf(stderr, "hoverlab: error (rank %d of %d): %s\n", rank_, size_, message.c_str());
  std::fflush(stderr);
  if (joined_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

}  // namespace hoverlab::app
