// SPDX-License-Identifier: MIT
/// @file
/// @brief FE verification decks (decks/verification) against exact answers: the thesis EOS study,
/// rigid bodies, elastic bar wave speed, single-element patch tests and the Taylor bar.
///
/// Each test reads its deck with the keyword reader, builds the model and drives the engine
/// directly, so it can look at the state between cycles. `pontoon run` on the same decks is
/// covered by the CLI tests next to these (tests/verification/CMakeLists.txt).
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "fem/register.hpp"
#include "kernels/eos/gruneisen.hpp"
#include "kernels/eos/linear_polynomial.hpp"
#include "kernels/voigt.hpp"
#include "keyword/deck.hpp"
#include "keyword/schema.hpp"
#include "model/builder.hpp"
#include "model/model.hpp"
#include "rigid/register.hpp"

namespace pontoon {
namespace {

std::string deck_path(const std::string& name) {
  return std::string(PONTOON_VERIFICATION_DECKS) + "/" + name + "/" + name + ".k";
}

model::Model load(const std::string& name) {
  Diagnostics diag;
  const keyword::Deck deck = keyword::read_deck(deck_path(name), keyword::SchemaRegistry::builtin(), diag);
  model::Model m;
  if (!diag.has_errors()) m = model::build_model(deck, diag);
  for (const auto& d : diag.items())
    if (d.severity == Severity::Error) ADD_FAILURE() << d.to_string();
  return m;
}

state::StageRegistry registry() {
  state::StageRegistry r;
  fem::register_stages(r);
  rigid::register_stages(r);
  return r;
}

/// Cell array `name` of block `block` in the current frame.
std::vector<Real> cell_array(const engine::Simulation& sim, const std::string& block, const std::string& name) {
  const auto f = sim.frame();
  for (const auto& b : f.blocks)
    if (b.name == block)
      for (const auto& a : b.cell_data)
        if (a.name == name) return a.values;
  ADD_FAILURE() << "no cell array " << name << " in block " << block;
  return {};
}

Voigt6 element_stress(const engine::Simulation& sim) {
  const auto v = cell_array(sim, "solids", "stress");
  Voigt6 s = Voigt6::Zero();
  for (int k = 0; k < 6 && k < static_cast<int>(v.size()); ++k) s[k] = v[k];
  return s;
}

// ---- thesis EOS study ---------------------------------------------------------------------------

class EosStudy : public ::testing::TestWithParam<const char*> {};

TEST_P(EosStudy, PressureFollowsEosWithEnergyIntegratedAlongThePath) {
  const std::string name = GetParam();
  const model::Model m = load(name);
  ASSERT_EQ(m.solids.size(), 1u);
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  const model::Eos& eos = m.eos.at(0);
  const Real rho0 = m.materials.at(0).density;
  // p(mu, E) of the deck's EOS (independent of the element code)
  auto p_of = [&](Real mu, Real e) {
    if (eos.kind == model::EosKind::Gruneisen)
      return kernels::eos::pressure(std::get<kernels::eos::GruneisenParams>(eos.params), rho0, mu, e);
    return kernels::eos::pressure(std::get<kernels::eos::LinearPolynomialParams>(eos.params), mu, e);
  };
  const Real e0 = eos.kind == model::EosKind::Gruneisen ? std::get<kernels::eos::GruneisenParams>(eos.params).e0
                                                         : std::get<kernels::eos::LinearPolynomialParams>(eos.params).e0;
  // reference: dE/dV = -p(mu(V), E) with RK4 in the relative volume V (adiabatic path)
  auto reference = [&](Real v_target) {
    const int n = 4000;
    Real v = 1, e = e0;
    const Real h = (v_target - 1) / n;
    auto f = [&](Real vv, Real ee) { return -p_of(1 / vv - 1, ee); };
    for (int k = 0; k < n; ++k) {
      const Real k1 = f(v, e), k2 = f(v + h / 2, e + h / 2 * k1), k3 = f(v + h / 2, e + h / 2 * k2), k4 = f(v + h, e + h * k3);
      e += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      v += h;
    }
    return p_of(1 / v_target - 1, e);
  };
  std::filesystem::create_directories("verification");
  std::ofstream csv("verification/" + name + ".csv");
  csv << "# mu, p_pontoon, p_eos (energy integrated along the path) [Pa]\n";
  Real worst = 0, p_max = 0;
  int samples = 0;
  while (sim.step()) {
    if (sim.cycle() % 100 != 0) continue;
    const Real vol = cell_array(sim, "solids", "density")[0];
    const Real v_rel = rho0 / vol;
    const Real mu = 1 / v_rel - 1;
    const Real p = cell_array(sim, "solids", "pressure")[0];
    const Real pr = reference(v_rel);
    csv << mu << ", " << p << ", " << pr << "\n";
    p_max = std::max(p_max, std::abs(pr));
    if (mu > 0.01) {
      worst = std::max(worst, std::abs(p - pr) / std::abs(pr));
      ++samples;
    }
  }
  ASSERT_TRUE(sim.result().normal()) << sim.result().message;
  ASSERT_GT(samples, 20);
  EXPECT_LT(worst, 0.01) << name << ": worst relative pressure error " << worst;
  std::printf("[ %s ] max |p - p_eos| / p_eos = %.3e over %d samples, p_max = %.4e Pa\n", name.c_str(), worst, samples, p_max);
  EXPECT_NEAR(sim.global().energy_ratio, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Thesis, EosStudy,
                         ::testing::Values("eos_linear_polynomial", "eos_gruneisen_kuroda", "eos_gruneisen_hertel",
                                           "eos_gruneisen_liu", "eos_gruneisen_tabiei", "eos_gruneisen_webster"));

// ---- rigid bodies -------------------------------------------------------------------------------

TEST(RigidThrow, CentreOfMassFollowsClosedForm) {
  const model::Model m = load("rigid_throw");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  Real worst_x = 0, worst_v = 0;
  int n = 0;
  const Real z0 = 0.25, v0 = 10, g = 9.81;
  while (sim.step()) {
    if (sim.cycle() % 50 != 0) continue;
    const auto h = sim.sample(state::kRbdout);
    const Real t = h.time;
    const Real z = z0 + v0 * t - 0.5 * g * t * t, vz = v0 - g * t;
    const auto& rb = h.rigid_bodies.at(0);
    worst_x = std::max(worst_x, std::abs(rb.x[2] - z) / std::max(std::abs(z), 1.0));
    worst_v = std::max(worst_v, std::abs(rb.v[2] - vz) / std::max(std::abs(vz), 1.0));
    ++n;
  }
  ASSERT_TRUE(sim.result().normal()) << sim.result().message;
  ASSERT_GT(n, 10);
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_v, 1e-6);
  std::printf("[ rigid_throw ] max rel. error: c.g. z %.2e, v_z %.2e\n", worst_x, worst_v);
  EXPECT_NEAR(sim.global().energy_ratio, 1.0, 0.01);
}

TEST(RigidCmo, ConstrainedDirectionsDoNotMove) {
  const model::Model m = load("rigid_cmo");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  Real max_xy = 0, max_rot = 0;
  while (sim.step()) {
    const auto h = sim.sample(state::kRbdout);
    const auto& rb = h.rigid_bodies.at(0);
    max_xy = std::max({max_xy, std::abs(rb.displacement[0]), std::abs(rb.displacement[1])});
    max_rot = std::max(max_rot, rb.omega.norm());
  }
  ASSERT_TRUE(sim.result().normal()) << sim.result().message;
  EXPECT_EQ(max_xy, 0.0);
  EXPECT_EQ(max_rot, 0.0);
  // z follows the prescribed velocity curve (SF = 2): int_0^t v dt = -0.5 + 2 (t - 0.5) for t >= 0.5
  const auto h = sim.sample(state::kRbdout);
  const auto& rb = h.rigid_bodies.at(0);
  EXPECT_NEAR(rb.displacement[2], -0.5 + 2 * (h.time - 0.5), 1e-6);
  // the work of the constraint and prescribed-motion reactions balances the kinetic energy
  EXPECT_NEAR(sim.global().energy_ratio, 1.0, 0.01);
  const auto& n = sim.state().nodes;
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_EQ(n.x[i][0], n.x0[i][0]);
    EXPECT_EQ(n.x[i][1], n.x0[i][1]);
  }
}

// ---- elastic bar --------------------------------------------------------------------------------

TEST(ElasticBar, WaveSpeedAndEnergy) {
  const model::Model m = load("elastic_bar");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  ASSERT_EQ(m.output.history_nodes.size(), 2u);
  const Index na = m.output.history_nodes[0], nb = m.output.history_nodes[1];
  const Real za = m.nodes.x[na][2], zb = m.nodes.x[nb][2];
  // the first time each station reaches half the driving speed (linear interpolation)
  Real ta = -1, tb = -1, va_prev = 0, vb_prev = 0, t_prev = 0, worst_ratio = 0;
  while (sim.step()) {
    const Real t = sim.time();
    const Real va = sim.state().nodes.v[na][2], vb = sim.state().nodes.v[nb][2];
    if (ta < 0 && va >= 0.5) ta = t_prev + (0.5 - va_prev) / (va - va_prev) * (t - t_prev);
    if (tb < 0 && vb >= 0.5) tb = t_prev + (0.5 - vb_prev) / (vb - vb_prev) * (t - t_prev);
    va_prev = va;
    vb_prev = vb;
    t_prev = t;
    if (sim.cycle() > 10) worst_ratio = std::max(worst_ratio, std::abs(sim.global().energy_ratio - 1));
  }
  ASSERT_TRUE(sim.result().normal()) << sim.result().message;
  ASSERT_GT(ta, 0);
  ASSERT_GT(tb, ta);
  const auto& el = std::get<kernels::material::ElasticParams>(m.materials.at(0).params);
  const Real c0 = std::sqrt(el.e / el.ro);
  const Real c = (zb - za) / (tb - ta);
  std::printf("[ elastic_bar ] front speed %.2f m/s vs sqrt(E/rho) = %.2f m/s (%.3f %%); max |energy ratio - 1| %.2e\n", c, c0,
              100 * (c / c0 - 1), worst_ratio);
  EXPECT_NEAR(c, c0, 0.01 * c0);
  EXPECT_LT(worst_ratio, 0.005);
}

// ---- patch tests --------------------------------------------------------------------------------

struct Elastic {
  Real e, nu, g, lambda, k;
  explicit Elastic(Real e_, Real nu_) : e(e_), nu(nu_) {
    g = e / (2 * (1 + nu));
    lambda = e * nu / ((1 + nu) * (1 - 2 * nu));
    k = e / (3 * (1 - 2 * nu));
  }
};

Real stretch_of(const engine::Simulation& sim) {
  Real x = 0;
  for (const auto& p : sim.state().nodes.x) x = std::max(x, p[0]);
  return x;
}

TEST(Patch, UniaxialStrainDeck) {
  const model::Model m = load("patch_uniaxial_strain");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Elastic c(2e11, 0.3);
  const Real eps = std::log(stretch_of(sim));
  const Voigt6 s = element_stress(sim);
  EXPECT_NEAR(s[0], (c.lambda + 2 * c.g) * eps, 1e-10 * (c.lambda + 2 * c.g) * eps);
  EXPECT_NEAR(s[1], c.lambda * eps, 1e-10 * c.lambda * eps);
  EXPECT_NEAR(s[2], c.lambda * eps, 1e-10 * c.lambda * eps);
  // The face starts at full speed from rest: the kinetic energy of that jump has no work
  // counterpart (about 4e-6 of the total here); everything after it balances.
  EXPECT_NEAR(sim.global().energy_ratio, 1.0, 1e-4);
}

TEST(Patch, SimpleShearDeck) {
  const model::Model m = load("patch_simple_shear");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Elastic c(2e11, 0.3);
  Real top = 0;
  for (const auto& p : sim.state().nodes.x) top = std::max(top, p[0]);
  const Real gamma = top - 1.0;  // the top face moved by gamma (unit height)
  ASSERT_GT(gamma, 0.3);
  const Voigt6 s = element_stress(sim);
  EXPECT_NEAR(s[3], c.g * std::sin(gamma), 1e-6 * c.g * gamma);
  EXPECT_NEAR(s[0], c.g * (1 - std::cos(gamma)), 1e-6 * c.g * gamma);
  EXPECT_NEAR(s[1], -c.g * (1 - std::cos(gamma)), 1e-6 * c.g * gamma);
}

TEST(Patch, BilinearPlasticityDeck) {
  const model::Model m = load("patch_bilinear_plasticity");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  engine::NullSink sink;
  ASSERT_TRUE(sim.run(sink).normal());
  const Elastic c(2e11, 0.3);
  const Real sy = 2e8, et = 2e9;
  const Real eps = std::log(stretch_of(sim));
  const Real eps_y = sy / (2 * c.g);
  ASSERT_GT(eps, 3 * eps_y);
  const Real H = c.e * et / (c.e - et);
  const Real q = sy + 2 * c.g * H / (3 * c.g + H) * (eps - eps_y);
  const Voigt6 s = element_stress(sim);
  EXPECT_NEAR(s[0], c.k * eps + 2.0 / 3.0 * q, 1e-9 * s[0]);
  EXPECT_NEAR(s[1], c.k * eps - 1.0 / 3.0 * q, 1e-9 * s[0]);
  EXPECT_NEAR(kernels::von_mises(s), q, 1e-9 * q);
}

// ---- Taylor bar ---------------------------------------------------------------------------------

TEST(TaylorBar, FinalLengthAndHourglassEnergy) {
  const model::Model m = load("taylor_bar");
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  engine::NullSink sink;
  const auto r = sim.run(sink);
  ASSERT_TRUE(r.normal()) << r.message;
  Real top = 0, rmax = 0;
  for (const auto& p : sim.state().nodes.x) {
    top = std::max(top, p[2]);
    rmax = std::max(rmax, std::hypot(p[0], p[1]));
  }
  const auto& g = sim.global();
  const Real lf = top * 1e3, ref = 21.44;
  std::printf("[ taylor_bar ] final length %.3f mm (reference 21.42-21.47), mushroom radius %.3f mm (ref ~7.0), "
              "KE %.3f J, IE %.3f J, HG %.3f J (%.2f %% of IE), cycles %lld\n",
              lf, rmax * 1e3, 4 * g.kinetic, 4 * g.internal, 4 * g.hourglass, 100 * g.hourglass / g.internal,
              static_cast<long long>(r.cycles));
  EXPECT_NEAR(lf, ref, 0.03 * ref);
  EXPECT_LT(g.hourglass, 0.10 * g.internal);
}

}  // namespace
}  // namespace pontoon
