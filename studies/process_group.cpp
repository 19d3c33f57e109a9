#include "studies/process_group.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#ifdef TPN_WITH_MPI
#include <mpi.h>
#endif

namespace tpn::studies {
namespace {

bool UnderLauncher() {
  const std::array<const char*, 3> launcher = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"};
  return std::any_of(launcher.begin(), launcher.end(),
                     [](const char* name) { return std::getenv(name) != nullptr; });
}

}  // namespace

bool BuiltWithMpi() {
#ifdef TPN_WITH_MPI
  return true;
#else
  return false;
#endif
}

ProcessGroup::ProcessGroup([[maybe_unused]] int* argc, [[maybe_unused]] char*** argv) {
#ifdef TPN_WITH_MPI
  if (!UnderLauncher()) return;
  int provided = 0;  // MPI is called from the main thread only; cases run in oneTBB threads
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)UnderLauncher;
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef TPN_WITH_MPI
  if (mpi_) MPI_Finalize();
#endif
}

void ProcessGroup::Barrier() const {
#ifdef TPN_WITH_MPI
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

double ProcessGroup::Sum(double value) const {
#ifdef TPN_WITH_MPI
  if (mpi_) {
    double total = 0;
    MPI_Allreduce(&value, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return total;
  }
#endif
  return value;
}

}  // namespace tpn::studies
