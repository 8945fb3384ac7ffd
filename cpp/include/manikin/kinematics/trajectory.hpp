#pragma once
/// @file
/// Forward kinematics over T frames at once (the layout the Python layer shares with numpy without copies).
/// Inputs are T × N row-major matrices (frame, segment). Outputs are row-major T × 2K matrices whose row
/// is [x_0, y_0, x_1, y_1, ...] for K points, which numpy views as (T, K, 2).

#include <Eigen/Core>

#include "manikin/core/math.hpp"
#include "manikin/kinematics/planar_tree.hpp"

namespace manikin::kinematics {

using manikin::RowMatrixXd;

/// Kinematics of T frames; the velocity and acceleration members are empty unless computed.
struct TrajectoryKinematics {
  RowMatrixXd proximal, distal, com;                                                 ///< T × 2N, m
  RowMatrixXd com_total;                                                             ///< T × 2, m
  RowMatrixXd proximal_velocity, distal_velocity, com_velocity, com_total_velocity;  ///< m/s
  RowMatrixXd proximal_acceleration, distal_acceleration, com_acceleration, com_total_acceleration;  ///< m/s²
};

/// Positions for each frame of theta (T × N, rad).
TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta);
/// Positions and velocities; omega (T × N, rad/s); base_velocity T × 2 (m/s) or empty for a fixed base.
TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& base_velocity);
/// Positions, velocities and accelerations; alpha (T × N, rad/s²); base_acceleration T × 2 (m/s²) or empty.
TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& alpha,
                                           const Eigen::Ref<const RowMatrixXd>& base_velocity,
                                           const Eigen::Ref<const RowMatrixXd>& base_acceleration);

/// Jacobians of a point of `segment` (see point_jacobian) for each frame: T × 2N, row = [J row 0, J row 1].
RowMatrixXd trajectory_point_jacobian(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta,
                                      Index segment, double fraction);
/// Jacobians of the whole-tree COM for each frame: T × 2N.
RowMatrixXd trajectory_com_jacobian(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta);

}  // namespace manikin::kinematics
