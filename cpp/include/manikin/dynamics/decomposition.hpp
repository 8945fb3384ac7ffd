#pragma once
/// @file
/// Park's (1991, after Plagenhoef) relative-motion method: the joint force of each segment split into named
/// terms, a view of the same Newton–Euler pass (inverse_dynamics computes the totals; the terms are kept
/// apart here and sum to them).
///
/// With relative angular velocities and accelerations ω̃_k = ω_k − ω_parent(k), α̃_k = α_k − α_parent(k)
/// (the parent of a root is the still ground), and R_kj = C_j − P_k the vector from segment k's proximal
/// joint to segment j's COM, the COM acceleration of segment j is exactly
///   a_Cj = a_base + Σ_k [α̃_k R_kj^⊥ − ω̃_k² R_kj] − 2 Σ_k ω_parent(k) ω̃_k R_kj     (k on j's path)
/// and its joint force F_j = m_j a_Cj − m_j g − Σ f_ext + Σ_children F_c is split as
///   gravity          −m_j g
///   own_tangential    m_j α̃_j R_jj^⊥            own_normal      −m_j ω̃_j² R_jj
///   other_tangential  m_j Σ_{k≠j} α̃_k R_kj^⊥     other_normal    −m_j Σ_{k≠j} ω̃_k² R_kj
///   coriolis         −2 m_j Σ_k ω_parent(k) ω̃_k R_kj   (2 m ω × v_rel)
///   base              m_j a_base                  external        −Σ f_ext on j
///   distal            Σ_children F_c              (the forces of the segments beyond j)

#include <array>

#include "manikin/dynamics/newton_euler.hpp"

namespace manikin::dynamics {

/// The named terms, in this order.
enum class ForceTerm {
  gravity,
  own_tangential,
  own_normal,
  other_tangential,
  other_normal,
  coriolis,
  base,
  external,
  distal
};
inline constexpr std::size_t force_term_count = 9;
/// Names of the terms ("gravity", "own_tangential", ...), in ForceTerm order.
const std::array<const char*, force_term_count>& force_term_names();

/// Terms of the joint forces of one frame: each 2 × N (N), summing to data.force.
struct ForceTerms {
  explicit ForceTerms(const PlanarTree& model);
  std::array<Eigen::Matrix2Xd, force_term_count> term;
};

/// Runs inverse_dynamics (filling data) and splits its forces into terms. Allocates nothing.
void relative_motion(const PlanarTree& model, InverseDynamicsData& data, ForceTerms& terms,
                     const Eigen::Ref<const Eigen::VectorXd>& theta,
                     const Eigen::Ref<const Eigen::VectorXd>& omega,
                     const Eigen::Ref<const Eigen::VectorXd>& alpha, double gravity = default_gravity,
                     const kinematics::BaseMotion& base = {}, const std::vector<ExternalLoad>& loads = {});

/// Over T frames: the totals as trajectory_inverse_dynamics, and each term as a T × 2N matrix.
struct TrajectoryForceTerms {
  TrajectoryDynamics totals;
  std::array<RowMatrixXd, force_term_count> term;
};
TrajectoryForceTerms trajectory_relative_motion(const PlanarTree& model,
                                                const Eigen::Ref<const RowMatrixXd>& theta,
                                                const Eigen::Ref<const RowMatrixXd>& omega,
                                                const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                                const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                                const Eigen::Ref<const RowMatrixXd>& base_position,
                                                const std::vector<TrajectoryLoad>& loads);

}  // namespace manikin::dynamics
