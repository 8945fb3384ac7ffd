#pragma once
/// @file
/// Forward kinematics of a planar tree: positions, velocities and accelerations of every joint and COM.
/// theta (rad), omega (rad/s) and alpha (rad/s²) are absolute segment angles and their time derivatives;
/// each has model.size() finite entries (checked: InvalidArgument otherwise). Allocates nothing.

#include "manikin/kinematics/planar_tree.hpp"

namespace manikin::kinematics {

/// Fills data.axis, normal, proximal, distal, com and com_total.
void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta);

/// Also fills the velocities: v(p) = v(base) + Σ_j c_j L_j ω_j n_j over the segments on p's path.
void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta,
                        const Eigen::Ref<const Eigen::VectorXd>& omega, const BaseMotion& base = {});

/// Also fills the accelerations: a(p) = a(base) + Σ_j c_j L_j (α_j n_j − ω_j² u_j).
void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta,
                        const Eigen::Ref<const Eigen::VectorXd>& omega,
                        const Eigen::Ref<const Eigen::VectorXd>& alpha, const BaseMotion& base = {});

}  // namespace manikin::kinematics
