#pragma once
/// @file
/// Each segment's contribution to the joint loads (Park 1991, after Plagenhoef): for segment k, the inverse
/// dynamics with k's relative angular velocity and acceleration (ω_k − ω_parent(k), α_k − α_parent(k); the
/// base's for a root) set to zero. Removing k's relative motion removes it from every segment k carries too
/// (their absolute motions are sums of the relative motions along their paths), so those segments' ω and α
/// lose the same amounts. The percent change of each joint load against the full inverse dynamics is the
/// segment's contribution (Python: manikin.dynamics.segment_contribution).
///
/// Frames, units and signs as trajectory_inverse_dynamics (newton_euler.hpp): rad, rad/s, rad/s², N, N·m.

#include <vector>

#include "manikin/dynamics/newton_euler.hpp"

namespace manikin::dynamics {

/// The full inverse dynamics of T frames and, for each segment k, the same with its relative motion removed.
struct SegmentContributions {
  TrajectoryDynamics full;                  ///< trajectory_inverse_dynamics of the inputs
  std::vector<TrajectoryDynamics> without;  ///< N entries: without segment k's relative motion
  /// N entries of T × 3N: the percent change of (Fx, Fy, M) of each joint j (columns 3j, 3j + 1, 3j + 2)
  /// without segment k's relative motion, 100 (without − full) / full; NaN where |full| ≤ threshold.
  std::vector<RowMatrixXd> percent;
  /// T × 3N: |full| ≤ threshold (N, N·m), where no percentage is computed.
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> near_zero;
};

/// The inverse dynamics of the T frames, whole and with each segment's relative motion removed in turn: entry
/// k of `without` is trajectory_inverse_dynamics of (theta, omega − Δω_k, alpha − Δα_k), with Δ the relative
/// motion of segment k on k and the segments it carries. Checks every input as trajectory_inverse_dynamics
/// (InvalidArgument naming it), and `threshold` (finite, ≥ 0).
SegmentContributions segment_contributions(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                           const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                           const Eigen::Ref<const RowMatrixXd>& base_position,
                                           const std::vector<TrajectoryLoad>& loads, double threshold = 1e-6);

}  // namespace manikin::dynamics
