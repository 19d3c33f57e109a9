// The processes a study's cases are shared among: the MPI ranks when `tpn study` runs under
// mpirun (OpenMPI; a build with TPN_WITH_MPI), else this process alone. MPI is started only
// when the environment shows a launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), so a
// plain `tpn study` never pays for it or depends on its runtime.
#pragma once

namespace tpn::studies {

class ProcessGroup {
 public:
  ProcessGroup(int* argc, char*** argv);  // MPI_Init under a launcher; nothing otherwise
  ~ProcessGroup();                        // MPI_Finalize when it was started
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool distributed() const { return mpi_; }

  void Barrier() const;  // every rank has reached it (no-op alone)
  // The sum over the ranks of `value`, on every rank.
  [[nodiscard]] double Sum(double value) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

// True when this build can distribute cases with MPI.
bool BuiltWithMpi();

}  // namespace tpn::studies
