// SPDX-License-Identifier: BSD-3-Clause
// StudyRanks without MPI: always one process.
#include "study_ranks.hpp"

namespace cli {

StudyRanks::StudyRanks() = default;
StudyRanks::~StudyRanks() = default;
std::string StudyRanks::describe() const { return "1 process (built without MPI)"; }
std::vector<double> StudyRanks::gather(const std::vector<double>& mine) const { return mine; }
void StudyRanks::abort_all(int) const {}

}  // namespace cli
