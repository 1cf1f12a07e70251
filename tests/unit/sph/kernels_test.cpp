// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH kernels: normalisation and gradient consistency, 1D-3D, uniform and perturbed lattices.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kernels/sph/kernels.hpp"

using namespace pontoon;
using namespace pontoon::kernels::sph;

namespace {

/// Integral of W over space by radial quadrature (exact normalisation check).
template <class K, int D>
Real radial_integral(Real h) {
  const int n = 20000;
  const Real rmax = K::support * h, dr = rmax / n;
  Real s = 0;
  for (int k = 0; k < n; ++k) {
    const Real r = (k + 0.5) * dr;
    const Real shell = D == 1 ? 2.0 : D == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
    s += K::w(r, h) * shell * dr;
  }
  return s;
}

/// Checks F = (dW/dr) / r against a central difference of W.
template <class K>
void check_gradient_formula(Real h) {
  for (Real q = 0.05; q < K::support; q += 0.0731) {
    const Real r = q * h, dr = 1e-6 * h;
    const Real dw = (K::w(r + dr, h) - K::w(r - dr, h)) / (2 * dr);
    EXPECT_NEAR(K::f(r, h) * r, dw, 1e-6 * std::abs(K::w(0, h)) / h) << "q = " << q;
  }
}

struct LatticeSums {
  Real norm = 0;          ///< sum V W (should be 1)
  Vec3 grad = Vec3::Zero();   ///< sum V grad W (should be 0)
  Mat3 first = Mat3::Zero();  ///< sum V (x_j - x_i) (x) grad_i W (should be I)
};

/// Sums around the lattice point at the origin; `jitter` is the random displacement / dx.
template <class K, int D>
LatticeSums lattice(Real dx, Real hfac, Real jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-jitter, jitter);
  const Real h = hfac * dx;
  const int m = static_cast<int>(std::ceil(K::support * hfac)) + 2;
  LatticeSums s;
  const Real vol = std::pow(dx, D);
  for (int k = (D == 3 ? -m : 0); k <= (D == 3 ? m : 0); ++k)
    for (int j = (D >= 2 ? -m : 0); j <= (D >= 2 ? m : 0); ++j)
      for (int i = -m; i <= m; ++i) {
        Vec3 xj(i * dx, j * dx, k * dx);
        const bool centre = i == 0 && j == 0 && k == 0;
        if (!centre) for (int d = 0; d < D; ++d) xj[d] += u(rng) * dx;
        const Vec3 rij = -xj;  // x_i - x_j with x_i = 0
        const Real r = rij.norm();
        s.norm += vol * K::w(r, h);
        const Vec3 g = K::f(r, h) * rij;
        s.grad += vol * g;
        s.first += vol * (xj * g.transpose());
      }
  return s;
}

template <class K, int D>
void report(const char* name, Real hfac, Real jitter, Real tol_norm, Real tol_grad, Real tol_first) {
  const Real dx = 0.01;
  const LatticeSums s = lattice<K, D>(dx, hfac, jitter, 7);
  Mat3 id = Mat3::Zero();
  for (int d = 0; d < D; ++d) id(d, d) = 1;
  const Real e_norm = std::abs(s.norm - 1);
  const Real e_grad = s.grad.norm() * dx;  // dimensionless
  const Real e_first = (s.first - id).cwiseAbs().maxCoeff();
  std::printf("[kernel] %-10s D=%d h/dx=%.2f jitter=%.2f: |sum VW - 1| = %.2e, |sum V gradW| dx = %.2e, "
              "max|sum V r(x)gradW - I| = %.2e\n", name, D, hfac, jitter, e_norm, e_grad, e_first);
  EXPECT_LT(e_norm, tol_norm);
  EXPECT_LT(e_grad, tol_grad);
  EXPECT_LT(e_first, tol_first);
}

}  // namespace

TEST(SphKernel, IntegratesToOne) {
  const Real h = 0.37;
  EXPECT_NEAR((radial_integral<CubicBSpline<1>, 1>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<CubicBSpline<2>, 2>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<CubicBSpline<3>, 3>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<QuinticSpline<1>, 1>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<QuinticSpline<2>, 2>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<QuinticSpline<3>, 3>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<WendlandC2<1>, 1>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<WendlandC2<2>, 2>(h)), 1.0, 1e-6);
  EXPECT_NEAR((radial_integral<WendlandC2<3>, 3>(h)), 1.0, 1e-6);
}

TEST(SphKernel, GradientMatchesDerivative) {
  check_gradient_formula<CubicBSpline<2>>(0.5);
  check_gradient_formula<CubicBSpline<3>>(0.5);
  check_gradient_formula<QuinticSpline<3>>(0.5);
  check_gradient_formula<WendlandC2<2>>(0.5);
  check_gradient_formula<WendlandC2<3>>(0.5);
  // Thesis eq. 3.31 shape: theta(0) = 1, theta(1) = 1/4, theta(2) = 0, continuous first derivative.
  EXPECT_DOUBLE_EQ(CubicBSpline<3>::theta(0), 1.0);
  EXPECT_DOUBLE_EQ(CubicBSpline<3>::theta(1), 0.25);
  EXPECT_DOUBLE_EQ(CubicBSpline<3>::theta(2), 0.0);
}

TEST(SphKernel, UniformLatticeConsistency) {
  // h = 1.2 dx (CSLH default). Measured: cubic |sum VW - 1| 2.4e-4 (2D) / 8.1e-4 (3D), first
  // moment within 0.9 % / 1.8 %; Wendland C2 is coarser at this h/dx (1.8 %, 3.6 %); quintic
  // (h = dx, support 3 dx) within 0.3 %. The zeroth-order gradient vanishes by symmetry.
  report<CubicBSpline<2>, 2>("cubic", 1.2, 0.0, 1e-3, 1e-12, 1.2e-2);
  report<CubicBSpline<3>, 3>("cubic", 1.2, 0.0, 2e-3, 1e-12, 2.5e-2);
  report<WendlandC2<2>, 2>("wendland", 1.2, 0.0, 2.5e-2, 1e-12, 4.5e-2);
  report<WendlandC2<3>, 3>("wendland", 1.2, 0.0, 2.5e-2, 1e-12, 2.5e-2);
  report<QuinticSpline<2>, 2>("quintic", 1.0, 0.0, 1e-3, 1e-12, 2e-3);
  report<QuinticSpline<3>, 3>("quintic", 1.0, 0.0, 5e-3, 1e-12, 5e-3);
}

TEST(SphKernel, PerturbedLatticeConsistency) {
  // +-10 % random displacement of every neighbour (uniform, per axis). Measured: |sum VW - 1|
  // 0.5-2.6 %, |sum V gradW| dx 2.6-8.3 %, first moment within 3-4 %.
  report<CubicBSpline<2>, 2>("cubic", 1.2, 0.1, 3e-2, 0.1, 6e-2);
  report<CubicBSpline<3>, 3>("cubic", 1.2, 0.1, 3e-2, 0.1, 6e-2);
  report<WendlandC2<2>, 2>("wendland", 1.2, 0.1, 4e-2, 0.1, 6e-2);
  report<WendlandC2<3>, 3>("wendland", 1.2, 0.1, 4e-2, 0.1, 6e-2);
}
