/* SPDX-License-Identifier: BSD-3-Clause */
/* A complete small finite-element Poisson solver a solver author can copy: -lap u = f in the
 * volume, u = g on the boundary, trilinear hexahedra, 2x2x2 Gauss quadrature, a CSR matrix
 * and conjugate gradients (all this program's own code). Everything mesh-related comes from
 * the hexstruct C API: coordinates, hexes, the boundary as a side set of (hex, local face)
 * pairs, and the quality check (a mesh whose minimum scaled Jacobian is <= 0 is refused).
 *
 * usage: poisson [MESH]   without MESH: unit cubes refined 4, 8, 16 times per side, with
 *                         u = sin(pi x) sin(pi y) sin(pi z); prints the L2 errors and their
 *                         ratios, which approach 4 (second order) for trilinear elements.
 *        with MESH: solves for u = x^2 + y^2 - 2 z^2 (harmonic, so f = 0) on the file's mesh.
 *        poisson MESH remesh: also on the mesh re-parameterised by hxs_remesh at 8 times its
 *                         hex count (edges about halved, the structure kept); prints both
 *                         errors and their ratio (about 4 for second order).
 */
#include <hexstruct/hexstruct.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double kPi = 3.14159265358979323846;
/* Local faces (hexstruct.h, "Solver integration"): corners counter-clockwise from outside. */
static const int kFaceCorners[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
static const int kCornerUvw[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

static int g_smooth = 1; /* 1: the sine problem; 0: the harmonic quadratic */
static double exact(const double* p) {
  return g_smooth ? sin(kPi * p[0]) * sin(kPi * p[1]) * sin(kPi * p[2]) : p[0] * p[0] + p[1] * p[1] - 2 * p[2] * p[2];
}
static double source(const double* p) { return g_smooth ? 3 * kPi * kPi * exact(p) : 0.0; }

#define CHECK(call)                                                                     \
  do {                                                                                  \
    hxs_status s_ = (call);                                                             \
    if (s_ != HXS_OK) {                                                                 \
      fprintf(stderr, "%s failed: %s: %s\n", #call, hxs_status_string(s_), hxs_last_error()); \
      exit(1);                                                                          \
    }                                                                                   \
  } while (0)

/* Trilinear shape functions and their parametric gradients at (u, v, w) in [0,1]^3. */
static void shape(const double* uvw, double* n, double (*dn)[3]) {
  int a, k;
  for (a = 0; a < 8; ++a) {
    double f[3], d[3];
    for (k = 0; k < 3; ++k) {
      f[k] = kCornerUvw[a][k] ? uvw[k] : 1 - uvw[k];
      d[k] = kCornerUvw[a][k] ? 1 : -1;
    }
    n[a] = f[0] * f[1] * f[2];
    dn[a][0] = d[0] * f[1] * f[2];
    dn[a][1] = f[0] * d[1] * f[2];
    dn[a][2] = f[0] * f[1] * d[2];
  }
}

/* CSR pattern from the hexes: row i holds every vertex sharing a hex with i. */
typedef struct {
  hxs_id n;
  hxs_id* start;
  hxs_id* col;
  double* val;
} Csr;

static int cmp_id(const void* a, const void* b) {
  const hxs_id x = *(const hxs_id*)a, y = *(const hxs_id*)b;
  return (x > y) - (x < y);
}

static Csr build_pattern(hxs_id nv, hxs_id nh, const hxs_id* hexes) {
  Csr m;
  hxs_id i, h, r;
  hxs_id* count = calloc((size_t)nv + 1, sizeof(hxs_id));
  m.n = nv;
  for (h = 0; h < nh; ++h)
    for (i = 0; i < 8; ++i) count[hexes[8 * h + i]] += 8;
  m.start = malloc(((size_t)nv + 1) * sizeof(hxs_id));
  m.start[0] = 0;
  for (r = 0; r < nv; ++r) m.start[r + 1] = m.start[r] + count[r];
  m.col = malloc((size_t)m.start[nv] * sizeof(hxs_id) + 1);
  memset(count, 0, (size_t)nv * sizeof(hxs_id));
  for (h = 0; h < nh; ++h)
    for (i = 0; i < 8; ++i) {
      int j;
      const hxs_id row = hexes[8 * h + i];
      for (j = 0; j < 8; ++j) m.col[m.start[row] + count[row]++] = hexes[8 * h + j];
    }
  /* Sort and deduplicate each row in place, then compact. */
  {
    hxs_id out = 0, begin = 0;
    for (r = 0; r < nv; ++r) {
      const hxs_id end = m.start[r + 1];
      hxs_id k, last = -1;
      qsort(m.col + begin, (size_t)(end - begin), sizeof(hxs_id), cmp_id);
      m.start[r] = out;
      for (k = begin; k < end; ++k)
        if (m.col[k] != last) last = m.col[out++] = m.col[k];
      begin = end;
    }
    m.start[nv] = out;
  }
  m.val = calloc((size_t)m.start[nv] + 1, sizeof(double));
  free(count);
  return m;
}

static double* entry(Csr* m, hxs_id r, hxs_id c) {
  hxs_id lo = m->start[r], hi = m->start[r + 1] - 1;
  while (lo <= hi) {
    const hxs_id mid = (lo + hi) / 2;
    if (m->col[mid] == c) return &m->val[mid];
    if (m->col[mid] < c) lo = mid + 1; else hi = mid - 1;
  }
  return NULL;
}

static void multiply(const Csr* m, const double* x, double* y) {
  hxs_id r, k;
  for (r = 0; r < m->n; ++r) {
    double s = 0;
    for (k = m->start[r]; k < m->start[r + 1]; ++k) s += m->val[k] * x[m->col[k]];
    y[r] = s;
  }
}

/* Jacobi-preconditioned conjugate gradients; returns the iterations used. */
static int solve_cg(const Csr* m, const double* b, double* x, double tol) {
  const hxs_id n = m->n;
  double *r = malloc((size_t)n * sizeof(double)), *z = malloc((size_t)n * sizeof(double));
  double *p = malloc((size_t)n * sizeof(double)), *q = malloc((size_t)n * sizeof(double));
  double *diag = malloc((size_t)n * sizeof(double)), rz = 0, bnorm = 0;
  hxs_id i;
  int it;
  for (i = 0; i < n; ++i) diag[i] = *entry((Csr*)m, i, i);
  multiply(m, x, q);
  for (i = 0; i < n; ++i) {
    r[i] = b[i] - q[i];
    z[i] = r[i] / diag[i];
    p[i] = z[i];
    rz += r[i] * z[i];
    bnorm += b[i] * b[i];
  }
  bnorm = sqrt(bnorm) > 0 ? sqrt(bnorm) : 1;
  for (it = 0; it < 10000 && rz > 0; ++it) {
    double pq = 0, rr = 0, rz_new = 0, alpha, beta;
    multiply(m, p, q);
    for (i = 0; i < n; ++i) pq += p[i] * q[i];
    alpha = rz / pq;
    for (i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      rr += r[i] * r[i];
    }
    if (sqrt(rr) < tol * bnorm) {
      ++it;
      break;
    }
    for (i = 0; i < n; ++i) {
      z[i] = r[i] / diag[i];
      rz_new += r[i] * z[i];
    }
    beta = rz_new / rz;
    rz = rz_new;
    for (i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  free(r), free(z), free(p), free(q), free(diag);
  return it;
}

/* Solves on `mesh` and returns the L2 error against exact(); -1 if the mesh is refused. */
static double g_norm = 0; /* L2 norm of the exact solution, from the last solve */
static double solve(hxs_mesh_t* mesh, int verbose) {
  hxs_id nv = 0, nh = 0, nfaces = 0, nsides = 0, n = 0, h, i, k;
  double *xyz, *sj, *b, *u, min_sj = 1, err2 = 0, norm2 = 0;
  hxs_id *hexes, *sides;
  char* on_boundary;
  hxs_mesh_t* labelled = NULL;
  Csr a;
  int it;
  const double g = 0.5 - 0.5 / sqrt(3.0), gw = 0.125;  /* 2-point Gauss on [0,1] */
  CHECK(hxs_mesh_num_vertices(mesh, &nv));
  CHECK(hxs_mesh_num_hexes(mesh, &nh));
  xyz = malloc((size_t)(3 * nv) * sizeof(double));
  hexes = malloc((size_t)(8 * nh) * sizeof(hxs_id));
  sj = malloc((size_t)nh * sizeof(double));
  CHECK(hxs_mesh_copy_vertices(mesh, xyz, 3 * nv, &n));
  CHECK(hxs_mesh_copy_hexes(mesh, hexes, 8 * nh, &n));
  CHECK(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SCALED_JACOBIAN, NULL, sj, nh, &n));
  for (h = 0; h < nh; ++h) min_sj = sj[h] < min_sj ? sj[h] : min_sj;
  free(sj);
  if (nh == 0 || min_sj <= 0) {
    fprintf(stderr, "refused: minimum scaled Jacobian %.4f <= 0 (inverted or degenerate hexes)\n", min_sj);
    free(xyz), free(hexes);
    return -1;
  }
  /* The boundary as a side set, as a solver keeps its Dirichlet boundary. */
  CHECK(hxs_mesh_copy_boundary_faces(mesh, NULL, 0, &nfaces));
  sides = malloc((size_t)nfaces * sizeof(hxs_id) + 1);
  CHECK(hxs_mesh_copy_boundary_faces(mesh, sides, nfaces, &nfaces));
  {
    hxs_id* side_hexes = malloc(sizeof(hxs_id) * (size_t)(nfaces / 2 + 1));
    hxs_id* side_faces = malloc(sizeof(hxs_id) * (size_t)(nfaces / 2 + 1));
    hxs_id set_id = 0;
    const char* set_name = NULL;
    for (k = 0; k < nfaces / 2; ++k) side_hexes[k] = sides[2 * k], side_faces[k] = sides[2 * k + 1];
    CHECK(hxs_mesh_with_side_set(mesh, 1, "dirichlet", side_hexes, side_faces, nfaces / 2, &labelled));
    CHECK(hxs_mesh_get_set_info(labelled, HXS_SET_SIDE, 0, &set_id, &set_name, &nsides));
    CHECK(hxs_mesh_copy_side_set(labelled, 0, sides, 2 * nsides, &n));
    free(side_hexes), free(side_faces);
  }
  on_boundary = calloc((size_t)nv, 1);
  for (k = 0; k < nsides; ++k)
    for (i = 0; i < 4; ++i) on_boundary[hexes[8 * sides[2 * k] + kFaceCorners[sides[2 * k + 1]][i]]] = 1;

  a = build_pattern(nv, nh, hexes);
  b = calloc((size_t)nv, sizeof(double));
  u = calloc((size_t)nv, sizeof(double));
  for (h = 0; h < nh; ++h) {
    double ke[8][8] = {{0}}, fe[8] = {0};
    int q, r, s;
    for (q = 0; q < 8; ++q) {
      const double uvw[3] = {kCornerUvw[q][0] ? 1 - g : g, kCornerUvw[q][1] ? 1 - g : g, kCornerUvw[q][2] ? 1 - g : g};
      double nn[8], dn[8][3], jac[3][3] = {{0}}, inv[3][3], det, p[3] = {0, 0, 0}, grad[8][3];
      shape(uvw, nn, dn);
      for (r = 0; r < 8; ++r)
        for (s = 0; s < 3; ++s) {
          int t;
          p[s] += nn[r] * xyz[3 * hexes[8 * h + r] + s];
          for (t = 0; t < 3; ++t) jac[s][t] += xyz[3 * hexes[8 * h + r] + s] * dn[r][t];
        }
      det = jac[0][0] * (jac[1][1] * jac[2][2] - jac[1][2] * jac[2][1]) -
            jac[0][1] * (jac[1][0] * jac[2][2] - jac[1][2] * jac[2][0]) +
            jac[0][2] * (jac[1][0] * jac[2][1] - jac[1][1] * jac[2][0]);
      inv[0][0] = (jac[1][1] * jac[2][2] - jac[1][2] * jac[2][1]) / det;
      inv[0][1] = (jac[0][2] * jac[2][1] - jac[0][1] * jac[2][2]) / det;
      inv[0][2] = (jac[0][1] * jac[1][2] - jac[0][2] * jac[1][1]) / det;
      inv[1][0] = (jac[1][2] * jac[2][0] - jac[1][0] * jac[2][2]) / det;
      inv[1][1] = (jac[0][0] * jac[2][2] - jac[0][2] * jac[2][0]) / det;
      inv[1][2] = (jac[0][2] * jac[1][0] - jac[0][0] * jac[1][2]) / det;
      inv[2][0] = (jac[1][0] * jac[2][1] - jac[1][1] * jac[2][0]) / det;
      inv[2][1] = (jac[0][1] * jac[2][0] - jac[0][0] * jac[2][1]) / det;
      inv[2][2] = (jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0]) / det;
      for (r = 0; r < 8; ++r)  /* grad N = J^{-T} dN/duvw */
        for (s = 0; s < 3; ++s) grad[r][s] = dn[r][0] * inv[0][s] + dn[r][1] * inv[1][s] + dn[r][2] * inv[2][s];
      for (r = 0; r < 8; ++r) {
        fe[r] += gw * det * source(p) * nn[r];
        for (s = 0; s < 8; ++s)
          ke[r][s] += gw * det * (grad[r][0] * grad[s][0] + grad[r][1] * grad[s][1] + grad[r][2] * grad[s][2]);
      }
    }
    for (r = 0; r < 8; ++r) {
      b[hexes[8 * h + r]] += fe[r];
      for (s = 0; s < 8; ++s) *entry(&a, hexes[8 * h + r], hexes[8 * h + s]) += ke[r][s];
    }
  }
  /* Dirichlet rows: u = g, moved to the right-hand side symmetrically. */
  for (i = 0; i < nv; ++i) u[i] = on_boundary[i] ? exact(&xyz[3 * i]) : 0.0;
  for (i = 0; i < nv; ++i) {
    if (on_boundary[i]) continue;
    for (k = a.start[i]; k < a.start[i + 1]; ++k)
      if (on_boundary[a.col[k]]) {
        b[i] -= a.val[k] * u[a.col[k]];
        a.val[k] = 0;
      }
  }
  for (i = 0; i < nv; ++i) {
    if (!on_boundary[i]) continue;
    for (k = a.start[i]; k < a.start[i + 1]; ++k) a.val[k] = a.col[k] == i ? 1.0 : 0.0;
    b[i] = u[i];
  }
  it = solve_cg(&a, b, u, 1e-12);
  /* L2 error by the same quadrature. */
  for (h = 0; h < nh; ++h) {
    int q, r, s, t;
    for (q = 0; q < 8; ++q) {
      const double uvw[3] = {kCornerUvw[q][0] ? 1 - g : g, kCornerUvw[q][1] ? 1 - g : g, kCornerUvw[q][2] ? 1 - g : g};
      double nn[8], dn[8][3], jac[3][3] = {{0}}, det, p[3] = {0, 0, 0}, uh = 0;
      shape(uvw, nn, dn);
      for (r = 0; r < 8; ++r) {
        uh += nn[r] * u[hexes[8 * h + r]];
        for (s = 0; s < 3; ++s) {
          p[s] += nn[r] * xyz[3 * hexes[8 * h + r] + s];
          for (t = 0; t < 3; ++t) jac[s][t] += xyz[3 * hexes[8 * h + r] + s] * dn[r][t];
        }
      }
      det = jac[0][0] * (jac[1][1] * jac[2][2] - jac[1][2] * jac[2][1]) -
            jac[0][1] * (jac[1][0] * jac[2][2] - jac[1][2] * jac[2][0]) +
            jac[0][2] * (jac[1][0] * jac[2][1] - jac[1][1] * jac[2][0]);
      err2 += gw * det * (uh - exact(p)) * (uh - exact(p));
      norm2 += gw * det * exact(p) * exact(p);
    }
  }
  if (verbose)
    printf("vertices %lld hexes %lld boundary_sides %lld min_scaled_jacobian %.4f cg_iterations %d\n", (long long)nv,
           (long long)nh, (long long)nsides, min_sj, it);
  free(a.start), free(a.col), free(a.val), free(b), free(u), free(on_boundary), free(sides), free(xyz), free(hexes);
  hxs_mesh_destroy(labelled);
  g_norm = sqrt(norm2);
  return sqrt(err2);
}

/* The unit cube as n^3 hexes, from solver-style arrays (1-based int32 ids, separate x/y/z). */
static hxs_mesh_t* cube(int n) {
  const int m = n + 1;
  double *x = malloc(sizeof(double) * (size_t)(m * m * m)), *y = malloc(sizeof(double) * (size_t)(m * m * m));
  double* z = malloc(sizeof(double) * (size_t)(m * m * m));
  int32_t* ids = malloc(sizeof(int32_t) * (size_t)(8 * n * n * n));
  hxs_mesh_arrays arrays;
  hxs_mesh_t* mesh = NULL;
  int i, j, k, c, h = 0;
  for (k = 0; k < m; ++k)
    for (j = 0; j < m; ++j)
      for (i = 0; i < m; ++i) {
        x[i + m * (j + m * k)] = (double)i / n;
        y[i + m * (j + m * k)] = (double)j / n;
        z[i + m * (j + m * k)] = (double)k / n;
      }
  for (k = 0; k < n; ++k)
    for (j = 0; j < n; ++j)
      for (i = 0; i < n; ++i, ++h)
        for (c = 0; c < 8; ++c)
          ids[8 * h + c] = 1 + (i + kCornerUvw[c][0]) + m * ((j + kCornerUvw[c][1]) + m * (k + kCornerUvw[c][2]));
  hxs_mesh_arrays_init(&arrays);
  arrays.num_vertices = m * m * m;
  arrays.num_hexes = n * n * n;
  arrays.x = x, arrays.y = y, arrays.z = z;
  arrays.hexes32 = ids;
  arrays.id_base = 1;
  CHECK(hxs_mesh_create_from(&arrays, &mesh));
  free(x), free(y), free(z), free(ids);
  return mesh;
}

int main(int argc, char** argv) {
  if (argc > 1) {
    hxs_mesh_t* mesh = NULL;
    double e;
    g_smooth = 0;
    CHECK(hxs_mesh_read(argv[1], NULL, &mesh));
    e = solve(mesh, 1);
    if (e < 0) return 2;
    printf("l2_error %.3e relative_l2_error %.3e\n", e, e / g_norm);
    if (argc > 2 && strcmp(argv[2], "remesh") == 0) {
      hxs_remesh_options options;
      hxs_remesh_report report;
      hxs_mesh_t* finer = NULL;
      hxs_id hexes = 0;
      double e_fine;
      CHECK(hxs_mesh_num_hexes(mesh, &hexes));
      hxs_remesh_options_init(&options);
      options.target_hexes = 8 * hexes;
      hxs_remesh_report_init(&report);
      CHECK(hxs_remesh(mesh, &options, &finer, &report));
      e_fine = solve(finer, 1);
      hxs_mesh_destroy(finer);
      if (e_fine < 0) return 2;
      printf("remeshed hexes %lld l2_error %.3e ratio %.2f\n", (long long)report.hexes, e_fine, e / e_fine);
    }
    hxs_mesh_destroy(mesh);
    return 0;
  }
  {
    const int sizes[3] = {4, 8, 16};
    double errors[3];
    int s;
    for (s = 0; s < 3; ++s) {
      hxs_mesh_t* mesh = cube(sizes[s]);
      errors[s] = solve(mesh, 1);
      hxs_mesh_destroy(mesh);
      printf("n %d l2_error %.4e\n", sizes[s], errors[s]);
    }
    for (s = 1; s < 3; ++s) printf("ratio %d->%d %.2f\n", sizes[s - 1], sizes[s], errors[s - 1] / errors[s]);
    /* Second order: halving h divides the L2 error by about 4. */
    if (errors[1] / errors[2] > 3.6 && errors[1] / errors[2] < 4.4 && errors[0] / errors[1] > 3.3) {
      printf("second-order L2 convergence ok\n");
      return 0;
    }
    printf("convergence order not reached\n");
    return 1;
  }
}
