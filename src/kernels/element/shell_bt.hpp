// SPDX-License-Identifier: MIT
/// @file
/// @brief Belytschko-Tsay shell (LS-DYNA ELFORM 2): co-rotational frame, one-point in-plane
/// quadrature, velocity strains, nodal forces and moments from resultants, hourglass control,
/// characteristic length. docs/shells.md gives the formulation and its sources.
///
/// Local frame (Belytschko, Lin & Tsay 1984; LS-DYNA Theory Manual, Belytschko-Tsay shell):
///   e3 = r31 x r42 / |r31 x r42|,  e1 = (r21 - (r21.e3) e3) / |...|,  e2 = e3 x e1,
/// rIJ = xI - xJ. A triangle is the degenerate quad N3 = N4 (the same formulas hold).
/// Velocity of a point at distance z from the reference surface: v = v_m - z e3 x theta, i.e. in
/// the local frame vx = vx_m + z wy, vy = vy_m - z wx. Hence, at the element centre,
///   d_xx = dvx/dx + z dwy/dx,  d_yy = dvy/dy - z dwx/dy,
///   2 d_xy = dvx/dy + dvy/dx + z (dwy/dy - dwx/dx),
///   2 d_yz = dvz/dy - wx,  2 d_zx = dvz/dx + wy   (wx, wy: centre values, N_I = 1/4).
#pragma once
#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/types.hpp"

namespace pontoon::kernels::element {

/// Geometry of one shell in its co-rotational frame.
struct ShellGeometry {
  Mat3 r;                  ///< rows e1, e2, e3 (global -> local: r * v)
  std::array<Real, 4> x{}, y{};   ///< local in-plane coordinates of the nodes (about the centroid)
  std::array<Real, 4> b1{}, b2{}; ///< dN_I/dx, dN_I/dy at the centre
  Real area = 0;
  bool valid = false;      ///< false: zero normal or area (degenerate element)
};

inline ShellGeometry shell_geometry(const std::array<Vec3, 4>& X) {
  ShellGeometry g;
  const Vec3 r31 = X[2] - X[0], r42 = X[3] - X[1], r21 = X[1] - X[0];
  Vec3 e3 = r31.cross(r42);
  const Real n3 = e3.norm();
  if (!(n3 > 0)) return g;
  e3 /= n3;
  Vec3 e1 = r21 - r21.dot(e3) * e3;
  const Real n1 = e1.norm();
  if (!(n1 > 0)) return g;
  e1 /= n1;
  const Vec3 e2 = e3.cross(e1);
  g.r.row(0) = e1.transpose();
  g.r.row(1) = e2.transpose();
  g.r.row(2) = e3.transpose();
  const Vec3 c = 0.25 * (X[0] + X[1] + X[2] + X[3]);
  for (int a = 0; a < 4; ++a) {
    const Vec3 d = X[a] - c;
    g.x[a] = e1.dot(d);
    g.y[a] = e2.dot(d);
  }
  const auto& x = g.x;
  const auto& y = g.y;
  g.area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
  if (!(g.area > 0)) return g;
  const Real inv = 1 / (2 * g.area);
  g.b1 = {(y[1] - y[3]) * inv, (y[2] - y[0]) * inv, (y[3] - y[1]) * inv, (y[0] - y[2]) * inv};
  g.b2 = {(x[3] - x[1]) * inv, (x[0] - x[2]) * inv, (x[1] - x[3]) * inv, (x[2] - x[0]) * inv};
  g.valid = true;
  return g;
}

/// Corner test of the current geometry: false if a corner angle is not convex about e3
/// (inverted or folded element). Triangles (N3 = N4) test their three corners.
inline bool shell_corners_convex(const std::array<Vec3, 4>& X, const Vec3& e3, bool triangle) {
  const int n = triangle ? 3 : 4;
  for (int a = 0; a < n; ++a) {
    const Vec3& p = X[a];
    const Vec3& nx = X[(a + 1) % n];
    const Vec3& pv = X[(a + n - 1) % n];
    if (!((nx - p).cross(pv - p).dot(e3) > 0)) return false;
  }
  return true;
}

/// Membrane strain rate, curvature rate and transverse shear rate (engineering shears) at the
/// centre from local nodal velocities v and angular velocities w.
struct ShellRates {
  Real dm[3];  ///< d_xx, d_yy, 2 d_xy of the reference surface
  Real k[3];   ///< curvature rates: the z-coefficients of the same three components
  Real gs[2];  ///< 2 d_yz, 2 d_zx
};

/// Adds the membrane and curvature rates of the shape derivatives b1, b2 (at one point) to r.
inline void shell_plate_rates(const std::array<Real, 4>& b1, const std::array<Real, 4>& b2, const std::array<Vec3, 4>& v,
                              const std::array<Vec3, 4>& w, ShellRates& r) {
  for (int a = 0; a < 4; ++a) {
    r.dm[0] += b1[a] * v[a][0];
    r.dm[1] += b2[a] * v[a][1];
    r.dm[2] += b2[a] * v[a][0] + b1[a] * v[a][1];
    r.k[0] += b1[a] * w[a][1];
    r.k[1] -= b2[a] * w[a][0];
    r.k[2] += b2[a] * w[a][1] - b1[a] * w[a][0];
  }
}

inline ShellRates shell_rates(const ShellGeometry& g, const std::array<Vec3, 4>& v, const std::array<Vec3, 4>& w) {
  ShellRates r{};
  shell_plate_rates(g.b1, g.b2, v, w, r);
  Real wxm = 0, wym = 0;
  for (int a = 0; a < 4; ++a) {
    const Real b1 = g.b1[a], b2 = g.b2[a];
    r.gs[0] += b2 * v[a][2];
    r.gs[1] += b1 * v[a][2];
    wxm += 0.25 * w[a][0];
    wym += 0.25 * w[a][1];
  }
  r.gs[0] -= wxm;
  r.gs[1] += wym;
  return r;
}

/// Resultants per unit length in the local frame: N = int s dz, M = int z s dz (z from the
/// reference surface), Q = int s_shear dz.
struct ShellResultants {
  Real n[3] = {0, 0, 0};  ///< N_xx N_yy N_xy
  Real m[3] = {0, 0, 0};  ///< M_xx M_yy M_xy
  Real q[2] = {0, 0};     ///< Q_yz Q_zx
};

/// Internal nodal forces (local frame, f[a]) and moments (mm[a]) of the resultants: the work
/// conjugates of shell_rates(), so that sum_a f.v + mm.w = A (N.dm + M.k + Q.gs).
inline void shell_internal_force(const ShellGeometry& g, const ShellResultants& s, std::array<Vec3, 4>& f,
                                 std::array<Vec3, 4>& mm) {
  const Real A = g.area;
  for (int a = 0; a < 4; ++a) {
    const Real b1 = g.b1[a], b2 = g.b2[a];
    f[a] = Vec3(A * (b1 * s.n[0] + b2 * s.n[2]), A * (b2 * s.n[1] + b1 * s.n[2]), A * (b2 * s.q[0] + b1 * s.q[1]));
    mm[a] = Vec3(A * (-b2 * s.m[1] - b1 * s.m[2] - 0.25 * s.q[0]), A * (b1 * s.m[0] + b2 * s.m[2] + 0.25 * s.q[1]), 0);
  }
}

/// Belytschko-Tsay hourglass control. Hourglass shape vector h = (1, -1, 1, -1) and
///   gamma_I = h_I - (h.x) b1_I - (h.y) b2_I,
/// mode rates qM_a = gamma.v_a (membrane, a = x, y), q3 = gamma.v_z (out of plane),
/// qB_a = gamma.w_a (bending), generalised stresses Q with nodal forces gamma_I QM_a, gamma_I Q3
/// and moments gamma_I QB_a. Stiffness coefficients (per unit rate integrated over the step):
///   kM = E t A BB / 8,  k3 = kappa G t^3 A BB^2 / 12,  kB = E t^3 A BB / 192,  BB = b.b.
/// IHQ 1-3 (viscous): Q = QH sqrt(k mnode) q (mnode the nodal mass, I the nodal rotary inertia
/// for bending); IHQ 4-5 (stiffness): Q += QH k q dt, QH = QM for the membrane modes, QB for the
/// bending (rotation) modes, QW for the w (warping) mode. State q_hg: QMx QMy Q3 QBx QBy.
/// IHQ 6 (assumed-strain stiffness, docs/shells.md "Hourglass control"): the membrane and
/// rotation modes get the stiffness of the element's linear bending strain field in the frame
/// of its xi axis (a = sum xi_I x_I / 4, |a| the half length, b = A / (4 |a|) the half height):
///   kM_xi = E t b / (12 a),  kM_eta = E t a / (12 b)  (rates of the velocity along xi, eta),
///   kB_eta = E t^3 b / (144 a), kB_xi = E t^3 a / (144 b)  (rotation rates about eta, xi),
/// times QM (membrane) and QB (rotation), so that QM = 1 makes pure in-plane bending of a
/// rectangle exact; the w mode keeps k3 of the stiffness form, times QW. Q is kept in the
/// element frame: Q += R^T diag(k) R q dt, R the rotation onto (xi, eta).
struct ShellHourglassParams {
  int ihq = 1;
  Real qm = 0.1, qb = 0.1, qw = 0.1;  ///< *HOURGLASS QM (membrane), QB (bending), QW (warping: the w mode)
  Real e = 0, g = 0, kappa = 1, t = 0;
  Real mnode = 0, inode = 0;
};

/// Adds the hourglass forces to f/mm (local frame) and returns the hourglass work of the step.
inline Real shell_hourglass(const ShellGeometry& g, const ShellHourglassParams& p, const std::array<Vec3, 4>& v,
                            const std::array<Vec3, 4>& w, Real dt, std::array<Real, 5>& q_hg, std::array<Vec3, 4>& f,
                            std::array<Vec3, 4>& mm) {
  static constexpr Real h[4] = {1, -1, 1, -1};
  Real hx = 0, hy = 0, bb = 0;
  for (int a = 0; a < 4; ++a) {
    hx += h[a] * g.x[a];
    hy += h[a] * g.y[a];
    bb += g.b1[a] * g.b1[a] + g.b2[a] * g.b2[a];
  }
  Real gam[4];
  for (int a = 0; a < 4; ++a) gam[a] = h[a] - hx * g.b1[a] - hy * g.b2[a];
  Real q[5] = {0, 0, 0, 0, 0};
  for (int a = 0; a < 4; ++a) {
    q[0] += gam[a] * v[a][0];
    q[1] += gam[a] * v[a][1];
    q[2] += gam[a] * (v[a][2] + 0.5 * (g.x[a] * w[a][1] - g.y[a] * w[a][0]));
    q[3] += gam[a] * w[a][0];
    q[4] += gam[a] * w[a][1];
  }
  const Real A = g.area, t = p.t;
  const Real km = p.e * t * A * bb / 8;
  const Real k3 = p.kappa * p.g * t * t * t * A * bb * bb / 12;
  const Real kb = p.e * t * t * t * A * bb / 192;
  const Real k[5] = {km, km, k3, kb, kb};
  const Real qh[5] = {p.qm, p.qm, p.qw, p.qb, p.qb};
  Real work = 0;
  if (p.ihq == 6) {
    // the xi axis of the element: a = sum xi_I x_I / 4, xi = (-1, 1, 1, -1)
    const Real ax = 0.25 * (-g.x[0] + g.x[1] + g.x[2] - g.x[3]);
    const Real ay = 0.25 * (-g.y[0] + g.y[1] + g.y[2] - g.y[3]);
    const Real la = std::sqrt(ax * ax + ay * ay);
    const Real c = ax / la, s = ay / la;
    const Real lb = A / (4 * la);
    const Real em = p.qm * p.e * t / 12, eb = p.qb * p.e * t * t * t / 144;
    const Real kx = em * lb / la, ky = em * la / lb;      // membrane: along xi, along eta
    const Real kbx = eb * la / lb, kby = eb * lb / la;    // rotation about xi, about eta
    // (c, s) rotates the element frame onto (xi, eta); the pairs (q0, q1) and (q3, q4) alike
    auto pair = [&](int i, Real k_xi, Real k_eta) {
      const Real r0 = c * q[i] + s * q[i + 1], r1 = -s * q[i] + c * q[i + 1];
      const Real d0 = k_xi * r0 * dt, d1 = k_eta * r1 * dt;
      const Real o0 = q_hg[i], o1 = q_hg[i + 1];
      q_hg[i] += c * d0 - s * d1;
      q_hg[i + 1] += s * d0 + c * d1;
      work += 0.5 * ((o0 + q_hg[i]) * q[i] + (o1 + q_hg[i + 1]) * q[i + 1]) * dt;
    };
    pair(0, kx, ky);
    pair(3, kbx, kby);
    const Real o = q_hg[2];
    q_hg[2] += p.qw * k3 * q[2] * dt;
    work += 0.5 * (o + q_hg[2]) * q[2] * dt;
  } else if (p.ihq == 4 || p.ihq == 5) {
    for (int i = 0; i < 5; ++i) {
      const Real old = q_hg[i];
      q_hg[i] += qh[i] * k[i] * q[i] * dt;
      work += 0.5 * (old + q_hg[i]) * q[i] * dt;
    }
  } else {
    const Real mass[5] = {p.mnode, p.mnode, p.mnode, p.inode, p.inode};
    for (int i = 0; i < 5; ++i) {
      q_hg[i] = qh[i] * std::sqrt(k[i] * mass[i]) * q[i];
      work += q_hg[i] * q[i] * dt;
    }
  }
  for (int a = 0; a < 4; ++a) {
    f[a][0] += gam[a] * q_hg[0];
    f[a][1] += gam[a] * q_hg[1];
    f[a][2] += gam[a] * q_hg[2];
    mm[a][0] += gam[a] * (q_hg[3] - 0.5 * g.y[a] * q_hg[2]);
    mm[a][1] += gam[a] * (q_hg[4] + 0.5 * g.x[a] * q_hg[2]);
  }
  return work;
}

/// Drilling rotation stiffness (stiffness form): per corner the drilling rate
///   d_I = w_z,I - w_spin,  w_spin = 1/2 sum_J (b1_J v_y,J - b2_J v_x,J)
/// (the nodal angular velocity about e3 less the element's in-plane spin at the centre),
/// Q_I += kd d_I dt, moments m_z,I = Q_I and the conjugate in-plane forces
/// f_x,J = b2_J sum Q / 2, f_y,J = -b1_J sum Q / 2. Without it the nodal drilling rotation
/// of non-coplanar neighbours is free and relaxes their rotational continuity (docs/shells.md,
/// "Drilling rotation"). A rigid rotation gives d = 0. Adds to f/mm (local frame) and returns
/// the work of the step.
/// linear_free (ELFORM 16): w_z,I is replaced by its part in the mean and the hourglass pattern
/// h = (1, -1, 1, -1), w_z,I -> mean_J w_z,J + h_I (sum_J h_J w_z,J) / 4, so that drilling rates
/// varying linearly over the element (in-plane bending: the rotation changes along the element)
/// cost nothing; the mean and the hourglass pattern are tied as before. The moments stay the
/// work conjugates (q keeps to the same two patterns).
inline Real shell_drilling(const ShellGeometry& g, Real kd, const std::array<Vec3, 4>& v,
                           const std::array<Vec3, 4>& w, Real dt, std::array<Real, 4>& q,
                           std::array<Vec3, 4>& f, std::array<Vec3, 4>& mm, bool linear_free = false) {
  Real spin = 0;
  for (int a = 0; a < 4; ++a) spin += 0.5 * (g.b1[a] * v[a][1] - g.b2[a] * v[a][0]);
  static constexpr Real hg[4] = {1, -1, 1, -1};
  std::array<Real, 4> wz{w[0][2], w[1][2], w[2][2], w[3][2]};
  if (linear_free) {
    Real wm = 0, wh = 0;
    for (int a = 0; a < 4; ++a) {
      wm += 0.25 * w[a][2];
      wh += 0.25 * hg[a] * w[a][2];
    }
    for (int a = 0; a < 4; ++a) wz[a] = wm + hg[a] * wh;
  }
  Real work = 0, sum = 0;
  for (int a = 0; a < 4; ++a) {
    const Real d = wz[a] - spin;
    const Real old = q[a];
    q[a] += kd * d * dt;
    work += 0.5 * (old + q[a]) * d * dt;
    mm[a][2] += q[a];
    sum += q[a];
  }
  for (int a = 0; a < 4; ++a) {
    f[a][0] += 0.5 * g.b2[a] * sum;
    f[a][1] -= 0.5 * g.b1[a] * sum;
  }
  return work;
}

/// LS-DYNA's shell characteristic length, ISDO = 0: L = (1 + beta) A / (longest side), beta = 0
/// for quadrilaterals and 1 for triangles; ISDO = 1 uses the longer diagonal for quadrilaterals.
inline Real shell_characteristic_length(const std::array<Vec3, 4>& X, Real area, bool triangle, int isdo) {
  if (triangle) {
    const Real l = std::max({(X[1] - X[0]).norm(), (X[2] - X[1]).norm(), (X[0] - X[2]).norm()});
    return 2 * area / l;
  }
  Real l;
  if (isdo == 1) l = std::max((X[2] - X[0]).norm(), (X[3] - X[1]).norm());
  else l = std::max({(X[1] - X[0]).norm(), (X[2] - X[1]).norm(), (X[3] - X[2]).norm(), (X[0] - X[3]).norm()});
  return area / l;
}

/// Material axis of orthotropic shell layers as an angle (radians, about e3 from e1):
/// LS-DYNA's AOPT 0 (the element's x axis, side 1-2: angle 0), AOPT 2 (the global vector A
/// projected on the shell) and AOPT 3 (V x the shell normal). Other AOPT values return NaN.
inline Real shell_aopt_angle(int aopt, const Vec3& a, const Vec3& v, const Mat3& r) {
  Vec3 dir;
  if (aopt == 0) return 0;
  if (aopt == 2) dir = a;
  else if (aopt == 3) dir = v.cross(Vec3(r.row(2).transpose()));
  else return std::numeric_limits<Real>::quiet_NaN();
  const Real d1 = r.row(0).dot(dir), d2 = r.row(1).dot(dir);
  if (!(d1 * d1 + d2 * d2 > 1e-16 * dir.squaredNorm())) return std::numeric_limits<Real>::quiet_NaN();  // along the normal
  return std::atan2(d2, d1);
}

/// Gauss-Legendre points and weights on [-1, 1] for n = 1..10 (LS-DYNA's Gauss rule through
/// the thickness, points ascending from the bottom surface), by Newton on P_n.
inline void gauss_legendre(int n, Real* xi, Real* wt) {
  for (int i = 0; i < n; ++i) {
    Real x = -std::cos(M_PI * (i + 0.75) / (n + 0.5));
    Real dp = 1;
    for (int it = 0; it < 100; ++it) {
      Real p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const Real p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) { p1 = x; p0 = 1; }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const Real dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    Real p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const Real p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    if (n == 1) p0 = 1;
    dp = n * (x * p1 - p0) / (x * x - 1);
    xi[i] = x;
    wt[i] = 2 / ((1 - x * x) * dp * dp);
  }
  if (n == 1) {
    xi[0] = 0;
    wt[0] = 2;
  }
  for (int i = 0; i < n / 2; ++i) {  // exact symmetry about the mid-surface
    xi[n - 1 - i] = -xi[i];
    wt[n - 1 - i] = wt[i];
  }
  if (n % 2 == 1) xi[n / 2] = 0;
}

}  // namespace pontoon::kernels::element
