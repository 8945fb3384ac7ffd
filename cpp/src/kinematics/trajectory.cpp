#include "manikin/kinematics/trajectory.hpp"

#include "manikin/core/check.hpp"
#include "manikin/kinematics/forward_kinematics.hpp"
#include "manikin/kinematics/jacobian.hpp"

namespace manikin::kinematics {
namespace {

enum class Level { position, velocity, acceleration };

void check_frames(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& m, Index frames,
                  const char* name) {
  check_shape(m, frames, model.size(), name);
  check_all_finite(m, name);
}

void check_base(const Eigen::Ref<const RowMatrixXd>& m, Index frames, const char* name) {
  if (m.size() == 0) return;
  check_shape(m, frames, 2, name);
  check_all_finite(m, name);
}

/// Copies a 2 × K matrix into row t of a T × 2K row-major matrix as [x_0, y_0, x_1, y_1, ...].
template <typename Matrix>
void put_row(RowMatrixXd& out, Index t, const Matrix& m) {
  out.row(t) = Eigen::Map<const Eigen::RowVectorXd>(m.data(), m.size());
}

TrajectoryKinematics compute(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta,
                             const Eigen::Ref<const RowMatrixXd>* omega,
                             const Eigen::Ref<const RowMatrixXd>* alpha,
                             const Eigen::Ref<const RowMatrixXd>* base_velocity,
                             const Eigen::Ref<const RowMatrixXd>* base_acceleration, Level level) {
  const Index frames = theta.rows(), n = model.size();
  check_frames(model, theta, frames, "theta");
  if (level != Level::position) {
    check_frames(model, *omega, frames, "omega");
    check_base(*base_velocity, frames, "base_velocity");
  }
  if (level == Level::acceleration) {
    check_frames(model, *alpha, frames, "alpha");
    check_base(*base_acceleration, frames, "base_acceleration");
  }
  TrajectoryKinematics out;
  out.proximal.resize(frames, 2 * n);
  out.distal.resize(frames, 2 * n);
  out.com.resize(frames, 2 * n);
  out.com_total.resize(frames, 2);
  if (level != Level::position) {
    for (RowMatrixXd* m : {&out.proximal_velocity, &out.distal_velocity, &out.com_velocity})
      m->resize(frames, 2 * n);
    out.com_total_velocity.resize(frames, 2);
  }
  if (level == Level::acceleration) {
    for (RowMatrixXd* m : {&out.proximal_acceleration, &out.distal_acceleration, &out.com_acceleration})
      m->resize(frames, 2 * n);
    out.com_total_acceleration.resize(frames, 2);
  }
  PlanarTreeData data(model);
  Eigen::VectorXd q(n), v(n), a(n);
  BaseMotion base;
  for (Index t = 0; t < frames; ++t) {
    q = theta.row(t).transpose();
    if (level != Level::position && base_velocity->size() != 0)
      base.velocity = base_velocity->row(t).transpose();
    if (level == Level::acceleration && base_acceleration->size() != 0)
      base.acceleration = base_acceleration->row(t).transpose();
    switch (level) {
      case Level::position:
        forward_kinematics(model, data, q);
        break;
      case Level::velocity:
        v = omega->row(t).transpose();
        forward_kinematics(model, data, q, v, base);
        break;
      case Level::acceleration:
        v = omega->row(t).transpose();
        a = alpha->row(t).transpose();
        forward_kinematics(model, data, q, v, a, base);
        break;
    }
    put_row(out.proximal, t, data.proximal);
    put_row(out.distal, t, data.distal);
    put_row(out.com, t, data.com);
    put_row(out.com_total, t, data.com_total);
    if (level != Level::position) {
      put_row(out.proximal_velocity, t, data.proximal_velocity);
      put_row(out.distal_velocity, t, data.distal_velocity);
      put_row(out.com_velocity, t, data.com_velocity);
      put_row(out.com_total_velocity, t, data.com_total_velocity);
    }
    if (level == Level::acceleration) {
      put_row(out.proximal_acceleration, t, data.proximal_acceleration);
      put_row(out.distal_acceleration, t, data.distal_acceleration);
      put_row(out.com_acceleration, t, data.com_acceleration);
      put_row(out.com_total_acceleration, t, data.com_total_acceleration);
    }
  }
  check_result_finite(out.distal, "joint positions");
  check_result_finite(out.com_total, "centre of mass");
  if (level != Level::position) check_result_finite(out.com_total_velocity, "velocities");
  if (level == Level::acceleration) check_result_finite(out.com_total_acceleration, "accelerations");
  return out;
}

template <typename Fill>
RowMatrixXd jacobians(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta, Fill fill) {
  const Index frames = theta.rows(), n = model.size();
  check_frames(model, theta, frames, "theta");
  RowMatrixXd out(frames, 2 * n);
  Eigen::Matrix2Xd j(2, n);
  Eigen::VectorXd q(n);
  for (Index t = 0; t < frames; ++t) {
    q = theta.row(t).transpose();
    fill(q, j);
    out.row(t).head(n) = j.row(0);
    out.row(t).tail(n) = j.row(1);
  }
  check_result_finite(out, "Jacobian");
  return out;
}

}  // namespace

TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta) {
  return compute(model, theta, nullptr, nullptr, nullptr, nullptr, Level::position);
}

TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& base_velocity) {
  return compute(model, theta, &omega, nullptr, &base_velocity, nullptr, Level::velocity);
}

TrajectoryKinematics trajectory_kinematics(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& alpha,
                                           const Eigen::Ref<const RowMatrixXd>& base_velocity,
                                           const Eigen::Ref<const RowMatrixXd>& base_acceleration) {
  return compute(model, theta, &omega, &alpha, &base_velocity, &base_acceleration, Level::acceleration);
}

RowMatrixXd trajectory_point_jacobian(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta,
                                      Index segment, double fraction) {
  return jacobians(model, theta, [&](const Eigen::VectorXd& q, Eigen::Matrix2Xd& j) {
    point_jacobian(model, q, segment, fraction, j);
  });
}

RowMatrixXd trajectory_com_jacobian(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta) {
  return jacobians(model, theta,
                   [&](const Eigen::VectorXd& q, Eigen::Matrix2Xd& j) { com_jacobian(model, q, j); });
}

}  // namespace manikin::kinematics
