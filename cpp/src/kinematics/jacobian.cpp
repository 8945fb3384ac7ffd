#include "manikin/kinematics/jacobian.hpp"

#include <cmath>
#include <string>

#include "manikin/core/check.hpp"

namespace manikin::kinematics {
namespace {

void check_jacobian_shape(const PlanarTree& model, const Eigen::Ref<Eigen::Matrix2Xd>& jacobian) {
  if (jacobian.cols() != model.size())
    throw InvalidArgument("jacobian has " + std::to_string(jacobian.cols()) + " columns; the tree has " +
                          std::to_string(model.size()) + " segments");
}

}  // namespace

void point_jacobian(const PlanarTree& model, const Eigen::Ref<const Eigen::VectorXd>& theta, Index segment,
                    double fraction, Eigen::Ref<Eigen::Matrix2Xd> jacobian) {
  model.check_segment_vector(theta, "theta");
  if (segment < 0 || segment >= model.size())
    throw InvalidArgument("segment index " + std::to_string(segment) + " is out of range [0, " +
                          std::to_string(model.size()) + ")");
  check_finite(fraction, "fraction");
  check_jacobian_shape(model, jacobian);
  jacobian.setZero();
  const auto& path = model.path(segment);
  const auto& L = model.lengths();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Index j = path[k];
    const double along = (k + 1 < path.size()) ? model.attach(path[k + 1]) : fraction;
    const double scale = along * L[j];
    jacobian(0, j) = -scale * std::sin(theta[j]);
    jacobian(1, j) = scale * std::cos(theta[j]);
  }
}

void com_jacobian(const PlanarTree& model, const Eigen::Ref<const Eigen::VectorXd>& theta,
                  Eigen::Ref<Eigen::Matrix2Xd> jacobian) {
  model.check_segment_vector(theta, "theta");
  check_jacobian_shape(model, jacobian);
  jacobian.setZero();
  const auto& L = model.lengths();
  const auto& m = model.masses();
  const auto& c = model.com_fractions();
  // The COM of segment i moves with segment j (on i's path) by along_ij L_j n_j; accumulate per column.
  for (Index i = 0; i < model.size(); ++i) {
    const auto& path = model.path(i);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Index j = path[k];
      const double along = (k + 1 < path.size()) ? model.attach(path[k + 1]) : c[i];
      const double scale = m[i] * along * L[j];
      jacobian(0, j) -= scale * std::sin(theta[j]);
      jacobian(1, j) += scale * std::cos(theta[j]);
    }
  }
  jacobian /= model.total_mass();
}

}  // namespace manikin::kinematics
