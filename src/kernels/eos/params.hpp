// SPDX-License-Identifier: MIT
/// @file
/// @brief Equation-of-state parameter structs (thesis eqs. 4.1-4.4).
#pragma once
#include "core/types.hpp"

namespace pontoon::kernels::eos {

/// *EOS_LINEAR_POLYNOMIAL: p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) E,
/// mu = rho/rho0 - 1; C2 mu^2 and C6 mu^2 act only in compression (LS-DYNA convention).
struct LinearPolynomialParams {
  Real c0 = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0, c6 = 0;
  Real e0 = 0;  ///< E0: initial internal energy per unit reference volume
  Real v0 = 1;  ///< V0: initial relative volume
};

/// *EOS_GRUNEISEN: Mie-Gruneisen with a cubic shock-velocity fit.
struct GruneisenParams {
  Real c = 0;      ///< C: intercept of the us-up curve (bulk sound speed)
  Real s1 = 0, s2 = 0, s3 = 0;  ///< S1 S2 S3: slope coefficients
  Real gamma0 = 0; ///< GAMAO: Gruneisen gamma
  Real a = 0;      ///< A: first-order volume correction to gamma0
  Real e0 = 0;     ///< E0: initial internal energy per unit reference volume
  Real v0 = 1;     ///< V0: initial relative volume
};

}  // namespace pontoon::kernels::eos
