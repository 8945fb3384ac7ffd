#include "manikin/dynamics/statics_derivatives.hpp"

#include <string>

#include "manikin/core/check.hpp"

namespace manikin::dynamics {

void statics_moment_derivatives(const PlanarTree& model, const InverseDynamicsData& data, double gravity,
                                const std::vector<ExternalLoad>& loads,
                                Eigen::Ref<Eigen::MatrixXd> dmoment_dtheta) {
  const Index n = model.size();
  if (dmoment_dtheta.rows() != n || dmoment_dtheta.cols() != n)
    throw InvalidArgument("dmoment_dtheta is " + std::to_string(dmoment_dtheta.rows()) + " x " +
                          std::to_string(dmoment_dtheta.cols()) + "; expected " + std::to_string(n) + " x " +
                          std::to_string(n));
  const auto& k = data.kinematics;
  dmoment_dtheta.setZero();
  for (Index i = 0; i < n; ++i) {
    const Eigen::Vector2d P = k.proximal.col(i);
    // D_i: weight of i, loads on i, and the children's subtrees (their load is −F_c at P_c).
    double D = -(k.com(1, i) - P.y()) * model.masses()[i] * gravity;
    for (const auto& l : loads)
      if (l.segment == i) D += (l.point - P).dot(l.force);
    for (Index c = i + 1; c < n; ++c)
      if (model.parent(c) == i) D -= (k.proximal.col(c) - P).dot(data.force.col(c));
    // i moves the moments of every joint on its path (its ancestors and itself).
    for (const Index j : model.path(i)) dmoment_dtheta(j, i) = D;
  }
}

}  // namespace manikin::dynamics
