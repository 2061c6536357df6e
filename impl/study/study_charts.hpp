// SPDX-License-Identifier: BSD-3-Clause
// The study's pictures as standalone SVG 1.1 documents (any browser or viewer shows them):
// the correlation heat map (Fig. 7.4), the Ward dendrogram with its k groups (Fig. 7.5), the
// parallel coordinates of the samples' values (Fig. 7.1) and the rankings by |r| with Max.E.
// and Min.E. (Figs. 7.7–7.12).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "study/study_analysis.hpp"
#include "study/ward_clustering.hpp"

namespace hxs {

/// Red for r > 0, blue for r < 0, darker for larger |r|; `keys` label rows and columns.
std::string correlation_heat_map_svg(const Eigen::MatrixXd& correlation, const std::vector<std::string>& keys,
                                     const std::string& title);

/// Leaves in tree.leaf_order, merge heights (Eq. 7.4) on a linear axis; the links inside
/// each of the groups (cut_ward_tree) drawn in its colour, the rest in grey.
std::string dendrogram_svg(const WardTree& tree, const std::vector<int>& groups, const std::vector<std::string>& keys,
                           const std::string& title);

/// One polyline per sample over one vertical axis per column (each scaled to the column's
/// range over the samples). Labels of the controlled minimum statistics are red, of the
/// controlled average ones blue. At most `max_lines` samples are drawn (evenly spaced; the
/// title says so when fewer than all).
std::string parallel_coordinates_svg(const std::vector<double>& values, int64_t rows, const std::vector<std::string>& keys,
                                     const std::string& title, int64_t max_lines = 2000);

/// Two panels for one application: the 38 statistics ranked by |r| with Max.E. and with Min.E.
std::string ranking_chart_svg(const ApplicationFindings& findings);

}  // namespace hxs
