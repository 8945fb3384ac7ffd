#pragma once
/// @file
/// Inverse dynamics of a planar tree by one recursive Newton–Euler pass, from the free ends inward.
/// Statics is the special case omega = alpha = 0 (and a still base): there is no separate static solver.
///
/// Conventions (frame of kinematics/planar_tree.hpp): at the proximal joint of segment i, force[i] (N) is
/// the force that the parent (or the base) exerts on segment i, and moment[i] (N·m) the moment it exerts on
/// segment i, counter-clockwise positive. Gravity acts along −y. For segment i with COM C_i and children c:
///   F_i = m_i a_Ci − m_i g − Σ f_ext + Σ_c F_c
///   M_i = I_i α_i − (P_i − C_i) × F_i + Σ_c [M_c + (P_c − C_i) × F_c] − Σ_ext [(r − C_i) × f + τ]
/// where × is the planar cross product a.x b.y − a.y b.x.

#include <Eigen/Core>
#include <vector>

#include "manikin/core/math.hpp"
#include "manikin/kinematics/forward_kinematics.hpp"

namespace manikin::dynamics {

using Eigen::Index;
using kinematics::PlanarTree;

/// A point load on one segment, in the global frame: force (N) applied at point (m), plus a pure moment
/// (N·m, counter-clockwise positive).
struct ExternalLoad {
  Index segment = 0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double moment = 0.0;
};

/// Results of inverse_dynamics for one frame, with the kinematics it computed.
struct InverseDynamicsData {
  explicit InverseDynamicsData(const PlanarTree& model) : kinematics(model) {
    force.setZero(2, model.size());
    moment.setZero(model.size());
  }
  kinematics::PlanarTreeData kinematics;
  Eigen::Matrix2Xd force;  ///< N, on each segment at its proximal joint, from its parent or the base
  Eigen::VectorXd moment;  ///< N·m, on each segment at its proximal joint, counter-clockwise positive
};

/// One Newton–Euler pass. theta, omega, alpha: absolute angles (rad), rad/s, rad/s²; gravity (m/s², ≥ 0)
/// acts along −y; base: the base point's velocity and acceleration. A segment without a radius of gyration
/// is accepted only while its angular acceleration is zero (its I α term vanishes). Allocates nothing.
void inverse_dynamics(const PlanarTree& model, InverseDynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& theta,
                      const Eigen::Ref<const Eigen::VectorXd>& omega,
                      const Eigen::Ref<const Eigen::VectorXd>& alpha, double gravity = default_gravity,
                      const kinematics::BaseMotion& base = {}, const std::vector<ExternalLoad>& loads = {});

/// Statics: inverse_dynamics with zero velocities and accelerations (allocates the two zero vectors).
void statics(const PlanarTree& model, InverseDynamicsData& data,
             const Eigen::Ref<const Eigen::VectorXd>& theta, double gravity = default_gravity,
             const std::vector<ExternalLoad>& loads = {});

using manikin::RowMatrixXd;

/// A load on one segment over T frames: point and force T × 2 (m, N), moment T entries (N·m) or empty.
struct TrajectoryLoad {
  Index segment = 0;
  RowMatrixXd point, force;
  Eigen::VectorXd moment;
};

/// Inverse dynamics of T frames: force T × 2N (row [Fx_0, Fy_0, ...]), moment T × N, com_total T × 2.
struct TrajectoryDynamics {
  RowMatrixXd force, moment, com_total;

  /// Sizes the matrices for `frames` frames of `segments` segments.
  void resize(Index frames, Index segments);
  /// Stores frame t of a pass; `displacement` moves the COM from the model's frame to the global one.
  void store(Index t, const InverseDynamicsData& data, const Eigen::Vector2d& displacement);
  /// Throws InvalidArgument if an overflow left a non-finite force or moment.
  void check_finite() const;
};

/// inverse_dynamics for each frame of theta, omega, alpha (T × N). base_acceleration: T × 2 or empty (a
/// fixed base). base_position: T × 2 positions of the base point (m), or empty for the model's base: a
/// moving base translates the whole body, so the load points (global) are taken relative to it and
/// com_total is reported in the global frame; the joint loads do not depend on the translation itself.
/// Checks every input (InvalidArgument naming it) before computing.
TrajectoryDynamics trajectory_inverse_dynamics(const PlanarTree& model,
                                               const Eigen::Ref<const RowMatrixXd>& theta,
                                               const Eigen::Ref<const RowMatrixXd>& omega,
                                               const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                               const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                               const Eigen::Ref<const RowMatrixXd>& base_position,
                                               const std::vector<TrajectoryLoad>& loads);

namespace detail {
/// Throws InvalidArgument naming the first bad load of T-frame `loads` on a `body` ("tree", "chain") of
/// `segments` segments: its segment index, the shapes of its point, force and moment, non-finite values.
void check_trajectory_loads(const std::vector<TrajectoryLoad>& loads, Index segments, Index frames,
                            const char* body);

/// Checks the inputs of a trajectory function once, then hands out one frame at a time (shared by
/// trajectory_inverse_dynamics and the decomposition). Holds references: lives within the call.
class FrameInputs {
 public:
  FrameInputs(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta,
              const Eigen::Ref<const RowMatrixXd>& omega, const Eigen::Ref<const RowMatrixXd>& alpha,
              const Eigen::Ref<const RowMatrixXd>& base_acceleration,
              const Eigen::Ref<const RowMatrixXd>& base_position, const std::vector<TrajectoryLoad>& loads);
  Index frames() const { return theta_.rows(); }
  /// Fills q, w, a, base, displacement and loads (points relative to the displaced base) with frame t.
  void select(Index t);

  Eigen::VectorXd q, w, a;
  kinematics::BaseMotion base;
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  ///< base position − model.base(), m
  std::vector<ExternalLoad> loads;

 private:
  const Eigen::Ref<const RowMatrixXd>& theta_;
  const Eigen::Ref<const RowMatrixXd>& omega_;
  const Eigen::Ref<const RowMatrixXd>& alpha_;
  const Eigen::Ref<const RowMatrixXd>& base_acceleration_;
  const Eigen::Ref<const RowMatrixXd>& base_position_;
  Eigen::Vector2d model_base_;
  const std::vector<TrajectoryLoad>& trajectory_loads_;
};
}  // namespace detail

}  // namespace manikin::dynamics
