// SPDX-License-Identifier: MIT
/// @file
/// @brief Lane-major batch kernel of the one-point hexahedron (ELFORM 1) with *MAT_ELASTIC:
/// kinematics, Hughes-Winget rotation, elastic update, bulk viscosity, hourglass (IHQ 1-5),
/// internal forces and the element stable step for up to kBatch elements at once.
///
/// All arrays are [component][lane] so that every loop of the kernel runs over lanes with unit
/// stride and the compiler vectorises it (SSE2 by default, AVX2 through a runtime clone). The
/// physics is that of the scalar path of solid_stage.cpp (same formulas; results agree to
/// round-off); the caller gathers the inputs, scatters the outputs and handles the lanes the
/// kernel flags (volume <= 0, non-finite forces, a cube-root guess too far off).
#pragma once
#include "core/types.hpp"

namespace pontoon::fem {

/// Group constants of the batch kernel.
struct Hex8BatchParams {
  Real dt = 0;        ///< dt^{n-1/2} (> 0)
  Real lambda = 0, g = 0;  ///< Lame constants
  Real modulus = 0;   ///< lambda + 2G (rho c^2)
  Real rho0 = 0;
  Real q1 = 1.5, q2 = 0.06;
  Real qm = 0.1;
  int ihq = 1;        ///< 1..5 (0 is passed as 1)
};

/// Lane arrays of one batch (inputs, in/out state, outputs). About 52 KiB; one per thread.
struct alignas(64) Hex8Lanes {
  // inputs
  Real x[3][8][kBatch];   ///< current coordinates x^n
  Real v[3][8][kBatch];   ///< velocities v^{n-1/2}
  Real vol_old[kBatch], vol0[kBatch], q_old[kBatch];
  // in/out
  Real sig[6][kBatch];    ///< stress (tensor-shear Voigt), rotated and updated
  Real lq[kBatch];        ///< in: cube root of the previous volume (guess); out: cbrt(V)
  Real qhg[3][4][kBatch]; ///< IHQ 4/5 hourglass history
  // outputs
  Real f[3][8][kBatch];   ///< element nodal forces (internal + hourglass)
  Real vol[kBatch], q[kBatch], de[kBatch], dehg[kBatch], dt[kBatch], c[kBatch];
  Real finite[kBatch];    ///< 0 where every force component is finite, NaN otherwise
  Real lq_ratio[kBatch];  ///< V / guess^3 (the caller redoes the cube root when far from 1)
  // scratch
  Real dkk[kBatch];
};

/// First half: mid-step kinematics (B, D, W), Hughes-Winget rotation, elastic update and its
/// work (de), the current dV/dx (left in f) and volume, and the cube root of the volume by
/// Halley iterations from the guess lq (lq_ratio = V / guess^3). Lanes [0, n).
void hex8_elastic_batch_kinematics(const Hex8BatchParams& p, int n, Hex8Lanes& L);

/// Second half, after the caller redid lq where lq_ratio is far from 1: density, sound speed,
/// bulk viscosity and its work, internal and hourglass forces (f), hourglass energy, element
/// stable step, finiteness flag. Lanes [0, n).
void hex8_elastic_batch_forces(const Hex8BatchParams& p, int n, Hex8Lanes& L);

}  // namespace pontoon::fem
