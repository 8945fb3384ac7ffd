#pragma once
/// @file
/// Argument checks shared by every room: each throws manikin::InvalidArgument with a message naming the
/// argument and its bad value.

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "manikin/core/error.hpp"

namespace manikin {

/// Formats a double for messages: shortest round-trip form, "nan", "inf", "-inf".
std::string format_number(double value);

/// Throws unless `value` is finite.
void check_finite(double value, std::string_view name);
/// Throws unless `value` is finite and > 0.
void check_positive(double value, std::string_view name);
/// Throws unless `value` is finite and lo <= value <= hi.
void check_in_range(double value, double lo, double hi, std::string_view name);
/// Throws unless the count lo <= value <= hi ("starts is 0; it must be in [1, 1000000]").
void check_count(long long value, long long lo, long long hi, std::string_view name);
/// Throws unless `value` is one of `choices` ("sex is 'males'; expected one of ['male', 'female']", the
/// words of Python's message).
void check_choice(std::string_view value, std::string_view name,
                  std::initializer_list<std::string_view> choices);

/// Throws unless every entry of `m` is finite; the message gives the first bad index ("theta[3, 1] is nan").
template <typename Derived>
void check_all_finite(const Eigen::DenseBase<Derived>& m, std::string_view name) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw InvalidArgument(std::string(name) + "[" + std::to_string(i) + ", " + std::to_string(j) +
                              "] is " + format_number(m(i, j)) + "; every entry must be finite");
}

/// Throws unless every entry of a computed result is finite: finite inputs can still overflow (a 1e200 m
/// segment); the message says so instead of passing inf or NaN on.
template <typename Derived>
void check_result_finite(const Eigen::DenseBase<Derived>& m, std::string_view name) {
  if (!m.derived().allFinite())
    throw InvalidArgument("the computed " + std::string(name) +
                          " is not finite: the inputs are too large for double precision (overflow)");
}

/// Throws unless `m` has the given number of rows and columns (a negative expectation is not checked).
template <typename Derived>
void check_shape(const Eigen::DenseBase<Derived>& m, Eigen::Index rows, Eigen::Index cols,
                 std::string_view name) {
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols))
    throw InvalidArgument(std::string(name) + " has shape (" + std::to_string(m.rows()) + ", " +
                          std::to_string(m.cols()) + "), expected (" +
                          (rows >= 0 ? std::to_string(rows) : std::string("any")) + ", " +
                          (cols >= 0 ? std::to_string(cols) : std::string("any")) + ")");
}

}  // namespace manikin
