// SPDX-License-Identifier: BSD-3-Clause
#include "study/study_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "quality/quality_statistic.hpp"
#include "study/perturbed_dataset.hpp"

namespace hxs {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string header(double w, double h, const std::string& title) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         num(w) + "\" height=\"" + num(h) + "\" viewBox=\"0 0 " + num(w) + " " + num(h) +
         "\" font-family=\"Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
         "<text x=\"" + num(w / 2) + "\" y=\"22\" font-size=\"16\" text-anchor=\"middle\">" + escape(title) + "</text>\n";
}

std::string text(double x, double y, const std::string& s, double size, const char* anchor, double rotate = 0,
                 const char* fill = "black") {
  std::string t = "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\" text-anchor=\"" + anchor +
                  "\" fill=\"" + fill + "\"";
  if (rotate != 0) t += " transform=\"rotate(" + num(rotate) + " " + num(x) + " " + num(y) + ")\"";
  return t + ">" + escape(s) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) + "\" stroke=\"" +
         stroke + "\" stroke-width=\"" + num(width) + "\"/>\n";
}

std::string rect(double x, double y, double w, double h, const std::string& fill) {
  return "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) + "\" fill=\"" + fill +
         "\"/>\n";
}

// White → red (r > 0) or white → blue (r < 0).
std::string diverging(double r) {
  const double a = std::clamp(std::abs(r), 0.0, 1.0);
  const int fade = static_cast<int>(std::lround(255 * (1 - a)));
  const int deep = static_cast<int>(std::lround(255 - 75 * a));
  char b[16];
  if (r >= 0) std::snprintf(b, sizeof b, "#%02x%02x%02x", deep, fade, fade);
  else std::snprintf(b, sizeof b, "#%02x%02x%02x", fade, fade, deep);
  return b;
}

const char* kGroupColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                              "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

const char* label_color(int column) {
  const auto& mins = controlled_minimum_statistics();
  const auto& avgs = controlled_average_statistics();
  if (std::find(mins.begin(), mins.end(), column) != mins.end()) return "#c00000";
  if (std::find(avgs.begin(), avgs.end(), column) != avgs.end()) return "#0030c0";
  return "black";
}

}  // namespace

std::string correlation_heat_map_svg(const Eigen::MatrixXd& c, const std::vector<std::string>& keys, const std::string& title) {
  const double cell = 14, left = 200, top = 210, n = static_cast<double>(c.rows());
  const double w = left + n * cell + 90, h = top + n * cell + 30;
  std::string s = header(w, h, title);
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    const std::string& key = i < static_cast<Eigen::Index>(keys.size()) ? keys[static_cast<size_t>(i)] : std::to_string(i);
    s += text(left - 4, top + (i + 0.75) * cell, key, 10, "end");
    s += text(left + (i + 0.7) * cell, top - 4, key, 10, "start", -90);
    for (Eigen::Index j = 0; j < c.cols(); ++j) {
      s += "<rect x=\"" + num(left + j * cell) + "\" y=\"" + num(top + i * cell) + "\" width=\"" + num(cell) + "\" height=\"" +
           num(cell) + "\" fill=\"" + diverging(c(i, j)) + "\"><title>" + escape(key) + " / " +
           escape(j < static_cast<Eigen::Index>(keys.size()) ? keys[static_cast<size_t>(j)] : std::to_string(j)) + ": r = " +
           num(c(i, j)) + "</title></rect>\n";
    }
  }
  // Legend: r from -1 to 1.
  const double lx = left + n * cell + 30, ly = top, lh = n * cell;
  for (int k = 0; k < 40; ++k) s += rect(lx, ly + k * lh / 40, 16, lh / 40 + 0.5, diverging(1.0 - 2.0 * (k + 0.5) / 40));
  s += text(lx + 20, ly + 10, "+1", 10, "start") + text(lx + 20, ly + lh / 2, "0", 10, "start") +
       text(lx + 20, ly + lh, "-1", 10, "start");
  return s + "</svg>\n";
}

std::string dendrogram_svg(const WardTree& tree, const std::vector<int>& groups, const std::vector<std::string>& keys,
                           const std::string& title) {
  const int64_t n = tree.num_leaves;
  const double step = 16, left = 60, top = 50, plot_h = 360, bottom = 200;
  const double w = left + n * step + 40, h = top + plot_h + bottom;
  std::string s = header(w, h, title);
  double max_h = 0;
  for (const WardMerge& m : tree.merges) max_h = std::max(max_h, m.height);
  if (!(max_h > 0)) max_h = 1;
  auto y_of = [&](double height) { return top + plot_h * (1.0 - height / max_h); };
  std::vector<double> x(static_cast<size_t>(2 * n - 1)), y(static_cast<size_t>(2 * n - 1), top + plot_h);
  std::vector<int> group_of(static_cast<size_t>(2 * n - 1), -1);
  for (int64_t p = 0; p < n; ++p) {
    const int64_t leaf = tree.leaf_order[static_cast<size_t>(p)];
    x[static_cast<size_t>(leaf)] = left + (p + 0.5) * step;
    group_of[static_cast<size_t>(leaf)] = groups.empty() ? -1 : groups[static_cast<size_t>(leaf)];
    const std::string& key = leaf < static_cast<int64_t>(keys.size()) ? keys[static_cast<size_t>(leaf)] : std::to_string(leaf);
    const int g = group_of[static_cast<size_t>(leaf)];
    s += text(x[static_cast<size_t>(leaf)] + 3, top + plot_h + 8, key, 10, "end", -90, g >= 0 ? kGroupColors[g % 10] : "black");
  }
  for (size_t m = 0; m < tree.merges.size(); ++m) {
    const WardMerge& g = tree.merges[m];
    const size_t id = static_cast<size_t>(n) + m, a = static_cast<size_t>(g.a), b = static_cast<size_t>(g.b);
    x[id] = 0.5 * (x[a] + x[b]);
    y[id] = y_of(g.height);
    group_of[id] = group_of[a] == group_of[b] ? group_of[a] : -1;
    const std::string color = group_of[id] >= 0 ? kGroupColors[group_of[id] % 10] : "#999999";
    s += line(x[a], y[a], x[a], y[id], color, 1.5) + line(x[b], y[b], x[b], y[id], color, 1.5) +
         line(x[a], y[id], x[b], y[id], color, 1.5);
  }
  // Height axis.
  s += line(left - 10, top, left - 10, top + plot_h, "black");
  for (int t = 0; t <= 4; ++t) {
    const double v = max_h * t / 4;
    s += line(left - 14, y_of(v), left - 10, y_of(v), "black") + text(left - 16, y_of(v) + 4, num(v), 10, "end");
  }
  s += text(16, top + plot_h / 2, "Ward dissimilarity (Eq. 7.4)", 11, "middle", -90);
  return s + "</svg>\n";
}

std::string parallel_coordinates_svg(const std::vector<double>& values, int64_t rows, const std::vector<std::string>& keys,
                                     const std::string& title, int64_t max_lines) {
  const int64_t cols = static_cast<int64_t>(keys.size());
  const double step = 24, left = 40, top = 50, plot_h = 380, bottom = 200;
  const double w = left + cols * step + 40, h = top + plot_h + bottom;
  const int64_t stride = rows > max_lines && max_lines > 0 ? (rows + max_lines - 1) / max_lines : 1;
  const std::string full_title =
      stride > 1 ? title + " (every " + std::to_string(stride) + "th of " + std::to_string(rows) + " samples)" : title;
  std::string s = header(w, h, full_title);
  std::vector<double> lo(static_cast<size_t>(cols), INFINITY), hi(static_cast<size_t>(cols), -INFINITY);
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < cols; ++j) {
      const double v = values[static_cast<size_t>(i * cols + j)];
      if (std::isfinite(v)) lo[static_cast<size_t>(j)] = std::min(lo[static_cast<size_t>(j)], v), hi[static_cast<size_t>(j)] = std::max(hi[static_cast<size_t>(j)], v);
    }
  for (int64_t i = 0; i < rows; i += stride) {
    std::string pts;
    for (int64_t j = 0; j < cols; ++j) {
      const double v = values[static_cast<size_t>(i * cols + j)];
      if (!std::isfinite(v)) continue;
      const double span = hi[static_cast<size_t>(j)] - lo[static_cast<size_t>(j)];
      const double t = span > 0 ? (v - lo[static_cast<size_t>(j)]) / span : 0.5;
      pts += num(left + (j + 0.5) * step) + "," + num(top + plot_h * (1 - t)) + " ";
    }
    s += "<polyline fill=\"none\" stroke=\"#3060a0\" stroke-opacity=\"0.12\" stroke-width=\"0.7\" points=\"" + pts + "\"/>\n";
  }
  for (int64_t j = 0; j < cols; ++j) {
    const double x = left + (j + 0.5) * step;
    s += line(x, top, x, top + plot_h, "#444444", 0.6);
    const char* color = j < kNumQualityStatistics ? label_color(static_cast<int>(j)) : "#207020";
    s += text(x + 3, top + plot_h + 8, keys[static_cast<size_t>(j)], 10, "end", -90, color);
  }
  s += text(left, h - 8, "red: controlled minimum statistics; blue: controlled averages; green: eigenvalues; axes span each column's range", 10, "start");
  return s + "</svg>\n";
}

std::string ranking_chart_svg(const ApplicationFindings& f) {
  const double bar_h = 12, label_w = 190, plot_w = 260, gap = 60, top = 60;
  const double w = 2 * (label_w + plot_w) + gap + 20, h = top + kNumQualityStatistics * bar_h + 60;
  std::string s = header(w, h, std::string(fem_application_name(f.app)) + ": statistics ranked by |r| with the eigenvalues");
  auto panel = [&](const std::vector<RankedMetric>& r, double x0, const std::string& name, double avg, double ext) {
    std::string p = text(x0 + label_w + plot_w / 2, top - 22, name, 13, "middle");
    p += text(x0 + label_w + plot_w / 2, top - 8,
              "mean |r|: averages " + num(avg) + ", minima/maxima " + num(ext), 10, "middle");
    for (size_t i = 0; i < r.size(); ++i) {
      const double y = top + i * bar_h;
      const QualityStatisticInfo& info = quality_statistic_info(r[i].statistic);
      const bool average = info.kind == StatisticKind::Average;
      p += text(x0 + label_w - 4, y + bar_h - 3, info.key, 10, "end", 0, average ? "#0030c0" : "black");
      p += rect(x0 + label_w, y + 1, plot_w * std::min(1.0, std::abs(r[i].r)), bar_h - 2, r[i].r >= 0 ? "#d04040" : "#4060d0");
      p += text(x0 + label_w + plot_w * std::min(1.0, std::abs(r[i].r)) + 3, y + bar_h - 3, num(r[i].r), 9, "start");
    }
    for (int t = 0; t <= 4; ++t)
      p += line(x0 + label_w + plot_w * t / 4, top, x0 + label_w + plot_w * t / 4, top + r.size() * bar_h, "#dddddd", 0.5);
    return p;
  };
  s += panel(f.max_ranking, 10, "Max.E.", f.max_average, f.max_extreme);
  s += panel(f.min_ranking, 10 + label_w + plot_w + gap, "Min.E.", f.min_average, f.min_extreme);
  s += text(10, h - 12, "bars: |r| (red r > 0, blue r < 0); blue labels: average statistics", 10, "start");
  return s + "</svg>\n";
}

}  // namespace hxs
