#pragma once
/// @file
/// From joint (marker) positions of a chain to its segment angles and lengths.

#include <Eigen/Core>

#include "manikin/kinematics/trajectory.hpp"

namespace manikin::kinematics {

/// Angles and lengths of the N segments of a chain whose N + 1 joints are given per frame.
struct ChainFromJoints {
  RowMatrixXd theta;   ///< T × N absolute angles, rad, counter-clockwise from +x, unwrapped over time
  RowMatrixXd length;  ///< T × N distances between consecutive joints, m
};

/// joints: T × 2(N+1) rows [x_0, y_0, x_1, y_1, ...] (m), joint 0 proximal. Angles are unwrapped frame to
/// frame (no jump larger than π), so that they can be differentiated. Throws InvalidArgument for fewer than
/// two joints, non-finite values or coincident consecutive joints.
ChainFromJoints chain_from_joints(const Eigen::Ref<const RowMatrixXd>& joints);

}  // namespace manikin::kinematics
