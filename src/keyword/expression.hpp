// SPDX-License-Identifier: MIT
/// @file
/// @brief Arithmetic expressions of *PARAMETER_EXPRESSION.
///
/// Operators `+ - * /`, power `**` or `^` (right associative, binds tighter than unary minus:
/// `-2**2` is -4, as in Fortran), parentheses, numbers (`1.5e3`, `1.5d3`), the constant `pi`,
/// parameter names with or without a leading `&`, and the functions sin cos tan asin acos atan
/// atan2 sinh cosh tanh sqrt exp log log10 abs min max int nint aint anint sign mod pow floor ceil.
/// Names are case-insensitive; trigonometric functions work in radians.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace pontoon::keyword {

/// Looks a parameter up by name (as written, without `&`); nullopt if undefined. May set
/// `error` (e.g. a character parameter used in arithmetic).
using ParameterLookup = std::function<std::optional<double>(std::string_view name, std::string& error)>;

/// Evaluate `text`. Returns nullopt and sets `error` on a syntax error, an undefined name or a
/// result that is not finite.
std::optional<double> evaluate_expression(std::string_view text, const ParameterLookup& lookup,
                                          std::string& error);

}  // namespace pontoon::keyword
