// SPDX-License-Identifier: MIT
/// @file
/// @brief Single-element patch tests against closed forms: uniaxial strain, uniaxial stress,
/// simple shear (Jaumann), bilinear plasticity, rigid rotation of a pre-stressed element.
///
/// The hypoelastic law with the rate of deformation integrates to logarithmic strain, so the
/// exact answers are written with eps = ln(L / L0).
#include <Eigen/Dense>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "fem/register.hpp"
#include "kernels/voigt.hpp"
#include "rigid/register.hpp"
#include "test_models.hpp"

namespace pontoon {
namespace {

constexpr Real kE = 2.0e11, kNu = 0.3, kRho = 7800;
const Real kG = kE / (2 * (1 + kNu));
const Real kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu));
const Real kK = kE / (3 * (1 - 2 * kNu));

state::StageRegistry registry() {
  state::StageRegistry r;
  fem::register_stages(r);
  rigid::register_stages(r);
  return r;
}

/// The element stress: h.solids needs a history request; read the frame instead.
Voigt6 element_stress(const engine::Simulation& sim) {
  const auto f = sim.frame();
  for (const auto& b : f.blocks)
    if (b.name == "solids")
      for (const auto& a : b.cell_data)
        if (a.name == "stress") return Eigen::Map<const Voigt6>(a.values.data());
  ADD_FAILURE() << "no solids block";
  return Voigt6::Zero();
}

struct UnitCube {
  model::Model m;
  std::vector<Index> nodes;
  explicit UnitCube(const model::Material& mat, int elform = 1) {
    const Index p = testing::add_solid_part(m, 1, mat, elform);
    nodes = testing::add_block(m, p, 1, 1, 1, Vec3::Zero(), Vec3(1, 1, 1));
  }
  const Vec3& x0(Index i) const { return m.nodes.x[i]; }
};

TEST(Patch, UniaxialStrain) {
  UnitCube c(testing::elastic(kRho, kE, kNu));
  const Index v = testing::add_constant_curve(c.m, 0.2);
  for (Index i : c.nodes) {
    testing::spc(c.m, i, c.x0(i)[0] == 0 ? 7 : 6);
    if (c.x0(i)[0] == 1) testing::prescribe(c.m, i, 1, 0, v);
  }
  c.m.termination.endcyc = 400;
  const auto reg = registry();
  engine::Simulation sim(c.m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Real L = sim.state().nodes.x[1][0];
  EXPECT_NEAR(L, 1 + 0.2 * sim.time(), 1e-14);
  const Real eps = std::log(L);
  const Voigt6 s = element_stress(sim);
  EXPECT_NEAR(s[0], (kLambda + 2 * kG) * eps, 1e-10 * (kLambda + 2 * kG) * eps);
  EXPECT_NEAR(s[1], kLambda * eps, 1e-10 * kLambda * eps);
  EXPECT_NEAR(s[2], kLambda * eps, 1e-10 * kLambda * eps);
  EXPECT_NEAR(s[3], 0, 1e-12 * s[0]);
  // stored energy: int sigma dV = (lambda + 2G) int ln(L) dL = (lambda + 2G) (L ln L - L + 1)
  const Real w = (kLambda + 2 * kG) * (L * std::log(L) - L + 1);
  EXPECT_NEAR(sim.global().internal, w, 1e-6 * w);
  EXPECT_NEAR(sim.global().hourglass, 0, 1e-12);
}

TEST(Patch, UniaxialStress) {
  UnitCube c(testing::elastic(kRho, kE, kNu));
  const Real rate = 0.2;
  const Index v = testing::add_constant_curve(c.m, rate);
  // lateral faces follow W = L^-nu (zero lateral stress for the hypoelastic law)
  const int npts = 4001;
  const Real tend = 400 * 1.6e-4;
  std::vector<Real> t(npts), w(npts);
  for (int k = 0; k < npts; ++k) {
    t[k] = tend * 1.2 * k / (npts - 1);
    w[k] = std::pow(1 + rate * t[k], -kNu) - 1;
  }
  const Index lat = testing::add_curve(c.m, t, w);
  for (Index i : c.nodes) {
    const Vec3 x = c.x0(i);
    if (x[0] == 0) testing::spc(c.m, i, 1);
    else testing::prescribe(c.m, i, 1, 0, v);
    if (x[1] == 0) testing::spc(c.m, i, 2);
    else testing::prescribe(c.m, i, 2, 2, lat);
    if (x[2] == 0) testing::spc(c.m, i, 4);
    else testing::prescribe(c.m, i, 3, 2, lat);
  }
  c.m.termination.endcyc = 400;
  const auto reg = registry();
  engine::Simulation sim(c.m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Real eps = std::log(sim.state().nodes.x[1][0]);
  const Voigt6 s = element_stress(sim);
  EXPECT_NEAR(s[0], kE * eps, 1e-6 * kE * eps);
  EXPECT_NEAR(s[1], 0, 1e-6 * kE * eps);
  EXPECT_NEAR(s[2], 0, 1e-6 * kE * eps);
}

TEST(Patch, SimpleShearFollowsJaumannClosedForm) {
  UnitCube c(testing::elastic(kRho, kE, kNu));
  const Real gdot = 0.6;
  const Index v = testing::add_constant_curve(c.m, gdot);
  for (Index i : c.nodes) {
    testing::spc(c.m, i, 6);                       // y, z fixed
    if (c.x0(i)[1] == 1) testing::prescribe(c.m, i, 1, 0, v);
    else testing::spc(c.m, i, 1);
  }
  c.m.termination.endcyc = 5000;
  const auto reg = registry();
  engine::Simulation sim(c.m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Real gamma = gdot * sim.time();
  ASSERT_GT(gamma, 0.3);
  const Voigt6 s = element_stress(sim);
  // Jaumann rate, constant simple shear: s_xy = G sin(g), s_xx = -s_yy = G (1 - cos(g))
  EXPECT_NEAR(s[3], kG * std::sin(gamma), 1e-6 * kG * gamma);
  EXPECT_NEAR(s[0], kG * (1 - std::cos(gamma)), 1e-6 * kG * gamma);
  EXPECT_NEAR(s[1], -kG * (1 - std::cos(gamma)), 1e-6 * kG * gamma);
  EXPECT_NEAR(s[2], 0, 1e-9 * kG * gamma);
}

TEST(Patch, BilinearPlasticityUniaxialStrain) {
  const Real sy = 2e8, et = 2e9;
  UnitCube c(testing::plastic_kinematic(kRho, kE, kNu, sy, et, 1.0));
  const Index v = testing::add_constant_curve(c.m, 0.2);
  for (Index i : c.nodes) {
    testing::spc(c.m, i, c.x0(i)[0] == 0 ? 7 : 6);
    if (c.x0(i)[0] == 1) testing::prescribe(c.m, i, 1, 0, v);
  }
  c.m.termination.endcyc = 400;
  const auto reg = registry();
  engine::Simulation sim(c.m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Real eps = std::log(sim.state().nodes.x[1][0]);
  const Real eps_y = sy / (2 * kG);
  ASSERT_GT(eps, 3 * eps_y);
  const Real H = kE * et / (kE - et);
  const Real q = sy + 2 * kG * H / (3 * kG + H) * (eps - eps_y);
  const Voigt6 s = element_stress(sim);
  const Real sxx = kK * eps + 2.0 / 3.0 * q, syy = kK * eps - 1.0 / 3.0 * q;
  EXPECT_NEAR(s[0], sxx, 1e-9 * sxx);
  EXPECT_NEAR(s[1], syy, 1e-9 * sxx);
  EXPECT_NEAR(kernels::von_mises(s), q, 1e-9 * q);
  // effective plastic strain: dlam = 2G/(3G+H) deps after yield
  const auto f = sim.frame();
  Real epsp = -1;
  for (const auto& b : f.blocks)
    for (const auto& a : b.cell_data)
      if (a.name == "effective_plastic_strain") epsp = a.values[0];
  EXPECT_NEAR(epsp, 2 * kG / (3 * kG + H) * (eps - eps_y), 1e-9);
}

TEST(Patch, RigidRotationOfPrestressedElementKeepsInvariants) {
  UnitCube c(testing::elastic(kRho, kE, kNu));
  // phase 1 (0..t1): stretch x by s; phase 2 (t1..t2): rotate 90 degrees about z
  // phase 1 (0..t1): stretch x by s; hold to th; phase 2 (th..t2): rotate 90 degrees about z; hold
  const Real s = 1e-3, t1 = 0.02, th = 0.03, t2 = 0.2, tend = 0.21;
  const int n2 = 8000;
  for (Index i : c.nodes) {
    const Vec3 X = c.x0(i);
    std::vector<Real> t{0}, ux{0}, uy{0};
    t.push_back(t1);
    ux.push_back(X[0] * s);
    uy.push_back(0);
    for (int k = 0; k <= n2; ++k) {
      const Real tk = th + (t2 - th) * k / n2, ang = 0.5 * M_PI * k / n2;
      const Real xs = X[0] * (1 + s), ys = X[1];
      t.push_back(tk);
      ux.push_back(std::cos(ang) * xs - std::sin(ang) * ys - X[0]);
      uy.push_back(std::sin(ang) * xs + std::cos(ang) * ys - X[1]);
    }
    t.push_back(10);
    ux.push_back(ux.back());
    uy.push_back(uy.back());
    testing::prescribe(c.m, i, 1, 2, testing::add_curve(c.m, t, ux));
    testing::prescribe(c.m, i, 2, 2, testing::add_curve(c.m, t, uy));
    testing::spc(c.m, i, 4);
  }
  c.m.timestep.dtinit = 1e-5;
  c.m.termination.endtim = tend;
  const auto reg = registry();
  engine::Simulation sim(c.m, reg);
  // run into the hold after the stretch, record, then through the rotation into the final hold
  while (sim.time() < 0.5 * (t1 + th) && sim.step()) {}
  const Voigt6 s1 = element_stress(sim);
  const Real ie1 = sim.global().internal;
  while (sim.time() < 0.5 * (t2 + tend) && sim.step()) {}
  const Voigt6 s2 = element_stress(sim);
  const Real ie2 = sim.global().internal;
  ASSERT_GT(std::abs(s1[0]), 1e7);
  EXPECT_NEAR(kernels::von_mises(s2), kernels::von_mises(s1), 1e-5 * std::abs(s1[0]));
  EXPECT_NEAR(kernels::voigt_trace(s2), kernels::voigt_trace(s1), 1e-5 * std::abs(s1[0]));
  // the stretched x direction is now y
  EXPECT_NEAR(s2[1], s1[0], 1e-4 * std::abs(s1[0]));
  EXPECT_NEAR(s2[0], s1[1], 1e-4 * std::abs(s1[0]));
  EXPECT_NEAR(ie2, ie1, 1e-4 * ie1);
}

}  // namespace
}  // namespace pontoon
