// SPDX-License-Identifier: MIT
/// @file
/// @brief Basic numeric types shared by every module.
#pragma once
#include <cstdint>
#include <limits>
#include <Eigen/Core>

namespace pontoon {

using Real = double;            ///< floating point type of all physics
using Index = std::int64_t;     ///< dense index (nodes, elements, particles)
using Id = std::int64_t;        ///< LS-DYNA user ID (sparse, as written in the deck)

using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
/// Voigt vector in LS-DYNA order: xx yy zz xy yz zx.
using Voigt6 = Eigen::Matrix<Real, 6, 1>;

inline constexpr Real kInfinity = std::numeric_limits<Real>::infinity();
inline constexpr Index kInvalidIndex = -1;
/// Lanes per batch in element and particle kernels.
inline constexpr int kBatch = 64;

}  // namespace pontoon
