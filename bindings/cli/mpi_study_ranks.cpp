// SPDX-License-Identifier: BSD-3-Clause
// StudyRanks over MPI_COMM_WORLD (OpenMPI from Debian).
#include <mpi.h>

#include <cstdlib>
#include <string>

#include "study_ranks.hpp"

namespace cli {
namespace {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace

StudyRanks::StudyRanks() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

StudyRanks::~StudyRanks() {
  if (mpi_) MPI_Finalize();
}

std::string StudyRanks::describe() const {
  return mpi_ ? "MPI, " + std::to_string(size_) + " rank" + (size_ == 1 ? "" : "s") : "1 process";
}

std::vector<double> StudyRanks::gather(const std::vector<double>& mine) const {
  if (!mpi_ || size_ == 1) return mine;
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (rank_ == 0) {
    int total = 0;
    for (int r = 0; r < size_; ++r) offsets[static_cast<size_t>(r)] = total, total += counts[static_cast<size_t>(r)];
    all.resize(static_cast<size_t>(total));
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

void StudyRanks::abort_all(int code) const {
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

}  // namespace cli
