#pragma once
/// @file
/// Analytic derivatives of the statics of a planar tree with respect to the absolute segment angles.
///
/// In statics the moment on segment j at its proximal joint is M_j = −Σ (q − P_j) × f_q − Σ τ over the
/// loads f_q (weights and external forces, fixed in the world frame, applied at points q that move with
/// their segment) and pure moments τ on j's subtree. Turning segment i (absolute angle) moves every point
/// carried by i about i's proximal joint P_i, so
///   ∂M_j/∂θ_i = D_i  for i in the subtree of j (i = j included), 0 otherwise, with
///   D_i = (C_i − P_i)·m_i g + Σ_{loads on i} (r − P_i)·f − Σ_{children c} (P_c − P_i)·F_c,
/// where g = (0, −gravity), F_c the force the parent exerts on child c (data.force), and · the dot product.
/// The joint forces do not depend on the angles (loads fixed in the world frame).

#include <Eigen/Core>
#include <vector>

#include "manikin/dynamics/newton_euler.hpp"

namespace manikin::dynamics {

/// ∂moment/∂θ (N·m/rad, N × N, row j = joint of segment j, column i = angle θ_i) at the posture of the
/// last statics pass in `data` (inverse_dynamics with zero velocities and accelerations and the same
/// gravity and loads). Allocates nothing.
void statics_moment_derivatives(const PlanarTree& model, const InverseDynamicsData& data, double gravity,
                                const std::vector<ExternalLoad>& loads,
                                Eigen::Ref<Eigen::MatrixXd> dmoment_dtheta);

}  // namespace manikin::dynamics
