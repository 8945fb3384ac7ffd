#pragma once
/// @file
/// Jacobians of points of a planar tree with respect to the absolute segment angles: J = ∂p/∂θ, 2 × N,
/// in m/rad. Column j is c_j L_j (−sin θ_j, cos θ_j) for the segments j on the point's path (c_j the
/// fraction of segment j between its proximal joint and the path's next joint, or the point), else 0.
/// Allocates nothing.

#include "manikin/kinematics/planar_tree.hpp"

namespace manikin::kinematics {

/// Jacobian of the point at `fraction` of the length of `segment` from its proximal joint (any finite
/// value: 0 is the proximal joint, 1 the distal joint, com the COM; values outside [0, 1] lie on the
/// segment's line).
void point_jacobian(const PlanarTree& model, const Eigen::Ref<const Eigen::VectorXd>& theta, Index segment,
                    double fraction, Eigen::Ref<Eigen::Matrix2Xd> jacobian);

/// Jacobian of the whole-tree COM: Σ_i m_i J_com,i / M.
void com_jacobian(const PlanarTree& model, const Eigen::Ref<const Eigen::VectorXd>& theta,
                  Eigen::Ref<Eigen::Matrix2Xd> jacobian);

}  // namespace manikin::kinematics
