// SPDX-License-Identifier: BSD-3-Clause
// Writes a study's results into a folder, each file atomically:
//   summary.json   samples, models, metrics (column keys in matrix order), applications,
//                  correlation (C̄ as rows), clusters (lists of keys), rankings, findings, seconds
//   report.md      the qualitative findings of §7.2.2.4 checked, with their numbers
//   correlation.csv, correlation_<model>.csv (several models), clusters.csv,
//   samples_<model>.csv (one row per sample), ranking_<app>.csv
//   correlation.svg, dendrogram.svg, parallel_coordinates_<model>.svg, ranking_<app>.svg
#pragma once
#include <string>
#include <vector>

#include "study/study_analysis.hpp"

namespace hxs {

/// Model names become file-name stems: characters outside [A-Za-z0-9_-] turn into '_' and a
/// repeated stem gets "_2", "_3", ... Throws Error(Io) naming the file that could not be
/// written (the folder must exist).
void write_study_outputs(const std::string& folder, const std::vector<StudyModel>& models, const StudyAnalysis& analysis,
                         double seconds);

}  // namespace hxs
