// SPDX-License-Identifier: BSD-3-Clause
// The processes sharing one `hexstruct study` run. Built with MPI (mpi_study_ranks.cpp) and
// launched by mpirun, they are the ranks of MPI_COMM_WORLD; otherwise (local_study_ranks.cpp,
// or a plain start) there is one. MPI is linked into the CLI only, never into libhexstruct.
#pragma once
#include <string>
#include <vector>

namespace cli {

class StudyRanks {
 public:
  /// Initialises MPI only when this process was started by an MPI launcher (OpenMPI's
  /// OMPI_COMM_WORLD_SIZE, or PMI_SIZE / PMIX_RANK in the environment), so a plain
  /// `hexstruct study` never touches MPI. Finalises in the destructor.
  StudyRanks();
  ~StudyRanks();
  StudyRanks(const StudyRanks&) = delete;
  StudyRanks& operator=(const StudyRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// "MPI, 4 ranks" or "1 process".
  std::string describe() const;
  /// Every rank's values concatenated in rank order, on rank 0; empty elsewhere.
  std::vector<double> gather(const std::vector<double>& mine) const;
  /// Ends every rank after a failure on one (MPI_Abort), so none waits forever in gather();
  /// returns normally when there is one process.
  void abort_all(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

}  // namespace cli
