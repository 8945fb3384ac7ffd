#pragma once
/// @file
/// Small numeric helpers shared by the rooms: π and the degree, the gravitational acceleration of every
/// default, the planar cross product, and the row-major matrix type of frame batches.

#include <Eigen/Core>

namespace manikin {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;  ///< one degree, rad
/// The gravitational acceleration of every default, m/s² (acting along −y): the thesis's 9.81, with which its
/// weights were converted to masses (standard gravity is 9.80665). Python: manikin.GRAVITY.
constexpr double default_gravity = 9.81;

/// z-component of a × b for planar vectors (e.g. the moment r × F, N·m, of a force F at lever r).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Row-major dynamic matrix: T frames × K columns, laid out as NumPy lays out a C-contiguous (T, K) array.
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace manikin
