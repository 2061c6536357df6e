// SPDX-License-Identifier: BSD-3-Clause
#include "study/write_study_outputs.hpp"

#include <cctype>
#include <cstdio>
#include <set>
#include <string>

#include "core/io/atomic_file_writer.hpp"
#include "quality/quality_statistic.hpp"
#include "study/study_charts.hpp"

namespace hxs {
namespace {

std::string fixed(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else o += c;
  }
  return o + "\"";
}

void write_file(const std::string& path, const std::string& content) {
  AtomicFileWriter w(path);
  w.write(content);
  w.commit();
}

std::vector<std::string> file_stems(const std::vector<StudyModel>& models) {
  std::vector<std::string> stems;
  std::set<std::string> used;
  for (const StudyModel& m : models) {
    std::string s;
    for (char c : m.name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
    if (s.empty()) s = "model";
    std::string unique = s;
    for (int k = 2; used.count(unique); ++k) unique = s + "_" + std::to_string(k);
    used.insert(unique);
    stems.push_back(unique);
  }
  return stems;
}

std::string csv_matrix(const Eigen::MatrixXd& c, const std::vector<std::string>& keys) {
  std::string s = "metric";
  for (const std::string& k : keys) s += "," + k;
  s += "\n";
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    s += keys[static_cast<size_t>(i)];
    for (Eigen::Index j = 0; j < c.cols(); ++j) s += "," + fixed(c(i, j), 6);
    s += "\n";
  }
  return s;
}

std::string ranked_json(const std::vector<RankedMetric>& r) {
  std::string s = "[";
  for (size_t i = 0; i < r.size(); ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", r[i].r);
    s += std::string(i ? ", " : "") + "{\"metric\": " + json_string(quality_statistic_info(r[i].statistic).key) + ", \"r\": " + b + "}";
  }
  return s + "]";
}

std::string g17(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string yes_no(bool v) { return v ? "holds" : "does not hold"; }

}  // namespace

void write_study_outputs(const std::string& folder, const std::vector<StudyModel>& models, const StudyAnalysis& a,
                         double seconds) {
  const std::string dir = folder.empty() ? "." : folder;
  const std::vector<std::string> stems = file_stems(models);
  const std::vector<std::string>& keys = a.keys;
  const int64_t cols = static_cast<int64_t>(keys.size());
  int64_t total = 0;
  for (int64_t u : a.model_used_samples) total += u;

  // Groups as lists of keys, in matrix order within each group.
  std::vector<std::vector<std::string>> clusters(static_cast<size_t>(a.k));
  for (int64_t j = 0; j < cols; ++j) clusters[static_cast<size_t>(a.groups[static_cast<size_t>(j)])].push_back(keys[static_cast<size_t>(j)]);

  std::string j = "{\n  \"samples\": " + std::to_string(total) + ",\n  \"models\": [";
  for (size_t m = 0; m < models.size(); ++m)
    j += std::string(m ? ", " : "") + "{\"name\": " + json_string(models[m].name) + ", \"hexes\": " +
         std::to_string(models[m].num_hexes) + ", \"minimum_samples\": " + std::to_string(models[m].num_minimum_samples) +
         ", \"average_samples\": " + std::to_string(models[m].num_samples) + ", \"samples_used\": " +
         std::to_string(a.model_used_samples[m]) + "}";
  j += "],\n  \"metrics\": [";
  for (int64_t c = 0; c < cols; ++c) j += std::string(c ? ", " : "") + json_string(keys[static_cast<size_t>(c)]);
  j += "],\n  \"applications\": [";
  for (size_t p = 0; p < a.apps.size(); ++p) j += std::string(p ? ", " : "") + json_string(fem_application_name(a.apps[p]));
  j += "],\n  \"correlation\": [\n";
  for (int64_t r = 0; r < cols; ++r) {
    j += "    [";
    for (int64_t c = 0; c < cols; ++c) j += std::string(c ? ", " : "") + g17(a.correlation(r, c));
    j += r + 1 < cols ? "],\n" : "]\n";
  }
  j += "  ],\n  \"clusters\": [";
  for (size_t g = 0; g < clusters.size(); ++g) {
    j += std::string(g ? ", " : "") + "[";
    for (size_t i = 0; i < clusters[g].size(); ++i) j += std::string(i ? ", " : "") + json_string(clusters[g][i]);
    j += "]";
  }
  j += "],\n  \"rankings\": {";
  for (size_t p = 0; p < a.findings.size(); ++p) {
    const ApplicationFindings& f = a.findings[p];
    j += std::string(p ? ",\n" : "\n") + "    " + json_string(fem_application_name(f.app)) + ": {\"max_eigen\": " +
         ranked_json(f.max_ranking) + ",\n      \"min_eigen\": " + ranked_json(f.min_ranking) + "}";
  }
  j += "\n  },\n  \"findings\": {";
  for (size_t p = 0; p < a.findings.size(); ++p) {
    const ApplicationFindings& f = a.findings[p];
    j += std::string(p ? ",\n" : "\n") + "    " + json_string(fem_application_name(f.app)) +
         ": {\"max_eigen_mean_abs_r_average\": " + g17(f.max_average) + ", \"max_eigen_mean_abs_r_extreme\": " +
         g17(f.max_extreme) + ", \"min_eigen_mean_abs_r_average\": " + g17(f.min_average) +
         ", \"min_eigen_mean_abs_r_extreme\": " + g17(f.min_extreme) + ", \"max_eigen_mean_abs_r\": " + g17(f.max_all) +
         ", \"min_eigen_mean_abs_r\": " + g17(f.min_all) + ", \"averages_stronger\": " +
         ((f.max_average > f.max_extreme && f.min_average > f.min_extreme) ? "true" : "false") +
         ", \"max_eigen_stronger\": " + (f.max_all > f.min_all ? "true" : "false") + "}";
  }
  j += "\n  },\n  \"seconds\": " + fixed(seconds, 3) + "\n}\n";
  write_file(dir + "/summary.json", j);

  // report.md: the findings in words and numbers.
  std::string r = "# Metric study report\n\n";
  r += std::to_string(models.size()) + " model(s), " + std::to_string(total) + " samples in the correlation, " +
       fixed(seconds, 1) + " s.\n\n| model | hexes | Hmin | Have | used |\n|---|---|---|---|---|\n";
  for (size_t m = 0; m < models.size(); ++m)
    r += "| " + models[m].name + " | " + std::to_string(models[m].num_hexes) + " | " +
         std::to_string(models[m].num_minimum_samples) + " | " + std::to_string(models[m].num_samples) + " | " +
         std::to_string(a.model_used_samples[m]) + " |\n";
  r += "\nDissertation §7.2.2.4: (1) average statistics correlate more strongly with the eigenvalues than "
       "minimum/maximum ones; (2) correlations with Max.E. are stronger than with Min.E. Mean |r| over the 18 "
       "average and the 20 minimum/maximum statistics (averaged correlation matrix):\n\n"
       "| application | Max.E. avg | Max.E. min/max | Min.E. avg | Min.E. min/max | (1) | Max.E. all | Min.E. all | (2) | top for Max.E. | top for Min.E. |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ApplicationFindings& f : a.findings)
    r += std::string("| ") + fem_application_name(f.app) + " | " + fixed(f.max_average, 3) + " | " + fixed(f.max_extreme, 3) +
         " | " + fixed(f.min_average, 3) + " | " + fixed(f.min_extreme, 3) + " | " +
         yes_no(f.max_average > f.max_extreme && f.min_average > f.min_extreme) + " | " + fixed(f.max_all, 3) + " | " +
         fixed(f.min_all, 3) + " | " + yes_no(f.max_all > f.min_all) + " | " +
         quality_statistic_info(f.max_ranking[0].statistic).key + " (" + fixed(f.max_ranking[0].r, 3) + ") | " +
         quality_statistic_info(f.min_ranking[0].statistic).key + " (" + fixed(f.min_ranking[0].r, 3) + ") |\n";
  r += "\nClusters (Ward, k = " + std::to_string(a.k) + "):\n\n";
  for (size_t g = 0; g < clusters.size(); ++g) {
    r += std::to_string(g + 1) + ". ";
    for (size_t i = 0; i < clusters[g].size(); ++i) r += (i ? ", " : "") + clusters[g][i];
    r += "\n";
  }
  write_file(dir + "/report.md", r);

  write_file(dir + "/correlation.csv", csv_matrix(a.correlation, keys));
  std::string cl = "metric,group\n";
  for (int64_t c = 0; c < cols; ++c) cl += keys[static_cast<size_t>(c)] + "," + std::to_string(a.groups[static_cast<size_t>(c)] + 1) + "\n";
  write_file(dir + "/clusters.csv", cl);
  for (size_t m = 0; m < models.size(); ++m) {
    if (models.size() > 1) write_file(dir + "/correlation_" + stems[m] + ".csv", csv_matrix(a.model_correlations[m], keys));
    std::string s;
    for (int64_t c = 0; c < cols; ++c) s += (c ? "," : "") + keys[static_cast<size_t>(c)];
    s += "\n";
    for (int64_t i = 0; i < models[m].num_samples; ++i) {
      for (int64_t c = 0; c < cols; ++c) s += (c ? "," : "") + g17(models[m].values[static_cast<size_t>(i * cols + c)]);
      s += "\n";
    }
    write_file(dir + "/samples_" + stems[m] + ".csv", s);
    write_file(dir + "/parallel_coordinates_" + stems[m] + ".svg",
               parallel_coordinates_svg(models[m].values, models[m].num_samples, keys,
                                        models[m].name + ": " + std::to_string(models[m].num_samples) + " samples"));
  }
  for (const ApplicationFindings& f : a.findings) {
    std::string s = "rank,max_eigen_metric,max_eigen_r,min_eigen_metric,min_eigen_r\n";
    for (size_t i = 0; i < f.max_ranking.size(); ++i)
      s += std::to_string(i + 1) + "," + quality_statistic_info(f.max_ranking[i].statistic).key + "," + fixed(f.max_ranking[i].r, 6) +
           "," + quality_statistic_info(f.min_ranking[i].statistic).key + "," + fixed(f.min_ranking[i].r, 6) + "\n";
    write_file(dir + "/ranking_" + fem_application_name(f.app) + ".csv", s);
    write_file(dir + "/ranking_" + fem_application_name(f.app) + ".svg", ranking_chart_svg(f));
  }
  const std::string what = models.size() > 1 ? "averaged correlation of " + std::to_string(models.size()) + " models"
                                             : "correlation of " + models[0].name;
  write_file(dir + "/correlation.svg", correlation_heat_map_svg(a.correlation, keys, what));
  write_file(dir + "/dendrogram.svg", dendrogram_svg(a.tree, a.groups, keys, "Ward clustering of |C|, " + std::to_string(a.k) + " groups"));
}

}  // namespace hxs
