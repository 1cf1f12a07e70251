// SPDX-License-Identifier: MIT
/// @file
/// @brief The lane-major ELFORM 1 batch kernel against the scalar element loop: a distorted,
/// randomly moving elastic block (several batches, the last one partial) for each hourglass
/// form, a few cycles, nodal state, stresses and energies equal to round-off.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "fem/register.hpp"
#include "rigid/register.hpp"
#include "test_models.hpp"

namespace pontoon {
namespace {

state::StageRegistry registry() {
  state::StageRegistry r;
  fem::register_stages(r);
  rigid::register_stages(r);
  return r;
}

model::Model distorted_block(int ihq, Real q1, Real q2) {
  model::Model m;
  const Index p = testing::add_solid_part(m, 1, testing::elastic(7800, 2.0e11, 0.3), 1);
  const Real h = 0.01;
  const auto nodes = testing::add_block(m, p, 6, 5, 5, Vec3::Zero(), Vec3(6 * h, 5 * h, 5 * h));  // 150 elements
  m.hourglass_default.ihq = ihq;
  m.hourglass_default.qm = 0.1;
  m.bulk_viscosity.q1 = q1;
  m.bulk_viscosity.q2 = q2;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (Index i : nodes) {
    for (int d = 0; d < 3; ++d) m.nodes.x[i][d] += 0.2 * h * u(rng);
    const Vec3 x = m.nodes.x[i];
    model::InitialNodeVelocity v;
    v.node = i;
    // rigid spin + compression + random velocities
    v.v = Vec3(-300 * x[1] - 500 * x[0], 300 * x[0], -400 * x[2]) + Vec3(u(rng), u(rng), u(rng)) * 5.0;
    m.initial_node_velocities.push_back(v);
  }
  m.termination.endcyc = 8;
  m.termination.endtim = 1.0;
  return m;
}

struct Result {
  std::vector<Vec3> x, v;
  std::vector<Real> stress;
  Real internal = 0, hourglass = 0, dt = 0;
};

Result run(const model::Model& m, bool batch) {
  fem::set_solid_batch_path(batch);
  const auto reg = registry();
  engine::Simulation sim(m, reg);
  engine::NullSink sink;
  engine::RunOptions opt;
  opt.max_energy_ratio = 0;
  opt.min_energy_ratio = 0;
  const auto r = sim.run(sink, opt);
  fem::set_solid_batch_path(true);
  EXPECT_TRUE(r.normal()) << r.message;
  Result out;
  out.x = sim.state().nodes.x;
  out.v = sim.state().nodes.v;
  out.internal = sim.global().internal;
  out.hourglass = sim.global().hourglass;
  out.dt = sim.global().dt;
  for (const auto& b : sim.frame().blocks)
    for (const auto& a : b.cell_data)
      if (a.name == "stress") out.stress = a.values;
  return out;
}

Real rel_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  Real d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
    s = std::max(s, a[i].cwiseAbs().maxCoeff());
  }
  return s > 0 ? d / s : d;
}

Real rel_diff(const std::vector<Real>& a, const std::vector<Real>& b) {
  Real d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    s = std::max(s, std::abs(a[i]));
  }
  return s > 0 ? d / s : d;
}

struct BatchCase { int ihq; Real q1, q2; };
class SolidBatch : public ::testing::TestWithParam<BatchCase> {};

TEST_P(SolidBatch, MatchesScalarPath) {
  const auto c = GetParam();
  const model::Model m = distorted_block(c.ihq, c.q1, c.q2);
  const Result s = run(m, false);
  const Result b = run(m, true);
  ASSERT_EQ(s.stress.size(), b.stress.size());
  ASSERT_FALSE(s.stress.empty());
  EXPECT_LT(rel_diff(s.x, b.x), 1e-12);
  // velocities: relative to the velocity change, not only to the initial field
  std::vector<Vec3> dv_s(s.v.size()), dv_b(b.v.size());
  for (std::size_t i = 0; i < s.v.size(); ++i) {
    dv_s[i] = s.v[i] - m.initial_node_velocities[i].v;
    dv_b[i] = b.v[i] - m.initial_node_velocities[i].v;
  }
  EXPECT_LT(rel_diff(dv_s, dv_b), 1e-12);
  EXPECT_LT(rel_diff(s.stress, b.stress), 1e-12);
  EXPECT_NEAR(s.internal, b.internal, 1e-12 * std::abs(s.internal));
  EXPECT_NEAR(s.hourglass, b.hourglass, 1e-12 * std::abs(s.hourglass) + 1e-300);
  EXPECT_NEAR(s.dt, b.dt, 1e-13 * s.dt);
  EXPECT_GT(s.internal, 0.0);
  if (c.ihq != 0) {
    EXPECT_GT(s.hourglass, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Forms, SolidBatch,
                         ::testing::Values(BatchCase{1, 1.5, 0.06}, BatchCase{2, 1.5, 0.06}, BatchCase{3, 0.0, 0.0},
                                           BatchCase{4, 1.5, 0.06}, BatchCase{5, 1.5, 0.06}));

}  // namespace
}  // namespace pontoon
