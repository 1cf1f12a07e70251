// SPDX-License-Identifier: MIT
/// @file
/// @brief Lane-major Belytschko-Tsay / *MAT_ELASTIC batch kernel (see shell_batch.hpp). Three
/// phases (mid-step frame and rates; layer points and resultants; current frame, forces, step),
/// each one `omp simd` loop over all kShellLanes lanes with straight-line per-lane code (no exits,
/// selects in place of branches, a fixed trip count), which GCC vectorises across the lanes
/// (packed vdivpd / vsqrtpd); on x86-64 an AVX-512 or AVX2 clone is selected at load time where
/// the CPU has it, the default clone runs SSE2. The *MAT_054/055 point loop is not vectorised
/// (GCC 12 does not turn the failure tests' bool logic into vector selects). Every expression
/// repeats the scalar path's (shell_bt.hpp, shell_layer.hpp, shell_stage.cpp) operand order, and
/// a vector lane rounds as the scalar operation does (no FMA contraction, no reassociation).
#include "fem/shell_batch.hpp"

#include <cmath>

#include "kernels/element/shell_bwc.hpp"
#include "kernels/material/shell_composite.hpp"
#include "kernels/material/shell_layer.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define PONTOON_SHELL_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PONTOON_SHELL_CLONES
#endif

namespace pontoon::fem {

namespace {

/// shell_geometry(): frame rows e1 e2 e3, local coordinates, b1 b2, area; ok = valid.
struct Geo {
  Real r[3][3];
  Real x[4], y[4], b1[4], b2[4];
  Real area;
  Real ok;  ///< 1 valid, 0 not (a Real, not a bool: lanes of one width vectorise)
};

[[gnu::always_inline]] inline Real dot3(const Real* a, const Real* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

[[gnu::always_inline]] inline void cross3(const Real* a, const Real* b, Real* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

[[gnu::always_inline]] inline void geometry(const Real (&X)[4][3], Geo& g) {
  Real r31[3], r42[3], r21[3], e3[3], e1[3], e2[3];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    r31[i] = X[2][i] - X[0][i];
    r42[i] = X[3][i] - X[1][i];
    r21[i] = X[1][i] - X[0][i];
  }
  cross3(r31, r42, e3);
  const Real n3 = std::sqrt(dot3(e3, e3));
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) e3[i] /= n3;
  const Real p = dot3(r21, e3);
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) e1[i] = r21[i] - p * e3[i];
  const Real n1 = std::sqrt(dot3(e1, e1));
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) e1[i] /= n1;
  cross3(e3, e1, e2);
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    g.r[0][i] = e1[i];
    g.r[1][i] = e2[i];
    g.r[2][i] = e3[i];
  }
  Real c[3];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) c[i] = 0.25 * (((X[0][i] + X[1][i]) + X[2][i]) + X[3][i]);
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const Real d[3] = {X[a][0] - c[0], X[a][1] - c[1], X[a][2] - c[2]};
    g.x[a] = dot3(e1, d);
    g.y[a] = dot3(e2, d);
  }
  const Real* x = g.x;
  const Real* y = g.y;
  g.area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
  const Real inv = 1 / (2 * g.area);
  g.b1[0] = (y[1] - y[3]) * inv;
  g.b1[1] = (y[2] - y[0]) * inv;
  g.b1[2] = (y[3] - y[1]) * inv;
  g.b1[3] = (y[0] - y[2]) * inv;
  g.b2[0] = (x[3] - x[1]) * inv;
  g.b2[1] = (x[0] - x[2]) * inv;
  g.b2[2] = (x[1] - x[3]) * inv;
  g.b2[3] = (x[2] - x[0]) * inv;
  g.ok = (n3 > 0 ? 1.0 : 0.0) * (n1 > 0 ? 1.0 : 0.0) * (g.area > 0 ? 1.0 : 0.0);
}

/// r * u as Eigen evaluates a 3x3 times a 3-vector with SSE2 packets: rows 0 and 1 as one
/// packet, columns accumulated in order; row 2 as a scalar reduction, r20 u0 + (r21 u1 + r22 u2).
[[gnu::always_inline]] inline void rot(const Real (&r)[3][3], const Real* u, Real* o) {
  o[0] = r[0][0] * u[0] + r[0][1] * u[1] + r[0][2] * u[2];
  o[1] = r[1][0] * u[0] + r[1][1] * u[1] + r[1][2] * u[2];
  o[2] = r[2][0] * u[0] + (r[2][1] * u[1] + r[2][2] * u[2]);
}

[[gnu::always_inline]] inline Real norm3(const Real* a, const Real* b) {
  const Real d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::sqrt(dot3(d, d));
}

/// 1 where the warping correction does not act on the element X of geometry g (shell_warp()'s
/// test, with its expressions), 0 else.
[[gnu::always_inline]] inline Real warp_flat(const Real (&X)[4][3], const Geo& g) {
  const Real lim = kernels::element::kShellFlatWarp * std::sqrt(g.area);
  Real c[3];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) c[i] = 0.25 * (((X[0][i] + X[1][i]) + X[2][i]) + X[3][i]);
  Real z[4];
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const Real d[3] = {X[a][0] - c[0], X[a][1] - c[1], X[a][2] - c[2]};
    z[a] = dot3(g.r[2], d);
  }
  const Real zh = 0.25 * (((z[0] - z[1]) + z[2]) - z[3]);
  return std::abs(zh) > lim ? 0.0 : 1.0;
}

/// shell_edge_shear(): the edge vectors d_xi, d_eta, the inverse Jacobian, on = 1 where active.
struct Edge {
  Real dxi[2], deta[2], j[2][2];
  Real on;
};

[[gnu::always_inline]] inline void edge_shear(const Geo& g, Edge& s) {
  const Real* x = g.x;
  const Real* y = g.y;
  s.dxi[0] = 0.5 * ((x[1] - x[0]) - (x[2] - x[3]));
  s.dxi[1] = 0.5 * ((y[1] - y[0]) - (y[2] - y[3]));
  s.deta[0] = 0.5 * ((x[3] - x[0]) - (x[2] - x[1]));
  s.deta[1] = 0.5 * ((y[3] - y[0]) - (y[2] - y[1]));
  const Real lim = kernels::element::kShellFlatWarp * std::sqrt(g.area);
  const Real sum = ((std::abs(s.dxi[0]) + std::abs(s.dxi[1])) + std::abs(s.deta[0])) + std::abs(s.deta[1]);
  s.on = sum > lim ? 1.0 : 0.0;
  const Real xx = 0.25 * (((-x[0] + x[1]) + x[2]) - x[3]), yx = 0.25 * (((-y[0] + y[1]) + y[2]) - y[3]);
  const Real xe = 0.25 * (((-x[0] - x[1]) + x[2]) + x[3]), ye = 0.25 * (((-y[0] - y[1]) + y[2]) + y[3]);
  const Real det = xx * ye - yx * xe;
  s.j[0][0] = ye / det;
  s.j[0][1] = -yx / det;
  s.j[1][0] = -xe / det;
  s.j[1][1] = xx / det;
}

namespace km = kernels::material;

/// One *MAT_054/055 point of lane l (shell_composite_update and the shell stage's point loop
/// where no mode and no point fails in this cycle; ALPH <= 0, no EPSR; the SLIMxx limits of the
/// modes failed so far): d, s in the material frame, h its
/// history (shell_composite.hpp), failed its point flag. Sets event to 1 where a mode or the point
/// would fail (the scalar path then takes the batch), counts failed points in nfailed.
[[gnu::always_inline]] inline void composite_point(const km::CompositeDamageConstants& k, Real kappa, const km::ShellStrain& d,
                                                   Real (&s)[5], Real (&h)[km::kShellCompositeHistory], Real failed,
                                                   Real crash, Real& event, Real& nfailed) {
  const bool gone = failed != 0;  // a failed point carries nothing
  const Real eaa = h[km::kCompEpsAA] + d[0], ebb = h[km::kCompEpsBB] + d[1], gab = h[km::kCompGammaAB] + d[2];
  const bool limit = km::composite_strain_limit(k, eaa, ebb, gab);
  const bool fibre_t = h[km::kCompFibreTension] != 0, fibre_c = h[km::kCompFibreCompression] != 0;
  const bool mt = h[km::kCompMatrixTension] != 0, mc = h[km::kCompMatrixCompression] != 0;
  const bool matrix = mt | mc;
  // degraded moduli (composite_removed: none for a mode with SLIMxx > 0)
  const auto [a_gone, b_gone, g_gone] = km::composite_removed(k, fibre_t, fibre_c, mt, mc);
  const Real ea = a_gone ? 0.0 : k.ea, eb = b_gone ? 0.0 : k.eb, g = g_gone ? 0.0 : k.gab;
  const bool intact = !(fibre_t | fibre_c | matrix);
  const Real s0i = s[0] + (k.q11 * d[0] + k.q12 * d[1]), s1i = s[1] + (k.q12 * d[0] + k.q22 * d[1]);
  const Real s0d = s[0] + ea * d[0], s1d = s[1] + eb * d[1];
  Real n0 = intact ? s0i : s0d, n1 = intact ? s1i : s1d;
  Real n2 = s[2] + g * d[2];
  const Real gbc = crash != 0 ? k.softg * k.gbc : k.gbc, gca = crash != 0 ? k.softg * k.gca : k.gca;
  const Real n3 = s[3] + kappa * gbc * d[3], n4 = s[4] + kappa * gca * d[4];
  // strengths
  const Real sf = crash != 0 ? k.soft : 1.0;
  const Real yt = sf * k.yt, yc = sf * k.yc, sc = sf * k.sc;
  const Real xc = mc ? k.ycfac * yc : sf * k.xc;
  const Real xt0 = sf * k.xt;
  const Real xt = mc && k.fbrt > 0 ? xt0 * k.fbrt : xt0;
  if (k.limits && !intact) {  // the residual stress limits of the failed modes (SLIMxx > 0)
    if (!a_gone) n0 = km::composite_limit_a(k, n0, s[0], fibre_t, fibre_c, xt, xc);
    if (!b_gone) n1 = km::composite_limit_b(k, n1, s[1], mt, mc, yt, yc);
    if (!g_gone) n2 = km::composite_limit_s(k, n2, s[2], matrix, sc);
  }
  const Real tb = km::composite_shear_term(k, n2, sc);
  // a mode not failed yet reaches its criterion (each sign of a direction whose modulus is kept)
  const bool fibre = !a_gone && (n0 >= 0 ? !fibre_t && (n0 / xt) * (n0 / xt) + k.beta * tb >= 1.0
                                         : !fibre_c && (n0 / xc) * (n0 / xc) >= 1.0);
  const bool mat = !b_gone && !(n1 >= 0 ? mt : mc) && (km::composite_matrix_criterion(k, n1, tb, yt, yc, sc) >= 1.0);
  const bool flagged = h[km::kCompFailed] != 0;
  event = ((!gone && (limit || fibre || mat)) || flagged != gone) ? 1.0 : event;
  nfailed += gone ? 1.0 : 0.0;
  s[0] = gone ? 0.0 : n0;
  s[1] = gone ? 0.0 : n1;
  s[2] = gone ? 0.0 : n2;
  s[3] = gone ? 0.0 : n3;
  s[4] = gone ? 0.0 : n4;
  h[km::kCompEpsAA] = gone ? h[km::kCompEpsAA] : eaa;
  h[km::kCompEpsBB] = gone ? h[km::kCompEpsBB] : ebb;
  h[km::kCompGammaAB] = gone ? h[km::kCompGammaAB] : gab;
}

/// Per-lane values passed from one phase of the kernel to the next.
struct alignas(64) Scratch {
  Real dm[3][kShellLanes], k[3][kShellLanes], gs[2][kShellLanes];
  Real area_m[kShellLanes];  ///< mid-step area
  Real ok_m[kShellLanes];    ///< mid-step geometry valid (and flat where WARP)
  Real intact[kShellLanes];  ///< composite: no event in this cycle and some point intact
};

/// Copies lane n - 1's inputs into lanes [n, kShellLanes): every phase then runs all lanes on
/// valid data (a fixed trip count), and the caller reads lanes [0, n) only.
void pad_lanes(int n, int np, bool angle, bool composite, ShellLanes& L) {
  const int s = n - 1;
  for (int l = n; l < kShellLanes; ++l) {
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 4; ++a) {
        L.x[i][a][l] = L.x[i][a][s];
        L.v[i][a][l] = L.v[i][a][s];
        L.w[i][a][l] = L.w[i][a][s];
      }
    L.t0[l] = L.t0[s];
    L.mass[l] = L.mass[s];
    L.area0[l] = L.area0[s];
    L.t[l] = L.t[s];
    for (int q = 0; q < np; ++q)
      for (int c = 0; c < 5; ++c) L.sig[q][c][l] = L.sig[q][c][s];
    for (int c = 0; c < 6; ++c) L.strain[c][l] = L.strain[c][s];
    for (int c = 0; c < 5; ++c) L.qhg[c][l] = L.qhg[c][s];
    for (int c = 0; c < 4; ++c) L.qdrill[c][l] = L.qdrill[c][s];
    L.ie[l] = L.ie[s];
    L.he[l] = L.he[s];
    if (angle)
      for (int q = 0; q < np; ++q) {
        L.pc[q][l] = L.pc[q][s];
        L.ps[q][l] = L.ps[q][s];
      }
    if (composite) {
      for (int q = 0; q < np; ++q) {
        for (int i = 0; i < km::kShellCompositeHistory; ++i) L.hist[q][i][l] = L.hist[q][i][s];
        L.failed[q][l] = L.failed[q][s];
      }
      L.crash[l] = L.crash[s];
    }
  }
}

/// Lane l's corner coordinates, velocities and rotational velocities.
[[gnu::always_inline]] inline void corners(const ShellLanes& L, int l, Real (&X)[4][3], Real (&V)[4][3], Real (&W)[4][3]) {
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a)
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
      X[a][i] = L.x[i][a][l];
      V[a][i] = L.v[i][a][l];
      W[a][i] = L.w[i][a][l];
    }
}

/// Phase 1: the mid-step frame and the velocity strains (WARP: the warping test of ELFORM 10 and
/// BWC = 1; EDGE: ELFORM 10's edge-sampled transverse shear).
template <bool WARP, bool EDGE>
[[gnu::always_inline]] inline void rates_lane(const ShellBatchParams& p, const ShellLanes& L, Scratch& S, int l) {
  const Real hdt = 0.5 * p.dt;
  Real Xm[4][3], V[4][3], W[4][3];
  corners(L, l, Xm, V, W);
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a)
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) Xm[a][i] = Xm[a][i] - hdt * V[a][i];
  Geo gm;
  geometry(Xm, gm);
  const Real flat_m = WARP ? warp_flat(Xm, gm) : 1.0;
  Real vl[4][3], wl[4][3];
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    rot(gm.r, V[a], vl[a]);
    rot(gm.r, W[a], wl[a]);
  }
  Real dm[3] = {0, 0, 0}, k[3] = {0, 0, 0}, gs[2] = {0, 0};
  Real wxm = 0, wym = 0;
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const Real b1 = gm.b1[a], b2 = gm.b2[a];
    dm[0] += b1 * vl[a][0];
    dm[1] += b2 * vl[a][1];
    dm[2] += b2 * vl[a][0] + b1 * vl[a][1];
    k[0] += b1 * wl[a][1];
    k[1] -= b2 * wl[a][0];
    k[2] += b2 * wl[a][1] - b1 * wl[a][0];
    gs[0] += b2 * vl[a][2];
    gs[1] += b1 * vl[a][2];
    wxm += 0.25 * wl[a][0];
    wym += 0.25 * wl[a][1];
  }
  gs[0] -= wxm;
  gs[1] += wym;
  if constexpr (EDGE) {  // shell_edge_shear_rates() where active
    Edge es;
    edge_shear(gm, es);
    constexpr Real sx[4] = {1, 1, -1, -1}, se[4] = {1, -1, -1, 1};
    Real dx = 0, de = 0;
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      dx += sx[a] * (wl[a][1] * es.dxi[0] - wl[a][0] * es.dxi[1]);
      de += se[a] * (wl[a][1] * es.deta[0] - wl[a][0] * es.deta[1]);
    }
    dx *= 0.125;
    de *= 0.125;
    const Real g1 = gs[1] + (es.j[0][0] * dx + es.j[0][1] * de);
    const Real g0 = gs[0] + (es.j[1][0] * dx + es.j[1][1] * de);
    gs[1] = es.on == 1.0 ? g1 : gs[1];
    gs[0] = es.on == 1.0 ? g0 : gs[0];
  }
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    S.dm[c][l] = dm[c];
    S.k[c][l] = k[c];
  }
  S.gs[0][l] = gs[0];
  S.gs[1][l] = gs[1];
  S.area_m[l] = gm.area;
  S.ok_m[l] = gm.ok * flat_m;
}

/// Phase 2: the layer points (in the material frame where ANGLE), the strains, the internal
/// energy of the points and the resultants.
template <int NP, bool ANGLE, bool COMP>
[[gnu::always_inline]] inline void points_lane(const ShellBatchParams& p, ShellLanes& L, Scratch& S, int l) {
  const Real dt = p.dt;
  const Real t = L.t[l];
  const Real dm[3] = {S.dm[0][l], S.dm[1][l], S.dm[2][l]};
  const Real k[3] = {S.k[0][l], S.k[1][l], S.k[2][l]};
  const Real gs[2] = {S.gs[0][l], S.gs[1][l]};
  Real de = 0, event = 0, nfailed = 0;
#pragma GCC unroll 10
  for (int q = 0; q < NP; ++q) {
    const ShellBatchPoint& pt = p.pt[q];
    const Real z = t * pt.zf + p.offset;
    km::ShellStrain d{dt * (dm[0] + z * k[0]), dt * (dm[1] + z * k[1]), dt * (dm[2] + z * k[2]), dt * gs[0], dt * gs[1]};
    if constexpr (ANGLE) d = km::to_material_frame(d, L.pc[q][l], L.ps[q][l]);
    Real s0[5], s[5];
#pragma GCC unroll 5
    for (int c = 0; c < 5; ++c) s0[c] = s[c] = L.sig[q][c][l];
    if constexpr (COMP) {
      Real h[km::kShellCompositeHistory];
#pragma GCC unroll 8
      for (int i = 0; i < km::kShellCompositeHistory; ++i) h[i] = L.hist[q][i][l];
      composite_point(pt.comp, p.kappa, d, s, h, L.failed[q][l], L.crash[l], event, nfailed);
#pragma GCC unroll 3
      for (int i = km::kCompEpsAA; i < km::kCompEpsAA + km::kCompBatchStrains; ++i) L.hist[q][i][l] = h[i];
    } else {
      s[0] += pt.c * (d[0] + pt.pr * d[1]);
      s[1] += pt.c * (pt.pr * d[0] + d[1]);
      s[2] += pt.g * d[2];
      s[3] += pt.kg * d[3];
      s[4] += pt.kg * d[4];
    }
    Real wk = 0;
#pragma GCC unroll 5
    for (int c = 0; c < 5; ++c) wk += 0.5 * (s0[c] + s[c]) * d[c];
    de += pt.wf * wk;
#pragma GCC unroll 5
    for (int c = 0; c < 5; ++c) L.sig[q][c][l] = s[c];
  }
  // the drilling work is added in phase 3 (ie + de t A_m, then + work: the scalar path's order)
  L.ie[l] = L.ie[l] + de * t * S.area_m[l];
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    L.strain[c][l] += dt * dm[c];
    L.strain[3 + c][l] += dt * k[c];
  }
  // (no thickness change: ISTUPD batches take the scalar path)
  // composite: a failure in this cycle, or every point failed (the element is deleted): scalar path
  S.intact[l] = COMP ? (event == 0 && nfailed < NP ? 1.0 : 0.0) : 1.0;
  // resultants
  Real rn[3] = {0, 0, 0}, rm[3] = {0, 0, 0}, rq[2] = {0, 0};
#pragma GCC unroll 10
  for (int q = 0; q < NP; ++q) {
    const Real wq = t * p.pt[q].wf, z = t * p.pt[q].zf + p.offset;
    km::ShellStress se{L.sig[q][0][l], L.sig[q][1][l], L.sig[q][2][l], L.sig[q][3][l], L.sig[q][4][l]};
    if constexpr (ANGLE) se = km::to_element_frame(se, L.pc[q][l], L.ps[q][l]);
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      rn[c] += wq * se[c];
      rm[c] += wq * z * se[c];
    }
    rq[0] += wq * se[3];
    rq[1] += wq * se[4];
  }
  L.res[0][l] = rn[0];
  L.res[1][l] = rn[1];
  L.res[2][l] = rn[2];
  L.res[3][l] = rm[0];
  L.res[4][l] = rm[1];
  L.res[5][l] = rm[2];
  L.res[6][l] = rq[0];
  L.res[7][l] = rq[1];
}

/// Phase 3: the current frame, validity, element forces, hourglass, drilling, the stable step.
template <bool STIFF, bool WARP, bool EDGE>
[[gnu::always_inline]] inline void forces_lane(const ShellBatchParams& p, ShellLanes& L, const Scratch& S, int l) {
  const Real dt = p.dt;
  Real X[4][3], V[4][3], W[4][3];
  corners(L, l, X, V, W);
  const Real t = L.t[l];
  // current frame: validity, convex corners
  Geo gc;
  geometry(X, gc);
  Real convex = 1;
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const Real* P = X[a];
    const Real* N = X[(a + 1) % 4];
    const Real* Pv = X[(a + 3) % 4];
    const Real u[3] = {N[0] - P[0], N[1] - P[1], N[2] - P[2]};
    const Real w2[3] = {Pv[0] - P[0], Pv[1] - P[1], Pv[2] - P[2]};
    Real cr[3];
    cross3(u, w2, cr);
    convex = dot3(cr, gc.r[2]) > 0 ? convex : 0.0;
  }
  const Real flat_c = WARP ? warp_flat(X, gc) : 1.0;
  L.ok[l] = S.ok_m[l] * gc.ok * convex * flat_c * S.intact[l];  // factors 0 or 1
  const Real rn[3] = {L.res[0][l], L.res[1][l], L.res[2][l]};
  const Real rm[3] = {L.res[3][l], L.res[4][l], L.res[5][l]};
  const Real rq[2] = {L.res[6][l], L.res[7][l]};
  const Real A = gc.area;
  Real fl[4][3], ml[4][3];
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const Real b1 = gc.b1[a], b2 = gc.b2[a];
    fl[a][0] = A * (b1 * rn[0] + b2 * rn[2]);
    fl[a][1] = A * (b2 * rn[1] + b1 * rn[2]);
    fl[a][2] = A * (b2 * rq[0] + b1 * rq[1]);
    ml[a][0] = A * (-b2 * rm[1] - b1 * rm[2] - 0.25 * rq[0]);
    ml[a][1] = A * (b1 * rm[0] + b2 * rm[2] + 0.25 * rq[1]);
    ml[a][2] = 0;
  }
  if constexpr (EDGE) {  // shell_edge_shear_moments() where active
    Edge es;
    edge_shear(gc, es);
    constexpr Real sx[4] = {1, 1, -1, -1}, se[4] = {1, -1, -1, 1};
    const Real cx = 0.125 * A * (rq[1] * es.j[0][0] + rq[0] * es.j[1][0]);
    const Real ce = 0.125 * A * (rq[1] * es.j[0][1] + rq[0] * es.j[1][1]);
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      const Real m0 = ml[a][0] - (sx[a] * cx * es.dxi[1] + se[a] * ce * es.deta[1]);
      const Real m1 = ml[a][1] + (sx[a] * cx * es.dxi[0] + se[a] * ce * es.deta[0]);
      ml[a][0] = es.on == 1.0 ? m0 : ml[a][0];
      ml[a][1] = es.on == 1.0 ? m1 : ml[a][1];
    }
  }
  Real vl[4][3], wl[4][3];
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    rot(gc.r, V[a], vl[a]);
    rot(gc.r, W[a], wl[a]);
  }
  // hourglass (shell_hourglass)
  {
    constexpr Real h[4] = {1, -1, 1, -1};
    Real hx = 0, hy = 0, bb = 0;
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      hx += h[a] * gc.x[a];
      hy += h[a] * gc.y[a];
      bb += gc.b1[a] * gc.b1[a] + gc.b2[a] * gc.b2[a];
    }
    Real gam[4];
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) gam[a] = h[a] - hx * gc.b1[a] - hy * gc.b2[a];
    Real q[5] = {0, 0, 0, 0, 0};
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      q[0] += gam[a] * vl[a][0];
      q[1] += gam[a] * vl[a][1];
      q[2] += gam[a] * (vl[a][2] + 0.5 * (gc.x[a] * wl[a][1] - gc.y[a] * wl[a][0]));
      q[3] += gam[a] * wl[a][0];
      q[4] += gam[a] * wl[a][1];
    }
    const Real km = p.e_mean * t * A * bb / 8;
    const Real k3 = p.kappa * p.g_mean * t * t * t * A * bb * bb / 12;
    const Real kb = p.e_mean * t * t * t * A * bb / 192;
    const Real kk[5] = {km, km, k3, kb, kb};
    // IHQ 4/5 (STIFF) or 1-3 (viscous)
    const Real mnode = L.mass[l] / 4;
    const Real inode = mnode * L.area0[l] / 8;
    const Real ms[5] = {mnode, mnode, mnode, inode, inode};
    const Real qc[5] = {p.qm, p.qm, p.qw, p.qb, p.qb};
    Real work = 0, qh[5];
#pragma GCC unroll 5
    for (int i = 0; i < 5; ++i) {
      const Real old = L.qhg[i][l];
      if constexpr (STIFF) {
        qh[i] = old + qc[i] * kk[i] * q[i] * dt;
        work += 0.5 * (old + qh[i]) * q[i] * dt;
      } else {
        qh[i] = qc[i] * std::sqrt(kk[i] * ms[i]) * q[i];
        work += qh[i] * q[i] * dt;
      }
    }
#pragma GCC unroll 5
    for (int i = 0; i < 5; ++i) L.qhg[i][l] = qh[i];
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      fl[a][0] += gam[a] * qh[0];
      fl[a][1] += gam[a] * qh[1];
      fl[a][2] += gam[a] * qh[2];
      ml[a][0] += gam[a] * (qh[3] - 0.5 * gc.y[a] * qh[2]);
      ml[a][1] += gam[a] * (qh[4] + 0.5 * gc.x[a] * qh[2]);
    }
    L.he[l] += work;
  }
  // drilling (shell_drilling)
  {
    const Real kd = p.drilling * p.g_mean * t * A / 4;
    Real spin = 0;
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) spin += 0.5 * (gc.b1[a] * vl[a][1] - gc.b2[a] * vl[a][0]);
    Real work = 0, sum = 0;
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      const Real d = wl[a][2] - spin;
      const Real old = L.qdrill[a][l];
      const Real qa = old + kd * d * dt;
      L.qdrill[a][l] = qa;
      work += 0.5 * (old + qa) * d * dt;
      ml[a][2] += qa;
      sum += qa;
    }
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      fl[a][0] += 0.5 * gc.b2[a] * sum;
      fl[a][1] -= 0.5 * gc.b1[a] * sum;
    }
    L.ie[l] += work;
  }
  // global forces -(r^T f), r^T f in rot()'s order
  const Real rt[3][3] = {{gc.r[0][0], gc.r[1][0], gc.r[2][0]},
                         {gc.r[0][1], gc.r[1][1], gc.r[2][1]},
                         {gc.r[0][2], gc.r[1][2], gc.r[2][2]}};
  Real finite = 1;
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    Real fg3[3], mg3[3];
    rot(rt, fl[a], fg3);
    rot(rt, ml[a], mg3);
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
      const Real fg = -fg3[i];
      const Real mg = -mg3[i];
      L.f[a * 6 + i][l] = fg;
      L.f[a * 6 + 3 + i][l] = mg;
      finite = (fg - fg == 0) & (mg - mg == 0) ? finite : 0.0;  // x - x is 0 for finite x only
    }
  }
  L.finite[l] = finite;
  // stable step (shell_characteristic_length, quadrilateral)
  const Real s1 = norm3(X[1], X[0]), s2 = norm3(X[2], X[1]), s3 = norm3(X[3], X[2]), s4 = norm3(X[0], X[3]);
  Real ls = s1;  // ISDO 0: std::max({...}) of the sides, the first largest (ISDO 1 takes the scalar path)
  ls = ls < s2 ? s2 : ls;
  ls = ls < s3 ? s3 : ls;
  ls = ls < s4 ? s4 : ls;
  const Real len = ls;
  const Real lc = A / len;
  const Real rho = (p.rho_mean * L.t0[l] + p.marea) / t;
  const Real dte = lc / std::sqrt(p.wave_modulus / rho);
  L.dtc[l] = dte;
  // the run's bound: times sqrt(A0 / A) once the element has grown (as the scalar path)
  L.dte[l] = A > L.area0[l] ? dte * std::sqrt(L.area0[l] / A) : dte;
}

// Each phase is one loop over all lanes (fixed trip count, no exits, selects in place of
// branches), vectorised across the lanes; the phases pass their per-lane values in Scratch.

template <bool WARP, bool EDGE>
[[gnu::always_inline]] inline void rates_all(const ShellBatchParams& p, const ShellLanes& L, Scratch& S) {
#pragma omp simd
  for (int l = 0; l < kShellLanes; ++l) rates_lane<WARP, EDGE>(p, L, S, l);
}

template <int NP, bool ANGLE, bool COMP>
[[gnu::always_inline]] inline void points_all(const ShellBatchParams& p, ShellLanes& L, Scratch& S) {
  // (GCC vectorises the elastic loops, not the *MAT_054/055 ones: their failure tests, bool
  // logic on the lanes' compares, are not if-converted into vector selects by GCC 12)
#pragma omp simd
  for (int l = 0; l < kShellLanes; ++l) points_lane<NP, ANGLE, COMP>(p, L, S, l);
}

template <int NP>
[[gnu::always_inline]] inline void points_np(const ShellBatchParams& p, ShellLanes& L, Scratch& S) {
  if (p.composite) {
    if (p.angle) points_all<NP, true, true>(p, L, S);
    else points_all<NP, false, true>(p, L, S);
  } else {
    if (p.angle) points_all<NP, true, false>(p, L, S);
    else points_all<NP, false, false>(p, L, S);
  }
}

template <bool STIFF, bool WARP, bool EDGE>
[[gnu::always_inline]] inline void forces_all(const ShellBatchParams& p, ShellLanes& L, const Scratch& S) {
#pragma omp simd
  for (int l = 0; l < kShellLanes; ++l) forces_lane<STIFF, WARP, EDGE>(p, L, S, l);
}

template <bool STIFF>
[[gnu::always_inline]] inline void forces_bwc(const ShellBatchParams& p, ShellLanes& L, const Scratch& S) {
  if (p.warping) {
    if (p.edge_shear) forces_all<STIFF, true, true>(p, L, S);
    else forces_all<STIFF, true, false>(p, L, S);
  } else {
    if (p.edge_shear) forces_all<STIFF, false, true>(p, L, S);
    else forces_all<STIFF, false, false>(p, L, S);
  }
}

}  // namespace

PONTOON_SHELL_CLONES void shell_elastic_batch(const ShellBatchParams& p, int n, ShellLanes& L) {
  if (n < 1 || p.np < 1 || p.np > kShellBatchMaxNip) return;
  if (n < kShellLanes) pad_lanes(n, p.np, p.angle, p.composite, L);
  Scratch S;
  if (p.warping) {
    if (p.edge_shear) rates_all<true, true>(p, L, S);
    else rates_all<true, false>(p, L, S);
  } else {
    if (p.edge_shear) rates_all<false, true>(p, L, S);
    else rates_all<false, false>(p, L, S);
  }
  switch (p.np) {
    case 1: points_np<1>(p, L, S); break;
    case 2: points_np<2>(p, L, S); break;
    case 3: points_np<3>(p, L, S); break;
    case 4: points_np<4>(p, L, S); break;
    case 5: points_np<5>(p, L, S); break;
    default: break;
  }
  if (p.hg_stiffness) forces_bwc<true>(p, L, S);
  else forces_bwc<false>(p, L, S);
}

}  // namespace pontoon::fem
