/* SPDX-License-Identifier: BSD-3-Clause */
/* One tricubic B-spline volume per block lattice, fitted by least squares: what a spline
 * (IGA) preprocessor does with hexstruct's base-complex blocks. The blocks come from the C
 * API (hxs_structure_copy_component_dims, hxs_structure_copy_lattice_vertices); the fit is
 * this program's own code: clamped uniform knots, about half as many control points as
 * lattice nodes per direction (at least 4, degree lowered where a block is thinner), and
 * the tensor-product least-squares problem on the lattice solved axis by axis. Reports the
 * maximum fit error at the lattice nodes per block and #patches vs #hexes, and writes each
 * control net as a legacy VTK structured grid.
 *
 * usage: spline_fit [MESH OUT_DIR [simplify | align]]
 *   without arguments: a 12^3 grid under a cubic polynomial map, which a cubic spline
 *   reproduces exactly (error ~ 0); with "simplify" the mesh's base-complex is first
 *   simplified (hxs_simplify), with "align" its misaligned singularities first aligned
 *   (hxs_align, singularity graph kept), both with defaults, so that fewer, larger blocks
 *   become fewer patches.
 */
#include <hexstruct/hexstruct.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(call)                                                                          \
  do {                                                                                       \
    hxs_status s_ = (call);                                                                  \
    if (s_ != HXS_OK) {                                                                      \
      fprintf(stderr, "%s failed: %s: %s\n", #call, hxs_status_string(s_), hxs_last_error()); \
      exit(1);                                                                               \
    }                                                                                        \
  } while (0)

/* B-spline basis functions N_{a,p}(t), a < c, on a clamped uniform knot vector (Cox-de Boor). */
static void basis(int c, int p, double t, double* out) {
  double knots[256], n[256];
  int m = c + p + 1, a, q;
  for (a = 0; a < m; ++a) knots[a] = a <= p ? 0.0 : a >= c ? 1.0 : (double)(a - p) / (c - p);
  for (a = 0; a < m - 1; ++a) n[a] = (t >= knots[a] && t < knots[a + 1]) ? 1.0 : 0.0;
  if (t >= 1.0) /* right end: the last non-empty span */
    for (a = 0; a < m - 1; ++a) n[a] = (knots[a] < 1.0 && knots[a + 1] >= 1.0) ? 1.0 : 0.0;
  for (q = 1; q <= p; ++q)
    for (a = 0; a < m - 1 - q; ++a) {
      double left = 0, right = 0;
      if (knots[a + q] > knots[a]) left = (t - knots[a]) / (knots[a + q] - knots[a]) * n[a];
      if (knots[a + q + 1] > knots[a + 1]) right = (knots[a + q + 1] - t) / (knots[a + q + 1] - knots[a + 1]) * n[a + 1];
      n[a] = left + right;
    }
  for (a = 0; a < c; ++a) out[a] = n[a];
}

/* The 1-D least-squares operator L (c x (n+1)): control values = L * data, for data at
 * t = 0, 1/n, ..., 1 (normal equations, Gauss-Jordan on the small c x c system). */
static double* fit_operator(int n, int c, int p) {
  double *b = malloc(sizeof(double) * (size_t)((n + 1) * c)), *ata = calloc((size_t)(c * c), sizeof(double));
  double* l = calloc((size_t)(c * (n + 1)), sizeof(double));
  int a, r, s, k;
  for (a = 0; a <= n; ++a) basis(c, p, (double)a / n, b + a * c);
  for (r = 0; r < c; ++r)
    for (s = 0; s < c; ++s)
      for (a = 0; a <= n; ++a) ata[r * c + s] += b[a * c + r] * b[a * c + s];
  for (r = 0; r < c; ++r)
    for (a = 0; a <= n; ++a) l[r * (n + 1) + a] = b[a * c + r]; /* B^T */
  for (k = 0; k < c; ++k) { /* solve ata * L = B^T */
    int piv = k;
    double d;
    for (r = k + 1; r < c; ++r)
      if (fabs(ata[r * c + k]) > fabs(ata[piv * c + k])) piv = r;
    for (s = 0; s < c; ++s) { double t = ata[k * c + s]; ata[k * c + s] = ata[piv * c + s]; ata[piv * c + s] = t; }
    for (a = 0; a <= n; ++a) { double t = l[k * (n + 1) + a]; l[k * (n + 1) + a] = l[piv * (n + 1) + a]; l[piv * (n + 1) + a] = t; }
    d = ata[k * c + k];
    for (s = 0; s < c; ++s) ata[k * c + s] /= d;
    for (a = 0; a <= n; ++a) l[k * (n + 1) + a] /= d;
    for (r = 0; r < c; ++r) {
      const double f = ata[r * c + k];
      if (r == k || f == 0) continue;
      for (s = 0; s < c; ++s) ata[r * c + s] -= f * ata[k * c + s];
      for (a = 0; a <= n; ++a) l[r * (n + 1) + a] -= f * l[k * (n + 1) + a];
    }
  }
  free(b), free(ata);
  return l;
}

static int controls_for(int n) { int c = (n + 1) / 2 + 2; return c > n + 1 ? n + 1 : c < 4 ? (n + 1 < 4 ? n + 1 : 4) : c; }

/* Fits one block: pts (n0+1)(n1+1)(n2+1) x 3 in lattice order. Returns the max error at the
 * lattice nodes and fills net (c0 c1 c2 x 3). */
static double fit_block(const int* n, const double* pts, int* c, double** net_out) {
  int p[3], d, i, j, k, a;
  double *l[3], *cur, *next, err = 0;
  int size[3];
  for (d = 0; d < 3; ++d) {
    c[d] = controls_for(n[d]);
    p[d] = c[d] - 1 < 3 ? c[d] - 1 : 3;
    l[d] = fit_operator(n[d], c[d], p[d]);
    size[d] = n[d] + 1;
  }
  cur = malloc(sizeof(double) * 3 * (size_t)(size[0] * size[1] * size[2]));
  memcpy(cur, pts, sizeof(double) * 3 * (size_t)(size[0] * size[1] * size[2]));
  /* Apply L along each axis in turn: the grid's size in that axis becomes c[d]. */
  for (d = 0; d < 3; ++d) {
    int out_size[3] = {size[0], size[1], size[2]};
    out_size[d] = c[d];
    next = calloc(3 * (size_t)(out_size[0] * out_size[1] * out_size[2]), sizeof(double));
    for (k = 0; k < out_size[2]; ++k)
      for (j = 0; j < out_size[1]; ++j)
        for (i = 0; i < out_size[0]; ++i) {
          const int o = i + out_size[0] * (j + out_size[1] * k);
          const int idx[3] = {i, j, k};
          for (a = 0; a < size[d]; ++a) {
            int src[3] = {i, j, k}, x;
            double w;
            src[d] = a;
            w = l[d][idx[d] * size[d] + a];
            for (x = 0; x < 3; ++x) next[3 * o + x] += w * cur[3 * (src[0] + size[0] * (src[1] + size[1] * src[2])) + x];
          }
        }
    free(cur);
    cur = next;
    size[d] = c[d];
  }
  /* Error at the lattice nodes. */
  for (k = 0; k <= n[2]; ++k)
    for (j = 0; j <= n[1]; ++j)
      for (i = 0; i <= n[0]; ++i) {
        double bi[64], bj[64], bk[64], s[3] = {0, 0, 0}, e;
        int x, y, z, q;
        basis(c[0], p[0], (double)i / n[0], bi);
        basis(c[1], p[1], (double)j / n[1], bj);
        basis(c[2], p[2], (double)k / n[2], bk);
        for (z = 0; z < c[2]; ++z)
          for (y = 0; y < c[1]; ++y)
            for (x = 0; x < c[0]; ++x) {
              const double w = bi[x] * bj[y] * bk[z];
              for (q = 0; q < 3; ++q) s[q] += w * cur[3 * (x + c[0] * (y + c[1] * z)) + q];
            }
        e = 0;
        for (q = 0; q < 3; ++q) {
          const double dq = s[q] - pts[3 * (i + (n[0] + 1) * (j + (n[1] + 1) * k)) + q];
          e += dq * dq;
        }
        err = sqrt(e) > err ? sqrt(e) : err;
      }
  for (d = 0; d < 3; ++d) free(l[d]);
  *net_out = cur;
  return err;
}

static void write_net(const char* path, const int* c, const double* net) {
  FILE* f = fopen(path, "w");
  int i, n = c[0] * c[1] * c[2];
  if (!f) { fprintf(stderr, "cannot write %s\n", path); exit(1); }
  fprintf(f, "# vtk DataFile Version 3.0\ntricubic B-spline control net\nASCII\nDATASET STRUCTURED_GRID\n");
  fprintf(f, "DIMENSIONS %d %d %d\nPOINTS %d double\n", c[0], c[1], c[2], n);
  for (i = 0; i < n; ++i) fprintf(f, "%.17g %.17g %.17g\n", net[3 * i], net[3 * i + 1], net[3 * i + 2]);
  fclose(f);
}

/* A 12^3 grid of [0,1]^3 under a cubic polynomial map (a cubic spline reproduces it). */
static hxs_mesh_t* polynomial_grid(void) {
  enum { N = 12, M = N + 1 };
  static double xyz[3 * M * M * M];
  static int64_t hexes[8 * N * N * N];
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  hxs_mesh_arrays a;
  hxs_mesh_t* mesh = NULL;
  int i, j, k, q, h = 0;
  for (k = 0; k < M; ++k)
    for (j = 0; j < M; ++j)
      for (i = 0; i < M; ++i) {
        const double u = (double)i / N, v = (double)j / N, w = (double)k / N;
        double* p = xyz + 3 * (i + M * (j + M * k));
        p[0] = 2 * u + 0.3 * v * v * w;
        p[1] = v + 0.2 * u * u * u;
        p[2] = w + 0.1 * u * v * w + 0.25 * v * v * v;
      }
  for (k = 0; k < N; ++k)
    for (j = 0; j < N; ++j)
      for (i = 0; i < N; ++i, ++h)
        for (q = 0; q < 8; ++q) hexes[8 * h + q] = (i + corner[q][0]) + M * ((j + corner[q][1]) + M * (k + corner[q][2]));
  hxs_mesh_arrays_init(&a);
  a.num_vertices = M * M * M;
  a.num_hexes = N * N * N;
  a.xyz = xyz;
  a.hexes64 = hexes;
  CHECK(hxs_mesh_create_from(&a, &mesh));
  return mesh;
}

int main(int argc, char** argv) {
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* structure = NULL;
  hxs_id nc = 0, nh = 0, nv = 0, n = 0, c;
  hxs_id* dims;
  double *xyz, box[6], diag, worst = 0;
  const char* out_dir = argc > 2 ? argv[2] : ".";
  int patches = 0;
  if (argc > 1) CHECK(hxs_mesh_read(argv[1], NULL, &mesh));
  else mesh = polynomial_grid();
  if (argc > 3 && strcmp(argv[3], "simplify") == 0) {
    hxs_simplify_report report;
    hxs_mesh_t* simpler = NULL;
    hxs_simplify_report_init(&report);
    CHECK(hxs_simplify(mesh, NULL, &simpler, &report));
    printf("simplified components %lld -> %lld min_scaled_jacobian %.3f\n", (long long)report.components_before,
           (long long)report.components_after, report.min_scaled_jacobian);
    hxs_mesh_destroy(mesh);
    mesh = simpler;
  } else if (argc > 3 && strcmp(argv[3], "align") == 0) {
    hxs_align_report report;
    hxs_mesh_t* aligned = NULL;
    hxs_align_report_init(&report);
    CHECK(hxs_align(mesh, NULL, &aligned, &report));
    printf("aligned components %lld -> %lld min_scaled_jacobian %.3f\n", (long long)report.components_before,
           (long long)report.components_after, report.min_scaled_jacobian);
    hxs_mesh_destroy(mesh);
    mesh = aligned;
  }
  CHECK(hxs_mesh_num_hexes(mesh, &nh));
  CHECK(hxs_mesh_num_vertices(mesh, &nv));
  CHECK(hxs_mesh_get_bounding_box(mesh, box));
  diag = sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) + (box[5] - box[2]) * (box[5] - box[2]));
  xyz = malloc(sizeof(double) * 3 * (size_t)nv);
  CHECK(hxs_mesh_copy_vertices(mesh, xyz, 3 * nv, &n));
  CHECK(hxs_structure_extract(mesh, NULL, &structure));
  CHECK(hxs_structure_num_components(structure, &nc));
  dims = malloc(sizeof(hxs_id) * 3 * (size_t)nc);
  CHECK(hxs_structure_copy_component_dims(structure, dims, 3 * nc, &n));
  for (c = 0; c < nc; ++c) {
    const int nd[3] = {(int)dims[3 * c], (int)dims[3 * c + 1], (int)dims[3 * c + 2]};
    hxs_id count = 0, v;
    hxs_id* ids;
    double *pts, *net, err;
    int cc[3];
    char path[4096];
    if (nd[0] == 0) continue; /* a degenerate component is no block */
    if (nd[0] > 250 || nd[1] > 250 || nd[2] > 250) continue;
    CHECK(hxs_structure_copy_lattice_vertices(structure, mesh, c, NULL, 0, &count));
    ids = malloc(sizeof(hxs_id) * (size_t)count);
    pts = malloc(sizeof(double) * 3 * (size_t)count);
    CHECK(hxs_structure_copy_lattice_vertices(structure, mesh, c, ids, count, &count));
    for (v = 0; v < count; ++v) memcpy(pts + 3 * v, xyz + 3 * ids[v], 3 * sizeof(double));
    err = fit_block(nd, pts, cc, &net);
    snprintf(path, sizeof path, "%s/net_%lld.vtk", out_dir, (long long)c);
    write_net(path, cc, net);
    printf("block %lld dims %d %d %d control_net %d %d %d max_error %.3e\n", (long long)c, nd[0], nd[1], nd[2], cc[0],
           cc[1], cc[2], err);
    worst = err > worst ? err : worst;
    ++patches;
    free(ids), free(pts), free(net);
  }
  printf("patches %d hexes %lld\n", patches, (long long)nh);
  printf("max_fit_error %.3e relative %.3e\n", worst, worst / diag);
  hxs_structure_destroy(structure);
  hxs_mesh_destroy(mesh);
  free(dims), free(xyz);
  if (argc <= 1) {
    if (worst / diag < 1e-9) {
      printf("cubic map reproduced exactly\n");
      return 0;
    }
    return 1;
  }
  return 0;
}
