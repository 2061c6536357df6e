// SPDX-License-Identifier: BSD-3-Clause
// The oracle: VTK 9.1's vtkMeshQuality (Verdict) on the same hexes, metric by metric, hex by
// hex: the real meshes of ../shared/data (read with VTK's own reader, MEDIT parsed here),
// random perturbed, inverted, degenerate, tiny, huge and far-away hexes. Agreement is asked to
// 1e-12 relative (absolute near zero, in units of the hex's edge length to the metric's
// length power). The one intended difference, the edge ratio, is checked separately.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_reference.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {
namespace {

using M = HexMetric;

// vtkMeshQuality's setters, in HexMetric order.
using Setter = void (vtkMeshQuality::*)();
const Setter kSetters[kNumHexMetrics] = {&vtkMeshQuality::SetHexQualityMeasureToDiagonal,
                                         &vtkMeshQuality::SetHexQualityMeasureToDimension,
                                         &vtkMeshQuality::SetHexQualityMeasureToDistortion,
                                         &vtkMeshQuality::SetHexQualityMeasureToEdgeRatio,
                                         &vtkMeshQuality::SetHexQualityMeasureToJacobian,
                                         &vtkMeshQuality::SetHexQualityMeasureToMaxEdgeRatios,
                                         &vtkMeshQuality::SetHexQualityMeasureToMaxAspectFrobenius,
                                         &vtkMeshQuality::SetHexQualityMeasureToMedAspectFrobenius,
                                         &vtkMeshQuality::SetHexQualityMeasureToOddy,
                                         &vtkMeshQuality::SetHexQualityMeasureToRelativeSizeSquared,
                                         &vtkMeshQuality::SetHexQualityMeasureToScaledJacobian,
                                         &vtkMeshQuality::SetHexQualityMeasureToShape,
                                         &vtkMeshQuality::SetHexQualityMeasureToShapeAndSize,
                                         &vtkMeshQuality::SetHexQualityMeasureToShear,
                                         &vtkMeshQuality::SetHexQualityMeasureToShearAndSize,
                                         &vtkMeshQuality::SetHexQualityMeasureToSkew,
                                         &vtkMeshQuality::SetHexQualityMeasureToStretch,
                                         &vtkMeshQuality::SetHexQualityMeasureToTaper,
                                         &vtkMeshQuality::SetHexQualityMeasureToVolume};

vtkSmartPointer<vtkUnstructuredGrid> to_vtk(const HexMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.point(VertexId(v));
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(mesh.num_hexes());
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    vtkIdType ids[8];
    for (int c = 0; c < 8; ++c) ids[c] = mesh.hex_vertex(HexId(h), c).value();
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  return grid;
}

// The hexahedra of a VTK grid (other cells dropped), coordinates as VTK holds them. Some
// published files store 8-node hexes under cell type 10 (VTK_TETRA); those are taken too.
HexMesh hexes_of(vtkUnstructuredGrid* grid) {
  std::vector<double> xyz(static_cast<size_t>(3 * grid->GetNumberOfPoints()));
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v) grid->GetPoint(v, &xyz[static_cast<size_t>(3 * v)]);
  std::vector<int64_t> hexes;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    grid->GetCellPoints(c, ids);
    const int type = grid->GetCellType(c);
    if (ids->GetNumberOfIds() != 8 || (type != VTK_HEXAHEDRON && type != VTK_TETRA)) continue;
    for (vtkIdType k = 0; k < 8; ++k) hexes.push_back(ids->GetId(k));
  }
  return HexMesh(std::move(xyz), std::move(hexes));
}

// Just enough of MEDIT .mesh (ASCII) for the data set: Vertices and Hexahedra, 1-based.
HexMesh read_medit(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> xyz;
  std::vector<int64_t> hexes;
  std::string word;
  while (in >> word) {
    if (word == "Vertices") {
      int64_t n = 0;
      in >> n;
      for (int64_t i = 0; i < n; ++i) {
        double x, y, z, ref;
        in >> x >> y >> z >> ref;
        xyz.insert(xyz.end(), {x, y, z});
      }
    } else if (word == "Hexahedra") {
      int64_t n = 0;
      in >> n;
      for (int64_t i = 0; i < n; ++i) {
        int64_t id[9];
        for (int64_t& v : id) in >> v;
        for (int k = 0; k < 8; ++k) hexes.push_back(id[k] - 1);
      }
    } else if (word == "End") {
      break;
    }
  }
  return HexMesh(std::move(xyz), std::move(hexes));
}

struct VtkResult {
  std::vector<double> per_hex;
  double min, mean, max;
};

VtkResult vtk_quality(vtkUnstructuredGrid* grid, M metric) {
  vtkNew<vtkMeshQuality> q;
  q->SetInputData(grid);
  (q.GetPointer()->*kSetters[static_cast<int>(metric)])();
  q->Update();
  vtkDataSet* out = q->GetOutput();
  vtkDataArray* quality = out->GetCellData()->GetArray("Quality");
  vtkDataArray* stats = out->GetFieldData()->GetArray("Mesh Hexahedron Quality");
  VtkResult r;
  r.per_hex.resize(static_cast<size_t>(quality->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < quality->GetNumberOfTuples(); ++i)
    r.per_hex[static_cast<size_t>(i)] = quality->GetTuple1(i);
  double t[5];
  stats->GetTuple(0, t);
  r.min = t[0], r.mean = t[1], r.max = t[2];
  return r;
}

double longest_edge(const HexMesh& mesh, int64_t h) {
  double longest = 0;
  for (const auto& e : hex_ref::kEdgeCorners) {
    const auto p = mesh.point(mesh.hex_vertex(HexId(h), e[0])), q = mesh.point(mesh.hex_vertex(HexId(h), e[1]));
    longest = std::max(longest, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                          (p[2] - q[2]) * (p[2] - q[2])));
  }
  return longest;
}

bool agrees(double got, double want, double unit) {
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
  if (got == want) return true;
  return std::fabs(got - want) <= 1e-12 * std::max(std::fabs(want), unit);
}

// Verdict's (VTK 9.1's) hex edge ratio: the longest of edges 0-5 over the shortest of all 12.
double verdict_six_edge_ratio(const HexMesh& mesh, int64_t h, bool* longest_in_first_six) {
  double l2[12];
  for (int e = 0; e < 12; ++e) {
    const auto& k = hex_ref::kEdgeCorners[static_cast<size_t>(e)];
    const auto p = mesh.point(mesh.hex_vertex(HexId(h), k[0])), q = mesh.point(mesh.hex_vertex(HexId(h), k[1]));
    l2[e] = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
  }
  // hex_ref numbers the edges as Verdict does except that its edges 2, 3, 6, 7 run the other
  // way, which does not change a length; Verdict's first six are hex_ref's 0..5 as well.
  const double lo = *std::min_element(l2, l2 + 12);
  const double hi6 = *std::max_element(l2, l2 + 6), hi12 = *std::max_element(l2, l2 + 12);
  *longest_in_first_six = hi6 == hi12;
  return lo < kVerdictTiny ? kVerdictHuge : std::sqrt(hi6 / lo);
}

struct OracleCounts {
  int64_t values = 0, bit_identical = 0, edge_ratio_differs = 0;
};

// Compares all 19 metrics of every hex, and the mesh statistics, with vtkMeshQuality.
OracleCounts compare_with_vtk(const std::string& name, const HexMesh& mesh) {
  OracleCounts counts;
  const vtkSmartPointer<vtkUnstructuredGrid> grid = to_vtk(mesh);
  std::vector<HexMetric> metrics;
  for (int m = 0; m < kNumHexMetrics; ++m) metrics.push_back(static_cast<M>(m));
  QualityOptions options;
  options.threads = 2;
  const std::vector<double> ours = evaluate_per_hex_metrics(mesh, metrics, options);
  const QualityReport report = evaluate_mesh_quality(mesh, options);
  const int64_t n = mesh.num_hexes();
  std::vector<double> unit(static_cast<size_t>(n));
  for (int64_t h = 0; h < n; ++h) unit[static_cast<size_t>(h)] = longest_edge(mesh, h);

  for (int m = 0; m < kNumHexMetrics; ++m) {
    const M metric = static_cast<M>(m);
    const HexMetricInfo& info = hex_metric_info(metric);
    const VtkResult vtk = vtk_quality(grid, metric);
    EXPECT_EQ(static_cast<int64_t>(vtk.per_hex.size()), n);
    int reported = 0;
    for (int64_t h = 0; h < n; ++h) {
      const double got = ours[static_cast<size_t>(m * n + h)], want = vtk.per_hex[static_cast<size_t>(h)];
      if (metric == M::EdgeRatio) {
        bool in_six = false;
        const double six = verdict_six_edge_ratio(mesh, h, &in_six);
        EXPECT_TRUE(agrees(want, six, 1.0)) << name << " hex " << h << ": VTK's edge ratio is not the 6-edge one";
        if (in_six) {
          EXPECT_TRUE(agrees(got, want, 1.0)) << name << " hex " << h << " edge ratio " << got << " vs " << want;
        } else if (want != kVerdictHuge) {  // (a zero-length edge gives 1e30 either way)
          EXPECT_GT(got, want) << name << " hex " << h;
          ++counts.edge_ratio_differs;
        }
        continue;
      }
      ++counts.values;
      if (std::memcmp(&got, &want, sizeof got) == 0) ++counts.bit_identical;
      const double u = std::pow(unit[static_cast<size_t>(h)], info.length_dimension);
      if (!agrees(got, want, u) && reported++ < 5)
        ADD_FAILURE() << name << " hex " << h << " " << info.name << ": hexstruct " << got << ", VTK " << want;
    }
    if (metric == M::EdgeRatio) continue;
    const MetricSummary& s = report.summary(metric);
    double scale = 1;
    if (info.length_dimension > 0) scale = std::pow(*std::max_element(unit.begin(), unit.end()), info.length_dimension);
    EXPECT_TRUE(agrees(s.min, vtk.min, scale)) << name << " min " << info.name << ": " << s.min << " vs " << vtk.min;
    EXPECT_TRUE(agrees(s.max, vtk.max, scale)) << name << " max " << info.name << ": " << s.max << " vs " << vtk.max;
    EXPECT_TRUE(agrees(s.mean, vtk.mean, scale))
        << name << " mean " << info.name << ": " << s.mean << " vs " << vtk.mean;
  }
  return counts;
}

// ---------------------------------------------------------------------------------------------
// Real meshes

std::vector<std::string> shared_meshes() {
  std::vector<std::string> files;
  const std::filesystem::path root = std::filesystem::path(HXS_SHARED_DATA_DIR) / "hex";
  std::error_code ec;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root, ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".vtk" || ext == ".mesh")) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class RealMesh : public testing::TestWithParam<std::string> {};
// Without the shared data there is nothing to instantiate; SharedDataHasMeshes says so.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RealMesh);

TEST_P(RealMesh, EveryMetricOfEveryHexAgreesWithVtk) {
  const std::string& path = GetParam();
  HexMesh mesh;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".vtk") == 0) {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = hexes_of(reader->GetOutput());
  } else {
    mesh = read_medit(path);
  }
  if (mesh.num_hexes() == 0) GTEST_SKIP() << path << " holds no hexahedra this test reads (an MFEM-format .mesh)";
  const OracleCounts c = compare_with_vtk(path, mesh);
  RecordProperty("hexes", static_cast<int>(mesh.num_hexes()));
  RecordProperty("bit_identical_values", static_cast<int>(c.bit_identical));
  RecordProperty("values", static_cast<int>(c.values));
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string s = std::filesystem::relative(info.param, std::filesystem::path(HXS_SHARED_DATA_DIR) / "hex").string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealMesh, testing::ValuesIn(shared_meshes()), test_name);

TEST(VerdictOracle, SharedDataHasMeshes) { EXPECT_GE(shared_meshes().size(), 50u) << "shared data: " << HXS_SHARED_DATA_DIR; }

// ---------------------------------------------------------------------------------------------
// Synthetic hexes: each test builds independent hexes (8 own vertices each).

using Corners = std::array<std::array<double, 3>, 8>;

HexMesh independent_hexes(const std::vector<Corners>& hexes) {
  std::vector<double> xyz;
  std::vector<int64_t> ids;
  for (const Corners& c : hexes)
    for (int k = 0; k < 8; ++k) {
      ids.push_back(static_cast<int64_t>(xyz.size() / 3));
      xyz.insert(xyz.end(), c[static_cast<size_t>(k)].begin(), c[static_cast<size_t>(k)].end());
    }
  return HexMesh(std::move(xyz), std::move(ids));
}

Corners perturbed(std::mt19937_64& rng, double amount, double scale = 1, double offset = 0) {
  std::uniform_real_distribution<double> u(-amount, amount);
  Corners c;
  for (int k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) c[k][d] = offset + scale * (hex_ref::kCornerUvw[k][d] + u(rng));
  return c;
}

std::vector<Corners> random_hexes(uint64_t seed, int count, double amount, double scale = 1, double offset = 0) {
  std::mt19937_64 rng(seed);
  std::vector<Corners> out;
  for (int i = 0; i < count; ++i) out.push_back(perturbed(rng, amount, scale, offset));
  return out;
}

TEST(VerdictOracle, RandomPerturbedHexes) {
  int64_t differs = 0;
  for (double amount : {0.05, 0.2, 0.4})
    differs += compare_with_vtk("perturbed", independent_hexes(random_hexes(1, 2000, amount))).edge_ratio_differs;
  EXPECT_GT(differs, 0) << "no hex had its longest edge among edges 6-11: the edge-ratio check is vacuous";
}

TEST(VerdictOracle, HeavilyPerturbedAndInvertedHexes) {
  compare_with_vtk("perturbed 0.7", independent_hexes(random_hexes(2, 2000, 0.7)));
  std::vector<Corners> inverted = random_hexes(3, 500, 0.2);
  for (Corners& c : inverted)
    for (int k = 0; k < 4; ++k) std::swap(c[k], c[k + 4]);
  compare_with_vtk("inverted", independent_hexes(inverted));
}

TEST(VerdictOracle, DegenerateHexes) {
  std::mt19937_64 rng(4);
  std::vector<Corners> hexes;
  for (int i = 0; i < 100; ++i) {
    Corners c = perturbed(rng, 0.2);
    Corners collapsed_edge = c;
    collapsed_edge[6] = collapsed_edge[2];
    Corners flat = c;  // zero volume: the top face on the bottom one
    for (int k = 0; k < 4; ++k) flat[k + 4] = flat[k];
    Corners merged = c;  // two random corners merged
    merged[static_cast<size_t>(i % 8)] = merged[static_cast<size_t>((i * 3 + 1) % 8)];
    Corners nearly = c;  // an edge of length ~1e-16
    nearly[1] = {nearly[0][0] + 1e-16, nearly[0][1], nearly[0][2]};
    Corners point;
    for (auto& p : point) p = c[0];
    Corners planar = c;  // all corners in a plane, non-zero edges
    for (auto& p : planar) p[2] = 0.5 * p[0];
    for (const Corners& h : {collapsed_edge, flat, merged, nearly, point, planar}) hexes.push_back(h);
  }
  hexes.push_back(perturbed(rng, 0.1));  // keeps the mean volume positive
  compare_with_vtk("degenerate", independent_hexes(hexes));
}

TEST(VerdictOracle, TinyHugeAndFarAwayHexes) {
  compare_with_vtk("scale 1e-8", independent_hexes(random_hexes(5, 1000, 0.3, 1e-8)));
  compare_with_vtk("scale 1e8", independent_hexes(random_hexes(6, 1000, 0.3, 1e8)));
  compare_with_vtk("offset 1e3", independent_hexes(random_hexes(7, 1000, 0.3, 1, 1e3)));
}

TEST(VerdictOracle, ConnectedFixtures) {
  compare_with_vtk("grid", fixtures::grid(12, 10, 8, 0.35, 9));
  compare_with_vtk("twisted", fixtures::twisted_cube(0.9));
  compare_with_vtk("inverted cube", fixtures::inverted_cube());
  compare_with_vtk("collapsed cube", fixtures::collapsed_cube());
}

TEST(VerdictOracle, NegativeMeanVolumeFollowsVerdict) {
  // Mostly inverted hexes: the reference volume is negative, Verdict's pow() of it NaN, and its
  // relative size squared -1e30 for hexes whose corner Jacobians sum positive.
  std::vector<Corners> hexes = random_hexes(8, 50, 0.1);
  std::vector<Corners> inverted = random_hexes(9, 200, 0.1);
  for (Corners& c : inverted)
    for (int k = 0; k < 4; ++k) std::swap(c[k], c[k + 4]);
  hexes.insert(hexes.end(), inverted.begin(), inverted.end());
  compare_with_vtk("negative mean volume", independent_hexes(hexes));
}

}  // namespace
}  // namespace hxs
