// SPDX-License-Identifier: BSD-3-Clause
#include "quality/hex_metric_kernel.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

// The kernel works on 8 hexes at once through GCC/Clang vector extensions: every operation
// below acts lane by lane with IEEE semantics, so each lane gets exactly the bits the scalar
// expression would give. The vectors never cross a function boundary that is not inlined.
// Contracting a*b+c into a fused multiply-add (which the AVX-512 clone could) would change
// the last bits against Verdict's, so contraction is off here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC optimize("fp-contract=off")
#elif defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#pragma clang fp contract(off)
#endif

namespace hxs {
namespace {

constexpr double kHuge = kVerdictHuge;
constexpr double kTiny = kVerdictTiny;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Verdict's 2x2x2 Gauss rule for the distortion: its abscissa (to 15 digits, as Verdict has
// it), unit weights, and the trilinear shape-function derivatives at the points, evaluated
// in Verdict's order so that the Jacobian columns come out bit for bit.
constexpr double kGauss = 0.577350269189626;
constexpr double kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
struct GaussWeights {
  // d[a][i][j][n]: derivative along parametric axis a of node n's shape function, where the
  // other two coordinates (in axis order) take Gauss abscissae i and j.
  double d[3][2][2][8];
};
constexpr GaussWeights make_gauss_weights() {
  GaussWeights w{};
  const double g[2] = {-kGauss, kGauss};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int n = 0; n < 8; ++n) {
        const double s1 = kSign[n][0], s2 = kSign[n][1], s3 = kSign[n][2];
        w.d[0][i][j][n] = 0.125 * s1 * (1 + s2 * g[i]) * (1 + s3 * g[j]);
        w.d[1][i][j][n] = 0.125 * s2 * (1 + s1 * g[i]) * (1 + s3 * g[j]);
        w.d[2][i][j][n] = 0.125 * s3 * (1 + s1 * g[i]) * (1 + s2 * g[j]);
      }
  return w;
}
constexpr GaussWeights kGaussWeights = make_gauss_weights();

// Flanagan-Belytschko volume gradient (Verdict's "gradop" of the hex dimension): for node n
// the six other nodes A..F that its formula uses, in Verdict's order.
constexpr int kGradNodes[8][6] = {{1, 2, 3, 4, 5, 7}, {2, 3, 0, 5, 6, 4}, {3, 0, 1, 6, 7, 5}, {0, 1, 2, 7, 4, 6},
                                  {7, 6, 5, 0, 3, 1}, {4, 7, 6, 1, 0, 2}, {5, 4, 7, 2, 1, 3}, {6, 5, 4, 3, 2, 0}};

// The kernel for W hexes at once, W matching the vector registers of the instruction set it
// is compiled for (2: SSE2, 4: AVX2, 8: AVX-512), so no operation has to be split.
// Vector types of W lanes: one double per lane, and lane masks (0 or -1).
template <int W>
struct LaneTypes;
template <>
struct LaneTypes<2> {
  typedef double Vd __attribute__((vector_size(16)));
  typedef long long Vm __attribute__((vector_size(16)));
};
template <>
struct LaneTypes<4> {
  typedef double Vd __attribute__((vector_size(32)));
  typedef long long Vm __attribute__((vector_size(32)));
};
template <>
struct LaneTypes<8> {
  typedef double Vd __attribute__((vector_size(64)));
  typedef long long Vm __attribute__((vector_size(64)));
};

template <int W>
struct Lanes {
  typedef typename LaneTypes<W>::Vd Vd;
  typedef typename LaneTypes<W>::Vm Vm;

  struct V3 {
    Vd x, y, z;
    [[gnu::always_inline]] friend V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    [[gnu::always_inline]] friend V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    [[gnu::always_inline]] friend V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
    [[gnu::always_inline]] friend V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
  };

  [[gnu::always_inline]] static Vd splat(double x) { return Vd{} + x; }
  [[gnu::always_inline]] static Vd select(const Vm& m, const Vd& a, const Vd& b) { return m ? a : b; }
  [[gnu::always_inline]] static Vd vabs(const Vd& a) { return (Vd)((Vm)a & 0x7fffffffffffffffLL); }
  // Lane square roots, correctly rounded like std::sqrt but without errno, so that they stay
  // vector instructions. With GCC: specialised below per lane width with its instruction set;
  // otherwise from SSE2's two-lane root (clang rejects calls returning wide vectors between
  // functions of different instruction sets), or lane by lane.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
  static Vd vsqrt(const Vd& a);
#else
  [[gnu::always_inline]] static Vd vsqrt(const Vd& a) {
#if defined(__SSE2__)
    typedef double V2 __attribute__((vector_size(16)));
    if constexpr (W == 2) {
      return __builtin_ia32_sqrtpd(a);
    } else if constexpr (W == 4) {
      const V2 r0 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 0, 1));
      const V2 r1 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 2, 3));
      return __builtin_shufflevector(r0, r1, 0, 1, 2, 3);
    } else {
      const V2 r0 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 0, 1));
      const V2 r1 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 2, 3));
      const V2 r2 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 4, 5));
      const V2 r3 = __builtin_ia32_sqrtpd(__builtin_shufflevector(a, a, 6, 7));
      return __builtin_shufflevector(__builtin_shufflevector(r0, r1, 0, 1, 2, 3),
                                     __builtin_shufflevector(r2, r3, 0, 1, 2, 3), 0, 1, 2, 3, 4, 5, 6, 7);
    }
#else
    Vd r;
    for (int l = 0; l < W; ++l) r[l] = std::sqrt(a[l]);
    return r;
#endif
  }
#endif

  [[gnu::always_inline]] static V3 cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  [[gnu::always_inline]] static Vd dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

  // Verdict's VERDICT_MIN/MAX: the comparison decides which operand a NaN yields.
  [[gnu::always_inline]] static Vd vmin(const Vd& a, const Vd& b) { return select(a < b, a, b); }
  [[gnu::always_inline]] static Vd vmax(const Vd& a, const Vd& b) { return select(a > b, a, b); }
  // Verdict's final clamp of every metric to [-1e30, 1e30] (a NaN becomes -1e30).
  [[gnu::always_inline]] static Vd clamp_huge(const Vd& v) {
    return select(v > 0.0, vmin(v, splat(kHuge)), vmax(v, splat(-kHuge)));
  }
  // Verdict's safe ratio: 1e30 unless |n| <= 1e30 and |d| >= 1e-30.
  [[gnu::always_inline]] static Vd safe_ratio(const Vd& n, const Vd& d) {
    return select((vabs(n) <= kHuge) & (vabs(d) >= kTiny), n / d, splat(kHuge));
  }

  [[gnu::always_inline]] static V3 weighted_sum(const double (&w)[8], const V3 (&p)[8]) {
    V3 s{splat(0), splat(0), splat(0)};
    #pragma GCC unroll 16
    for (int n = 0; n < 8; ++n) s = s + w[n] * p[n];
    return s;
  }

  [[gnu::always_inline]] static Vd volume_gradient(const Vd (&u)[8], const Vd (&w)[8], int n) {
    const int A = kGradNodes[n][0], B = kGradNodes[n][1], C = kGradNodes[n][2];
    const int D = kGradNodes[n][3], E = kGradNodes[n][4], F = kGradNodes[n][5];
    const Vd wac = w[A] - w[C], wda = w[D] - w[A], wcd = w[C] - w[D];
    return (u[A] * (w[E] - w[B] - wcd) + u[B] * wac + u[C] * (w[B] - w[F] - wda) + u[D] * (w[F] - w[E] - wac) +
            u[E] * wda + u[F] * wcd) /
           12.0;
  }

  // What the corner loop accumulates, with Verdict's initial values. Minima and maxima of
  // ratios are tracked as (numerator, denominator) pairs compared by cross-multiplication
  // (denominators are positive where it matters), so that only the winner is divided, with
  // Verdict's operands: the value keeps its bits and most divisions go.
  struct CornerAccumulator {
    Vd jacobian;
    Vm short_edge;  // an edge with length^2 <= 1e-30: scaled Jacobian 1e30, shear 0
    Vd corner_det = splat(kHuge), corner_len = splat(1.0);  // min det/|a||b||c| over the corners
    Vm shear_zero = Vm{};
    Vd det_sum = splat(0);
    Vd cond_sum = splat(0);
    Vd cond_max = splat(-kInf);
    Vm cond_sentinel = Vm{};
    Vd shape_det = splat(1), shape_t15 = splat(0), shape_sum = splat(1);  // min det/term1^1.5
    Vm shape_zero = Vm{};
    Vd oddy_r3 = splat(-kInf), oddy_over = splat(1);  // max (num/det)^3 / det = Oddy^3
    Vd oddy_num = splat(0), oddy_det = splat(1);
    Vm oddy_sentinel = Vm{};
  };

  // Oddy's candidates (the centre and the 8 corners) are compared through Oddy^3, which needs
  // no power function; the winner gets Verdict's pow() in the scalar stage.
  [[gnu::always_inline]] static void oddy_candidate(const V3& a, const V3& b, const V3& c, const Vd& la,
                                                    const Vd& lb, const Vd& lc, const Vd& det,
                                                    CornerAccumulator& acc) {
    const double third = 1.0 / 3.0;
    const Vd g12 = dot(a, b), g13 = dot(a, c), g23 = dot(b, c);
    const Vd norm_g2 = la * la + 2.0 * g12 * g12 + 2.0 * g13 * g13 + lb * lb + 2.0 * g23 * g23 + lc * lc;
    const Vd norm_j2 = la + lb + lc;
    const Vd num = norm_g2 - third * norm_j2 * norm_j2;
    const Vd r = num / det;
    const Vd r3 = r * r * r;
    acc.oddy_sentinel |= ~(det > kTiny);
    const Vm better = r3 * acc.oddy_over > acc.oddy_r3 * det;  // r3/det > best r3/det
    acc.oddy_r3 = select(better, r3, acc.oddy_r3);
    acc.oddy_over = select(better, det, acc.oddy_over);
    acc.oddy_num = select(better, num, acc.oddy_num);
    acc.oddy_det = select(better, det, acc.oddy_det);
  }

  // One corner tetrahedron (a, b, c right-handed at the corner; la.. their squared lengths).
  [[gnu::always_inline]] static void corner(const V3& a, const V3& b, const V3& c, const Vd& la, const Vd& lb,
                                            const Vd& lc, CornerAccumulator& acc) {
    const V3 bc = cross(b, c);
    const Vd det = dot(a, bc);
    acc.jacobian = select(det < acc.jacobian, det, acc.jacobian);

    const Vm short_edge = (la <= kTiny) | (lb <= kTiny) | (lc <= kTiny);
    acc.short_edge |= short_edge;
    const Vd len = vsqrt(la * lb * lc);
    const Vm lower = det * acc.corner_len < acc.corner_det * len;  // det/len < best
    acc.corner_det = select(lower, det, acc.corner_det);
    acc.corner_len = select(lower, len, acc.corner_len);
    acc.shear_zero |= short_edge | (det < kTiny);

    acc.det_sum += det;

    const Vd term1 = la + lb + lc;
    const V3 ab = cross(a, b), ca = cross(c, a);
    const Vd term2 = dot(ab, ab) + dot(bc, bc) + dot(ca, ca);
    const Vm degenerate = det <= kTiny;
    const Vd cond = select(degenerate, splat(kHuge), vsqrt(term1 * term2) / det);
    acc.cond_sentinel |= degenerate;
    acc.cond_sum += cond;
    acc.cond_max = select(cond > acc.cond_max, cond, acc.cond_max);

    acc.shape_zero |= ~(det > kTiny);
    const Vd t15 = term1 * vsqrt(term1);
    const Vm smaller = det * acc.shape_t15 < acc.shape_det * t15;  // det/t15 < best
    acc.shape_det = select(smaller, det, acc.shape_det);
    acc.shape_t15 = select(smaller, t15, acc.shape_t15);
    acc.shape_sum = select(smaller, term1, acc.shape_sum);

    oddy_candidate(a, b, c, la, lb, lc, det, acc);
  }

  // det[e_u, e_v, e_w] of the parametric edge directions at a node, times 1/8: Verdict's
  // Jacobian of the trilinear map at that node in the distortion.
  [[gnu::always_inline]] static Vd node_jacobian(const V3& eu, const V3& ev, const V3& ew) {
    return 0.125 * dot(eu, cross(ev, ew));
  }

  [[gnu::always_inline]] static Vd load(const double* lanes) {
    Vd v;
    std::memcpy(&v, lanes, sizeof v);
    return v;
  }
  [[gnu::always_inline]] static void store(const Vd& v, double* lanes) { std::memcpy(lanes, &v, sizeof v); }
  [[gnu::always_inline]] static Vd as_double(const Vm& m) { return select(m, splat(1.0), splat(0.0)); }

  // Lanes [first, first + W) of the block: every metric except those needing a power
  // (finished in finish_lanes).
  [[gnu::always_inline]] static void evaluate(const HexCornerBlock& in, int first, double detw, HexValueBlock& out) {
    V3 p[8];
    Vd px[8], py[8], pz[8];
    #pragma GCC unroll 16
    for (int c = 0; c < 8; ++c) {
      px[c] = load(&in.x[c][first]);
      py[c] = load(&in.y[c][first]);
      pz[c] = load(&in.z[c][first]);
      p[c] = {px[c], py[c], pz[c]};
    }
    auto set = [&](HexMetric m, const Vd& value) { store(value, &out.value[static_cast<int>(m)][first]); };

    // Principal axes at the centre, summed over positions in Verdict's order.
    const V3 f1 = p[1] + p[2] + p[5] + p[6] - p[0] - p[3] - p[4] - p[7];
    const V3 f2 = p[2] + p[3] + p[6] + p[7] - p[0] - p[1] - p[4] - p[5];
    const V3 f3 = p[4] + p[5] + p[6] + p[7] - p[0] - p[1] - p[2] - p[3];
    const V3 f12 = p[0] + p[2] + p[4] + p[6] - p[1] - p[3] - p[5] - p[7];
    const V3 f13 = p[0] + p[3] + p[5] + p[6] - p[1] - p[2] - p[4] - p[7];
    const V3 f23 = p[0] + p[1] + p[6] + p[7] - p[2] - p[3] - p[4] - p[5];
    const Vd l1 = dot(f1, f1), l2 = dot(f2, f2), l3 = dot(f3, f3);
    const Vd m1 = vsqrt(l1), m2 = vsqrt(l2), m3 = vsqrt(l3);
    const Vd centre_det = dot(f1, cross(f2, f3));

    set(HexMetric::Volume, clamp_huge(centre_det / 64.0));
    set(HexMetric::MaxEdgeRatio, clamp_huge(vmax(safe_ratio(vmax(m1, m2), vmin(m1, m2)),
                                                 vmax(safe_ratio(vmax(m1, m3), vmin(m1, m3)),
                                                      safe_ratio(vmax(m2, m3), vmin(m2, m3))))));
    {
      const Vm flat = (m1 <= kTiny) | (m2 <= kTiny) | (m3 <= kTiny);
      const V3 n1 = {f1.x / m1, f1.y / m1, f1.z / m1};
      const V3 n2 = {f2.x / m2, f2.y / m2, f2.z / m2};
      const V3 n3 = {f3.x / m3, f3.y / m3, f3.z / m3};
      const Vd skew = vmax(vabs(dot(n1, n2)), vmax(vabs(dot(n1, n3)), vabs(dot(n2, n3))));
      set(HexMetric::Skew, select(flat, splat(kHuge), clamp_huge(skew)));
    }
    {
      const Vd t1 = vabs(safe_ratio(vsqrt(dot(f12, f12)), vmin(m1, m2)));
      const Vd t2 = vabs(safe_ratio(vsqrt(dot(f13, f13)), vmin(m1, m3)));
      const Vd t3 = vabs(safe_ratio(vsqrt(dot(f23, f23)), vmin(m2, m3)));
      set(HexMetric::Taper, clamp_huge(vmax(t1, vmax(t2, t3))));
    }

    // The 12 edges (Verdict's numbering) and their squared lengths.
    const V3 e[12] = {p[1] - p[0], p[2] - p[1], p[3] - p[2], p[0] - p[3], p[5] - p[4], p[6] - p[5],
                      p[7] - p[6], p[4] - p[7], p[4] - p[0], p[5] - p[1], p[6] - p[2], p[7] - p[3]};
    Vd len2[12];
    #pragma GCC unroll 16
    for (int k = 0; k < 12; ++k) len2[k] = dot(e[k], e[k]);
    Vd shortest2 = len2[0], longest2 = len2[0];
    #pragma GCC unroll 16
    for (int k = 1; k < 12; ++k) {
      shortest2 = vmin(shortest2, len2[k]);
      longest2 = vmax(longest2, len2[k]);
    }
    set(HexMetric::EdgeRatio, select(shortest2 < kTiny, splat(kHuge), clamp_huge(vsqrt(longest2 / shortest2))));

    {
      const V3 d0 = p[6] - p[0], d1 = p[4] - p[2], d2 = p[7] - p[1], d3 = p[5] - p[3];
      const Vd g0 = vsqrt(dot(d0, d0)), g1 = vsqrt(dot(d1, d1));
      const Vd g2 = vsqrt(dot(d2, d2)), g3 = vsqrt(dot(d3, d3));
      const Vd shortest_diag = vmin(vmin(vmin(g0, g1), g2), g3);
      const Vd longest_diag = vmax(vmax(vmax(g0, g1), g2), g3);
      const double sqrt3 = 1.7320508075688772;  // std::sqrt(3.0), Verdict's stretch factor
      set(HexMetric::Stretch, clamp_huge(sqrt3 * safe_ratio(vsqrt(shortest2), longest_diag)));
      set(HexMetric::Diagonal, clamp_huge(safe_ratio(shortest_diag, longest_diag)));
    }

    // Centre, then the 8 corner tetrahedra in Verdict's order (Jacobian, scaled Jacobian and
    // Oddy take the centre too; the shear does not).
    CornerAccumulator acc;
    acc.jacobian = vmin(centre_det / 64.0, splat(kHuge));
    acc.short_edge = (l1 <= kTiny) | (l2 <= kTiny) | (l3 <= kTiny);
    oddy_candidate(f1, f2, f3, l1, l2, l3, centre_det, acc);
    corner(e[0], -e[3], e[8], len2[0], len2[3], len2[8], acc);
    corner(e[1], -e[0], e[9], len2[1], len2[0], len2[9], acc);
    corner(e[2], -e[1], e[10], len2[2], len2[1], len2[10], acc);
    corner(e[3], -e[2], e[11], len2[3], len2[2], len2[11], acc);
    corner(-e[7], e[4], -e[8], len2[7], len2[4], len2[8], acc);
    corner(-e[4], e[5], -e[9], len2[4], len2[5], len2[9], acc);
    corner(-e[5], e[6], -e[10], len2[5], len2[6], len2[10], acc);
    corner(-e[6], e[7], -e[11], len2[6], len2[7], len2[11], acc);

    set(HexMetric::Jacobian, clamp_huge(acc.jacobian));
    // Scaled Jacobian: the smaller of the centre's and the corners' ratios (Verdict starts from
    // 1e30, which no ratio reaches); shear: the corners' ratio, at most Verdict's initial 1.
    const Vd corner_ratio = acc.corner_det / acc.corner_len;
    const Vd centre_ratio = centre_det / vsqrt(l1 * l2 * l3);
    const Vd scaled = select(corner_ratio < centre_ratio, corner_ratio, vmin(centre_ratio, splat(kHuge)));
    set(HexMetric::ScaledJacobian, select(acc.short_edge, splat(kHuge), clamp_huge(scaled)));
    const Vd corner_shear = vmin(corner_ratio, splat(1.0));
    const Vd shear = select(acc.shear_zero | (corner_shear <= kTiny), splat(0.0), clamp_huge(corner_shear));
    set(HexMetric::Shear, shear);
    set(HexMetric::MeanAspectFrobenius, clamp_huge(acc.cond_sum / 24.));
    set(HexMetric::AspectFrobenius, clamp_huge(acc.cond_max / 3.));
    store(as_double(acc.cond_sentinel), &out.frobenius_sentinel[first]);

    store(acc.det_sum, &out.det_sum[first]);
    const Vd tau0 = acc.det_sum / (8 * detw);
    const Vd tau = vmin(tau0, 1.0 / tau0);
    Vd size = select(acc.det_sum > kTiny, tau * tau, splat(0.0));
    size = detw < kTiny ? splat(0.0) : clamp_huge(size);
    set(HexMetric::RelativeSizeSquared, size);
    set(HexMetric::ShearAndSize, clamp_huge(shear * size));

    store(acc.shape_det, &out.shape_det[first]);  // (shape_zero covers the unset case)
    store(acc.shape_sum, &out.shape_sum[first]);
    store(as_double(acc.shape_zero), &out.shape_zero[first]);
    store(acc.oddy_num, &out.oddy_num[first]);
    store(acc.oddy_det, &out.oddy_det[first]);
    store(as_double(acc.oddy_sentinel), &out.oddy_sentinel[first]);

    // Dimension: volume over the norm of its gradient (Flanagan-Belytschko).
    {
      Vd gyz[8], gzx[8], gxy[8];
      #pragma GCC unroll 16
      for (int n = 0; n < 8; ++n) {
        gyz[n] = volume_gradient(py, pz, n);
        gzx[n] = volume_gradient(pz, px, n);
        gxy[n] = volume_gradient(px, py, n);
      }
      Vd volume = px[0] * gyz[0];
      #pragma GCC unroll 16
      for (int n = 1; n < 8; ++n) volume += px[n] * gyz[n];
      Vd norm2 = gyz[0] * gyz[0];
      #pragma GCC unroll 16
      for (int n = 1; n < 8; ++n) norm2 += gyz[n] * gyz[n];
      #pragma GCC unroll 16
      for (int n = 0; n < 8; ++n) norm2 += gzx[n] * gzx[n];
      #pragma GCC unroll 16
      for (int n = 0; n < 8; ++n) norm2 += gxy[n] * gxy[n];
      set(HexMetric::Dimension, vsqrt(.5 * (volume * volume) / norm2));
    }

    // Distortion: minimum Jacobian over the 8 Gauss points and the 8 nodes, over the volume.
    {
      const GaussWeights& w = kGaussWeights;
      V3 du[2][2], dv[2][2], dw[2][2];
      #pragma GCC unroll 16
      for (int i = 0; i < 2; ++i)
        #pragma GCC unroll 16
        for (int j = 0; j < 2; ++j) {
          du[i][j] = weighted_sum(w.d[0][i][j], p);
          dv[i][j] = weighted_sum(w.d[1][i][j], p);
          dw[i][j] = weighted_sum(w.d[2][i][j], p);
        }
      Vd minimum = splat(kHuge), volume = splat(0);
      #pragma GCC unroll 16
      for (int i = 0; i < 2; ++i)
        #pragma GCC unroll 16
        for (int j = 0; j < 2; ++j)
          #pragma GCC unroll 16
          for (int k = 0; k < 2; ++k) {
            const Vd jac = dot(du[j][k], cross(dv[i][k], dw[i][j]));
            minimum = select(minimum > jac, jac, minimum);
            volume += jac;
          }
      const Vd nodes[8] = {node_jacobian(e[0], -e[3], e[8]),  node_jacobian(e[0], e[1], e[9]),
                           node_jacobian(-e[2], e[1], e[10]), node_jacobian(-e[2], -e[3], e[11]),
                           node_jacobian(e[4], -e[7], e[8]),  node_jacobian(e[4], e[5], e[9]),
                           node_jacobian(-e[6], e[5], e[10]), node_jacobian(-e[6], -e[7], e[11])};
      #pragma GCC unroll 16
      for (int n = 0; n < 8; ++n) minimum = select(minimum > nodes[n], nodes[n], minimum);
      set(HexMetric::Distortion, minimum / volume * 8.);
    }
  }

  // Lanes [first, first + W) of a block into the running statistics.
  [[gnu::always_inline]] static void accumulate(const HexValueBlock& b, int first, int64_t first_hex, uint32_t metrics,
                                                HexLaneStatistics& s) {
    Vd hex;
    for (int l = 0; l < W; ++l) hex[l] = static_cast<double>(first_hex + first + l);
    const Vd sentinel = load(&b.frobenius_sentinel[first]);
    for (int m = 0; m < kNumHexMetrics; ++m) {
      if (!(metrics >> m & 1u)) continue;
      const Vd v = load(&b.value[m][first]);
      const Vd lo = load(&s.min[m][first]), hi = load(&s.max[m][first]);
      const Vm lower = v < lo, higher = v > hi;
      store(select(lower, v, lo), &s.min[m][first]);
      store(select(lower, hex, load(&s.min_hex[m][first])), &s.min_hex[m][first]);
      store(select(higher, v, hi), &s.max[m][first]);
      store(select(higher, hex, load(&s.max_hex[m][first])), &s.max_hex[m][first]);
      store(load(&s.sum[m][first]) + v, &s.sum[m][first]);
      // is_degenerate_value(): |v| >= 1e30 or not finite, or (aspect Frobenius) a hidden sentinel.
      Vm bad = ~(vabs(v) < kHuge);
      if (m == static_cast<int>(HexMetric::AspectFrobenius) || m == static_cast<int>(HexMetric::MeanAspectFrobenius))
        bad |= sentinel != 0.0;
      store(load(&s.degenerate[m][first]) + as_double(bad), &s.degenerate[m][first]);
    }
  }
};

double scalar_min(double a, double b) { return a < b ? a : b; }
double scalar_max(double a, double b) { return a > b ? a : b; }
double scalar_clamp(double v) { return v > 0 ? scalar_min(v, kHuge) : scalar_max(v, -kHuge); }

// The metrics that need a power: shape (and with it shape and size) and Oddy.
void finish_lanes(HexValueBlock& out) {
  for (int l = 0; l < kHexBlockLanes; ++l) {
    double shape = 0;
    if (out.shape_zero[l] == 0.0) {
      const double s = 3 * std::pow(out.shape_det[l], 2.0 / 3.0) / out.shape_sum[l];
      shape = scalar_min(s, 1.0);
      shape = shape <= kTiny ? 0.0 : scalar_clamp(shape);
    }
    out.value[static_cast<int>(HexMetric::Shape)][l] = shape;
    const double size = out.value[static_cast<int>(HexMetric::RelativeSizeSquared)][l];
    out.value[static_cast<int>(HexMetric::ShapeAndSize)][l] = scalar_clamp(size * shape);

    double oddy = kHuge;
    if (out.oddy_sentinel[l] == 0.0) {
      const double r = out.oddy_num[l] / std::pow(out.oddy_det[l], 4. * (1.0 / 3.0));
      oddy = scalar_clamp(scalar_max(r, 0.0));
    }
    out.value[static_cast<int>(HexMetric::Oddy)][l] = oddy;
  }
}

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
// Each width is used only by the entry point of its instruction set (which inlines everything
// into itself), so these may use that set's instructions.
template <>
inline LaneTypes<2>::Vd Lanes<2>::vsqrt(const LaneTypes<2>::Vd& a) {
  return __builtin_ia32_sqrtpd(a);
}
template <>
__attribute__((target("avx2"))) inline LaneTypes<4>::Vd Lanes<4>::vsqrt(const LaneTypes<4>::Vd& a) {
  return (LaneTypes<4>::Vd)_mm256_sqrt_pd((__m256d)a);
}
template <>
__attribute__((target("avx512f"))) inline LaneTypes<8>::Vd Lanes<8>::vsqrt(const LaneTypes<8>::Vd& a) {
  // (The masked form: the plain one warns about its undefined pass-through in GCC 12.)
  return (LaneTypes<8>::Vd)_mm512_mask_sqrt_pd((__m512d)a, static_cast<__mmask8>(0xff), (__m512d)a);
}
#endif

// One entry point per instruction set, each with the lane width of its registers; the CPU is
// asked at run time. All produce the same bits: lane arithmetic is IEEE, without contraction.
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx512f"), flatten)) void evaluate_avx512(const HexCornerBlock& in, double detw, HexValueBlock& out) {
  Lanes<8>::evaluate(in, 0, detw, out);
}
__attribute__((target("avx2"), flatten)) void evaluate_avx2(const HexCornerBlock& in, double detw, HexValueBlock& out) {
  Lanes<4>::evaluate(in, 0, detw, out);
  Lanes<4>::evaluate(in, 4, detw, out);
}
#endif
__attribute__((flatten)) void evaluate_baseline(const HexCornerBlock& in, double detw, HexValueBlock& out) {
  for (int first = 0; first < kHexBlockLanes; first += 2) Lanes<2>::evaluate(in, first, detw, out);
}

#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx512f"))) void accumulate_avx512(const HexValueBlock& b, int64_t first, uint32_t metrics,
                                                          HexLaneStatistics& s) {
  Lanes<8>::accumulate(b, 0, first, metrics, s);
}
__attribute__((target("avx2"))) void accumulate_avx2(const HexValueBlock& b, int64_t first, uint32_t metrics,
                                                     HexLaneStatistics& s) {
  Lanes<4>::accumulate(b, 0, first, metrics, s);
  Lanes<4>::accumulate(b, 4, first, metrics, s);
}
#endif
void accumulate_baseline(const HexValueBlock& b, int64_t first, uint32_t metrics, HexLaneStatistics& s) {
  for (int l = 0; l < kHexBlockLanes; l += 2) Lanes<2>::accumulate(b, l, first, metrics, s);
}

}  // namespace

void gather_hex_block(const HexMesh& mesh, int64_t first, int count, HexCornerBlock& block) {
  const double* xyz = mesh.coordinates().data();
  const int64_t* hexes = mesh.hexes().data() + 8 * first;
  for (int l = 0; l < kHexBlockLanes; ++l) {
    const int64_t* h = hexes + 8 * (l < count ? l : 0);
    for (int c = 0; c < 8; ++c) {
      const double* p = xyz + 3 * h[c];
      block.x[c][l] = p[0];
      block.y[c][l] = p[1];
      block.z[c][l] = p[2];
    }
  }
}

double verdict_hex_volume(const HexCornerBlock& block, int lane) {
  // The principal axes summed over positions in Verdict's order, as in the kernel.
  auto axis = [&](const double (&v)[8][kHexBlockLanes], const int (&plus)[4], const int (&minus)[4]) {
    double s = v[plus[0]][lane];
    for (int k = 1; k < 4; ++k) s += v[plus[k]][lane];
    for (int k = 0; k < 4; ++k) s -= v[minus[k]][lane];
    return s;
  };
  const int p1[4] = {1, 2, 5, 6}, m1[4] = {0, 3, 4, 7};
  const int p2[4] = {2, 3, 6, 7}, m2[4] = {0, 1, 4, 5};
  const int p3[4] = {4, 5, 6, 7}, m3[4] = {0, 1, 2, 3};
  const double ax = axis(block.x, p1, m1), ay = axis(block.y, p1, m1), az = axis(block.z, p1, m1);
  const double bx = axis(block.x, p2, m2), by = axis(block.y, p2, m2), bz = axis(block.z, p2, m2);
  const double cx = axis(block.x, p3, m3), cy = axis(block.y, p3, m3), cz = axis(block.z, p3, m3);
  const double det = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  return scalar_clamp(det / 64.0);
}

HexLaneStatistics::HexLaneStatistics() {
  for (int m = 0; m < kNumHexMetrics; ++m)
    for (int l = 0; l < kHexBlockLanes; ++l) {
      min[m][l] = kInf, max[m][l] = -kInf, min_hex[m][l] = -1, max_hex[m][l] = -1;
      sum[m][l] = 0, degenerate[m][l] = 0;
    }
}

void accumulate_hex_block(const HexValueBlock& values, int64_t first, uint32_t metrics, HexLaneStatistics& stats) {
#if defined(__GNUC__) && defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f"))
    accumulate_avx512(values, first, metrics, stats);
  else if (__builtin_cpu_supports("avx2"))
    accumulate_avx2(values, first, metrics, stats);
  else
#endif
    accumulate_baseline(values, first, metrics, stats);
}

double verdict_relative_size_squared(double det_sum, double reference_determinant) {
  // The kernel's operations, in scalar form.
  const double tau0 = det_sum / (8 * reference_determinant);
  const double tau = scalar_min(tau0, 1.0 / tau0);
  const double size = det_sum > kTiny ? tau * tau : 0.0;
  return reference_determinant < kTiny ? 0.0 : scalar_clamp(size);
}

double verdict_clamp(double value) { return scalar_clamp(value); }

double verdict_reference_determinant(double reference_volume) {
  if (reference_volume == 0) return 0;
  const double s = std::pow(reference_volume, 0.33333333333);
  return s * (s * s);
}

void evaluate_hex_block(const HexCornerBlock& corners, double reference_determinant, HexValueBlock& out) {
#if defined(__GNUC__) && defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f"))
    evaluate_avx512(corners, reference_determinant, out);
  else if (__builtin_cpu_supports("avx2"))
    evaluate_avx2(corners, reference_determinant, out);
  else
#endif
    evaluate_baseline(corners, reference_determinant, out);
  finish_lanes(out);
}

}  // namespace hxs
