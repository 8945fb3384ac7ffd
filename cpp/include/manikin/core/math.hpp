#pragma once
/// @file
/// Small numeric helpers shared by the rooms: π and the degree, the planar cross product, and the row-major
/// matrix type of frame batches.

#include <Eigen/Core>

namespace manikin {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;  ///< one degree, rad

/// z-component of a × b for planar vectors (e.g. the moment r × F, N·m, of a force F at lever r).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Row-major dynamic matrix: T frames × K columns, laid out as NumPy lays out a C-contiguous (T, K) array.
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace manikin
