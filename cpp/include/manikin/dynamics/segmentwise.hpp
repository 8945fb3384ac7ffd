#pragma once
/// @file
/// Segment-wise inverse dynamics of a planar chain from marker data, as gait laboratories compute it
/// (Winter 2009, *Biomechanics and Motor Control of Human Movement*, ch. 5; Vaughan, Davis & O'Connor
/// 1992, *Dynamics of Human Gait*): every segment is measured on its own. Its centre of mass lies on the
/// line between the joint positions its markers give, its angle is that line's, and their accelerations are
/// the caller's derivatives of those (no rigid chain: a segment's marker length may change from frame to
/// frame). Newton–Euler then runs from the distal end, each joint's force and moment applied at the joint
/// position the markers give.
///
/// Frame and signs as dynamics::inverse_dynamics: x, y global, m; y up, gravity along −y; joint i is
/// segment i's proximal joint and its loads are those on segment i from segment i − 1 (or the base),
/// counter-clockwise positive.

#include <vector>

#include "manikin/dynamics/newton_euler.hpp"

namespace manikin::dynamics {

/// Joint loads of a chain of N segments over T frames from its markers.
///   joints            T × 2(N + 1): joint positions, proximal first ([x_0, y_0, x_1, y_1, ...]), m;
///                     segment i runs from joint i to joint i + 1.
///   com_acceleration  T × 2N: each segment's centre-of-mass acceleration ([ax_0, ay_0, ...]), m/s².
///   alpha             T × N: each segment's angular acceleration, rad/s².
///   mass (kg), com_fraction (of the joint-to-joint line from the proximal joint), inertia (about the
///   centre of mass, kg·m²): N entries each; loads as trajectory_inverse_dynamics (points global).
/// Returns force T × 2N, moment T × N and the chain's centre of mass T × 2 (from the markers). Throws
/// InvalidArgument naming a bad size or value.
TrajectoryDynamics segmentwise_inverse_dynamics(const Eigen::Ref<const RowMatrixXd>& joints,
                                                const Eigen::Ref<const RowMatrixXd>& com_acceleration,
                                                const Eigen::Ref<const RowMatrixXd>& alpha,
                                                const Eigen::Ref<const Eigen::VectorXd>& mass,
                                                const Eigen::Ref<const Eigen::VectorXd>& com_fraction,
                                                const Eigen::Ref<const Eigen::VectorXd>& inertia,
                                                double gravity, const std::vector<TrajectoryLoad>& loads);

}  // namespace manikin::dynamics
