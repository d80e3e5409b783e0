// The processes of an MPI launch (`mpirun -np N hoverlab sweep ...`, DESIGN.md §8), for commands
// whose work splits into independent pieces. Only app/ knows about MPI: the libraries run a share
// of the work they are given (sim/flight/sweep.h) and never communicate.
//
// MPI is joined only when a launcher started this process (it leaves OMPI_COMM_WORLD_SIZE or
// PMIX_RANK in the environment). Without one, the world is this one process and MPI is never
// initialised: OpenMPI's singleton start takes most of a second in a container, may warn about
// the network, and leaks at init, and the default must need no launcher.
#pragma once

#include <string>
#include <vector>

namespace hoverlab::app {

class MpiWorld {
 public:
  // Joins the launch if there is one (MPI_Init_thread, funnelled: only the main thread talks;
  // MPI already initialised by someone else, e.g. the CFD's HYPRE solver, is used as it is).
  MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  // MPI_Finalize, when this object initialised MPI.
  ~MpiWorld();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Collective: every rank's VALUES, at the root in rank order (elsewhere empty).
  std::vector<std::vector<double>> GatherAtRoot(const std::vector<double>& values) const;

  // For a failure on some ranks only, after the launch was joined, which would leave the others
  // waiting in a collective: prints "hoverlab: error (rank R of N): MESSAGE" and ends every rank
  // with STATUS. Without a launch it only prints and exits (app/ is the one place that may).
  [[noreturn]] void Abort(const std::string& message, int status) const;

 private:
  bool joined_ = false, owns_init_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace hoverlab::app
