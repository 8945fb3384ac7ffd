#include "manikin/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace manikin::kinematics {

void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta) {
  model.check_segment_vector(theta, "theta");
  const auto& L = model.lengths();
  const auto& c = model.com_fractions();
  const auto& m = model.masses();
  data.com_total.setZero();
  for (Index i = 0; i < model.size(); ++i) {
    const double ct = std::cos(theta[i]), st = std::sin(theta[i]);
    data.axis.col(i) << ct, st;
    data.normal.col(i) << -st, ct;
    const int p = model.parent(i);
    if (p < 0)
      data.proximal.col(i) = model.base();
    else
      data.proximal.col(i) = data.proximal.col(p) + model.attach(i) * L[p] * data.axis.col(p);
    data.distal.col(i) = data.proximal.col(i) + L[i] * data.axis.col(i);
    data.com.col(i) = data.proximal.col(i) + c[i] * L[i] * data.axis.col(i);
    data.com_total += m[i] * data.com.col(i);
  }
  data.com_total /= model.total_mass();
}

void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta,
                        const Eigen::Ref<const Eigen::VectorXd>& omega, const BaseMotion& base) {
  forward_kinematics(model, data, theta);
  model.check_segment_vector(omega, "omega");
  const auto& L = model.lengths();
  const auto& c = model.com_fractions();
  const auto& m = model.masses();
  data.com_total_velocity.setZero();
  for (Index i = 0; i < model.size(); ++i) {
    const int p = model.parent(i);
    if (p < 0)
      data.proximal_velocity.col(i) = base.velocity;
    else
      data.proximal_velocity.col(i) =
          data.proximal_velocity.col(p) + model.attach(i) * L[p] * omega[p] * data.normal.col(p);
    const Eigen::Vector2d tangential = L[i] * omega[i] * data.normal.col(i);
    data.distal_velocity.col(i) = data.proximal_velocity.col(i) + tangential;
    data.com_velocity.col(i) = data.proximal_velocity.col(i) + c[i] * tangential;
    data.com_total_velocity += m[i] * data.com_velocity.col(i);
  }
  data.com_total_velocity /= model.total_mass();
}

void forward_kinematics(const PlanarTree& model, PlanarTreeData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& theta,
                        const Eigen::Ref<const Eigen::VectorXd>& omega,
                        const Eigen::Ref<const Eigen::VectorXd>& alpha, const BaseMotion& base) {
  if (omega.isZero(0.0) && alpha.isZero(0.0) && base.velocity.isZero(0.0) && base.acceleration.isZero(0.0)) {
    // A static posture (statics, the posture solver's inner loop): every velocity and acceleration is
    // exactly zero, so the two recursions below would only add zeros. The inputs are checked in the
    // same order as on the moving path (theta, omega, alpha).
    forward_kinematics(model, data, theta);
    model.check_segment_vector(omega, "omega");
    model.check_segment_vector(alpha, "alpha");
    for (Eigen::Matrix2Xd* m :
         {&data.proximal_velocity, &data.distal_velocity, &data.com_velocity, &data.proximal_acceleration,
          &data.distal_acceleration, &data.com_acceleration})
      m->setZero();
    data.com_total_velocity.setZero();
    data.com_total_acceleration.setZero();
    return;
  }
  forward_kinematics(model, data, theta, omega, base);
  model.check_segment_vector(alpha, "alpha");
  const auto& L = model.lengths();
  const auto& c = model.com_fractions();
  const auto& m = model.masses();
  data.com_total_acceleration.setZero();
  for (Index i = 0; i < model.size(); ++i) {
    const int p = model.parent(i);
    if (p < 0) {
      data.proximal_acceleration.col(i) = base.acceleration;
    } else {
      data.proximal_acceleration.col(i) =
          data.proximal_acceleration.col(p) +
          model.attach(i) * L[p] * (alpha[p] * data.normal.col(p) - omega[p] * omega[p] * data.axis.col(p));
    }
    const Eigen::Vector2d relative =
        L[i] * (alpha[i] * data.normal.col(i) - omega[i] * omega[i] * data.axis.col(i));
    data.distal_acceleration.col(i) = data.proximal_acceleration.col(i) + relative;
    data.com_acceleration.col(i) = data.proximal_acceleration.col(i) + c[i] * relative;
    data.com_total_acceleration += m[i] * data.com_acceleration.col(i);
  }
  data.com_total_acceleration /= model.total_mass();
}

}  // namespace manikin::kinematics
