// SPDX-License-Identifier: BSD-3-Clause
// The 19 Verdict hex metrics: hexstruct's fused kernel against vtkMeshQuality computing the
// same 19 measures one after the other (and against Verdict's own functions called directly),
// on the same data in the same run, plus the memory-bandwidth floor of the job.
// Usage: bench_quality [n] [repeats]   (grid n^3, default 100 -> 1,000,000 hexes; best of repeats)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "core/parallel_chunks.hpp"

#ifdef HXS_BENCH_HAVE_VTK
#include <vtkIdList.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

// Verdict as built into VTK 9.1 (its header is not installed): the 19 hex functions.
extern "C" {
double vtkverdict__v_hex_diagonal(int, double[][3]);
double vtkverdict__v_hex_dimension(int, double[][3]);
double vtkverdict__v_hex_distortion(int, double[][3]);
double vtkverdict__v_hex_edge_ratio(int, double[][3]);
double vtkverdict__v_hex_jacobian(int, double[][3]);
double vtkverdict__v_hex_max_edge_ratio(int, double[][3]);
double vtkverdict__v_hex_max_aspect_frobenius(int, double[][3]);
double vtkverdict__v_hex_med_aspect_frobenius(int, double[][3]);
double vtkverdict__v_hex_oddy(int, double[][3]);
double vtkverdict__v_hex_relative_size_squared(int, double[][3]);
double vtkverdict__v_hex_scaled_jacobian(int, double[][3]);
double vtkverdict__v_hex_shape(int, double[][3]);
double vtkverdict__v_hex_shape_and_size(int, double[][3]);
double vtkverdict__v_hex_shear(int, double[][3]);
double vtkverdict__v_hex_shear_and_size(int, double[][3]);
double vtkverdict__v_hex_skew(int, double[][3]);
double vtkverdict__v_hex_stretch(int, double[][3]);
double vtkverdict__v_hex_taper(int, double[][3]);
double vtkverdict__v_hex_volume(int, double[][3]);
void vtkverdict__v_set_hex_size(double);
}
#endif

namespace {

double seconds_of(const std::function<void()>& f, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Read bandwidth of a plain sum over a large array (bytes/s), with `threads` threads.
double stream_bandwidth(int threads) {
  const size_t n = size_t(1) << 25;  // 256 MB
  std::vector<double> a(n, 1.0);
  std::vector<double> partial(static_cast<size_t>(threads));
  double sink = 0;
  const double s = seconds_of(
      [&] {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
          pool.emplace_back([&, t] {
            const size_t lo = n * static_cast<size_t>(t) / static_cast<size_t>(threads);
            const size_t hi = n * static_cast<size_t>(t + 1) / static_cast<size_t>(threads);
            double x0 = 0, x1 = 0, x2 = 0, x3 = 0;
            for (size_t i = lo; i + 3 < hi; i += 4) x0 += a[i], x1 += a[i + 1], x2 += a[i + 2], x3 += a[i + 3];
            partial[static_cast<size_t>(t)] = x0 + x1 + x2 + x3;
          });
        for (auto& th : pool) th.join();
        for (double p : partial) sink += p;
      },
      5);
  if (sink < 0) std::printf("?");
  return static_cast<double>(n * sizeof(double)) / s;
}

// Copy bandwidth (bytes read + written per second), one thread.
double copy_bandwidth() {
  const size_t n = size_t(1) << 24;  // 128 MB each
  std::vector<double> a(n, 1.0), b(n, 0.0);
  const double s = seconds_of([&] { std::copy(a.begin(), a.end(), b.begin()); }, 5);
  if (b[n / 2] != 1.0) std::printf("?");
  return 2.0 * static_cast<double>(n * sizeof(double)) / s;
}

std::vector<hxs::HexMetric> all_metrics() {
  std::vector<hxs::HexMetric> m;
  for (int k = 0; k < hxs::kNumHexMetrics; ++k) m.push_back(static_cast<hxs::HexMetric>(k));
  return m;
}

#ifdef HXS_BENCH_HAVE_VTK
vtkSmartPointer<vtkUnstructuredGrid> to_vtk(const hxs::HexMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.num_vertices());
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.point(hxs::VertexId(v));
    points->SetPoint(v, p[0], p[1], p[2]);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(mesh.num_hexes());
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    vtkIdType ids[8];
    for (int c = 0; c < 8; ++c) ids[c] = mesh.hexes()[static_cast<size_t>(8 * h + c)];
    grid->InsertNextCell(12 /* VTK_HEXAHEDRON */, 8, ids);
  }
  return grid;
}

void vtk_all_measures(vtkUnstructuredGrid* grid) {
  using Setter = void (vtkMeshQuality::*)();
  const Setter setters[] = {
      &vtkMeshQuality::SetHexQualityMeasureToDiagonal,         &vtkMeshQuality::SetHexQualityMeasureToDimension,
      &vtkMeshQuality::SetHexQualityMeasureToDistortion,       &vtkMeshQuality::SetHexQualityMeasureToEdgeRatio,
      &vtkMeshQuality::SetHexQualityMeasureToJacobian,         &vtkMeshQuality::SetHexQualityMeasureToMaxEdgeRatios,
      &vtkMeshQuality::SetHexQualityMeasureToMaxAspectFrobenius, &vtkMeshQuality::SetHexQualityMeasureToMedAspectFrobenius,
      &vtkMeshQuality::SetHexQualityMeasureToOddy,             &vtkMeshQuality::SetHexQualityMeasureToRelativeSizeSquared,
      &vtkMeshQuality::SetHexQualityMeasureToScaledJacobian,   &vtkMeshQuality::SetHexQualityMeasureToShape,
      &vtkMeshQuality::SetHexQualityMeasureToShapeAndSize,     &vtkMeshQuality::SetHexQualityMeasureToShear,
      &vtkMeshQuality::SetHexQualityMeasureToShearAndSize,     &vtkMeshQuality::SetHexQualityMeasureToSkew,
      &vtkMeshQuality::SetHexQualityMeasureToStretch,          &vtkMeshQuality::SetHexQualityMeasureToTaper,
      &vtkMeshQuality::SetHexQualityMeasureToVolume};
  for (Setter s : setters) {
    vtkNew<vtkMeshQuality> q;
    q->SetInputData(grid);
    (q.GetPointer()->*s)();
    q->Update();
  }
}

// Verdict's 19 functions on each hex in one pass over the mesh (what a direct caller of
// Verdict gets), per-hex values kept.
void verdict_direct(const hxs::HexMesh& mesh, double reference_volume, std::vector<double>& out) {
  using Fn = double (*)(int, double[][3]);
  const Fn fns[19] = {vtkverdict__v_hex_diagonal,         vtkverdict__v_hex_dimension,
                      vtkverdict__v_hex_distortion,       vtkverdict__v_hex_edge_ratio,
                      vtkverdict__v_hex_jacobian,         vtkverdict__v_hex_max_edge_ratio,
                      vtkverdict__v_hex_max_aspect_frobenius, vtkverdict__v_hex_med_aspect_frobenius,
                      vtkverdict__v_hex_oddy,             vtkverdict__v_hex_relative_size_squared,
                      vtkverdict__v_hex_scaled_jacobian,  vtkverdict__v_hex_shape,
                      vtkverdict__v_hex_shape_and_size,   vtkverdict__v_hex_shear,
                      vtkverdict__v_hex_shear_and_size,   vtkverdict__v_hex_skew,
                      vtkverdict__v_hex_stretch,          vtkverdict__v_hex_taper,
                      vtkverdict__v_hex_volume};
  vtkverdict__v_set_hex_size(reference_volume);
  const int64_t n = mesh.num_hexes();
  out.resize(static_cast<size_t>(19 * n));
  const double* xyz = mesh.coordinates().data();
  const int64_t* hexes = mesh.hexes().data();
  double c[8][3];
  for (int64_t h = 0; h < n; ++h) {
    for (int k = 0; k < 8; ++k)
      for (int d = 0; d < 3; ++d) c[k][d] = xyz[3 * hexes[8 * h + k] + d];
    for (int m = 0; m < 19; ++m) out[static_cast<size_t>(m * n + h)] = fns[m](8, c);
  }
}
#endif

void bench(const std::string& name, const hxs::HexMesh& mesh, int repeats, int all_threads, double floor_hexes_per_s,
           double stream_read_1thread) {
  const double n = static_cast<double>(mesh.num_hexes());
  std::printf("\n== %s: %.0f hexes, %.0f vertices\n", name.c_str(), n, static_cast<double>(mesh.num_vertices()));
  auto rate = [&](double s) { return n / s / 1e6; };

  hxs::QualityOptions one, all;
  one.threads = 1;
  all.threads = all_threads;
  const double s_eval1 = seconds_of([&] { hxs::evaluate_mesh_quality(mesh, one); }, repeats);
  const double s_evalN = seconds_of([&] { hxs::evaluate_mesh_quality(mesh, all); }, repeats);
  std::vector<double> values(static_cast<size_t>(19 * mesh.num_hexes()));
  const double s_hex1 =
      seconds_of([&] { hxs::evaluate_per_hex_metrics(mesh, all_metrics(), one, values.data()); }, repeats);
  const double s_hexN =
      seconds_of([&] { hxs::evaluate_per_hex_metrics(mesh, all_metrics(), all, values.data()); }, repeats);
  std::printf("  hexstruct, all 19 fused + Table 3.1 statistics, 1 thread   %8.3f s  %8.2f M hexes/s\n", s_eval1,
              rate(s_eval1));
  std::printf("  hexstruct, all 19 fused + Table 3.1 statistics, %d threads  %8.3f s  %8.2f M hexes/s\n", all_threads,
              s_evalN, rate(s_evalN));
  std::printf("  hexstruct, all 19 fused, per-hex arrays,        1 thread   %8.3f s  %8.2f M hexes/s\n", s_hex1,
              rate(s_hex1));
  std::printf("  hexstruct, all 19 fused, per-hex arrays,        %d threads  %8.3f s  %8.2f M hexes/s\n", all_threads,
              s_hexN, rate(s_hexN));
#ifdef HXS_BENCH_HAVE_VTK
  const vtkSmartPointer<vtkUnstructuredGrid> grid = to_vtk(mesh);
  const double s_vtk = seconds_of([&] { vtk_all_measures(grid); }, std::max(1, repeats / 2));
  std::vector<double> verdict;
  const double reference = hxs::evaluate_mesh_quality(mesh, all).reference_volume;
  const double s_verdict = seconds_of([&] { verdict_direct(mesh, reference, verdict); }, std::max(1, repeats / 2));
  std::printf("  vtkMeshQuality, the 19 measures one after another, 1 thread  %8.3f s  %8.2f M hexes/s\n", s_vtk,
              rate(s_vtk));
  std::printf("  Verdict's 19 functions called directly, one pass, 1 thread   %8.3f s  %8.2f M hexes/s\n", s_verdict,
              rate(s_verdict));
  std::printf("  ratio hexstruct / vtkMeshQuality:  %.1fx (1 thread), %.1fx (%d threads)\n", s_vtk / s_eval1,
              s_vtk / s_evalN, all_threads);
  std::printf("  ratio hexstruct / direct Verdict:  %.1fx (1 thread)\n", s_verdict / s_eval1);
#endif
  std::printf("  memory-bandwidth floor: %.0f M hexes/s (hexstruct 1 thread at %.0f%% of it); %.0f M hexes/s if all 8\n"
              "    corners' 24 bytes came from memory every time (256 bytes per hex)\n",
              floor_hexes_per_s / 1e6, 100.0 * rate(s_eval1) * 1e6 / floor_hexes_per_s,
              stream_read_1thread / 256.0 / 1e6);
}

// The largest .mesh/.vtk file of the shared data (by size), if any.
std::string largest_shared_mesh() {
  std::string best;
  std::uintmax_t best_size = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(HXS_SHARED_DATA_DIR) + "/hex", ec)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".mesh" && ext != ".vtk")) continue;
    if (e.file_size() > best_size) best_size = e.file_size(), best = e.path().string();
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const int threads = hxs::resolve_thread_count(0, 1 << 20);

  const double read_1 = stream_bandwidth(1), read_all = stream_bandwidth(threads), copy_1 = copy_bandwidth();
  std::printf("stream bandwidth: sum %.1f GB/s (1 thread), %.1f GB/s (%d threads); copy %.1f GB/s (1 thread)\n",
              read_1 / 1e9, read_all / 1e9, threads, copy_1 / 1e9);

  const hxs::HexMesh grid = hxs::fixtures::grid(n, n, n, 0.3, 1);
  // Bytes a pass must read per hex at least: 8 vertex ids and, once, each vertex's xyz.
  auto floor_of = [&](const hxs::HexMesh& m) {
    const double bytes = 8.0 * sizeof(int64_t) + 3.0 * sizeof(double) * static_cast<double>(m.num_vertices()) /
                                                     static_cast<double>(m.num_hexes());
    std::printf("  bytes touched per hex: %.1f (8 ids of 8 bytes + xyz of %.2f vertices per hex)\n", bytes,
                static_cast<double>(m.num_vertices()) / static_cast<double>(m.num_hexes()));
    return read_1 / bytes;
  };
  std::printf("\ngrid %d^3 with jitter 0.3:\n", n);
  const double grid_floor = floor_of(grid);
  bench("perturbed grid", grid, repeats, threads, grid_floor, read_1);

  const std::string path = largest_shared_mesh();
  if (!path.empty()) {
    const hxs::HexMesh mesh = hxs::read_hex_mesh(path).mesh;
    std::printf("\n%s:\n", path.c_str());
    const double floor = floor_of(mesh);
    bench(std::filesystem::path(path).filename().string(), mesh, std::max(repeats, 10), threads, floor, read_1);
  }
  return 0;
}
