#include "manikin/dynamics/segmentwise.hpp"

#include <string>

#include "manikin/core/check.hpp"
#include "manikin/core/math.hpp"

namespace manikin::dynamics {

TrajectoryDynamics segmentwise_inverse_dynamics(const Eigen::Ref<const RowMatrixXd>& joints,
                                                const Eigen::Ref<const RowMatrixXd>& com_acceleration,
                                                const Eigen::Ref<const RowMatrixXd>& alpha,
                                                const Eigen::Ref<const Eigen::VectorXd>& mass,
                                                const Eigen::Ref<const Eigen::VectorXd>& com_fraction,
                                                const Eigen::Ref<const Eigen::VectorXd>& inertia,
                                                double gravity, const std::vector<TrajectoryLoad>& loads) {
  const Index n = mass.size(), frames = joints.rows();
  if (n < 1) throw InvalidArgument("mass is empty; the chain needs at least one segment");
  check_shape(joints, -1, 2 * (n + 1), "joints");
  check_shape(com_acceleration, frames, 2 * n, "com_acceleration");
  check_shape(alpha, frames, n, "alpha");
  check_shape(com_fraction, n, 1, "com_fraction");
  check_shape(inertia, n, 1, "inertia");
  check_all_finite(joints, "joints");
  check_all_finite(com_acceleration, "com_acceleration");
  check_all_finite(alpha, "alpha");
  check_all_finite(mass, "mass");
  check_all_finite(com_fraction, "com_fraction");
  check_all_finite(inertia, "inertia");
  for (Index i = 0; i < n; ++i) {
    if (!(mass[i] > 0))
      throw InvalidArgument("mass[" + std::to_string(i) + "] is " + format_number(mass[i]) +
                            " kg; it must be > 0");
    if (inertia[i] < 0)
      throw InvalidArgument("inertia[" + std::to_string(i) + "] is " + format_number(inertia[i]) +
                            " kg·m²; it must be >= 0");
  }
  check_finite(gravity, "gravity");
  if (gravity < 0.0)
    throw InvalidArgument("gravity is " + format_number(gravity) + "; it must be >= 0 (it acts along -y)");
  detail::check_trajectory_loads(loads, n, frames, "chain");

  TrajectoryDynamics out;
  out.resize(frames, n);
  const Eigen::Vector2d up(0.0, 1.0);
  const double total_mass = mass.sum();
  for (Index t = 0; t < frames; ++t) {
    auto joint = [&](Index j) { return Eigen::Vector2d(joints(t, 2 * j), joints(t, 2 * j + 1)); };
    Eigen::Vector2d distal_force = Eigen::Vector2d::Zero(), com_sum = Eigen::Vector2d::Zero();
    double distal_moment = 0.0;
    for (Index i = n - 1; i >= 0; --i) {
      const Eigen::Vector2d p = joint(i), d = joint(i + 1), c = p + com_fraction[i] * (d - p);
      const Eigen::Vector2d a(com_acceleration(t, 2 * i), com_acceleration(t, 2 * i + 1));
      // Newton: F_i − F_{i+1} − m g ŷ + Σ f = m a; Euler about the COM:
      // M_i − M_{i+1} + (p − c) × F_i − (d − c) × F_{i+1} + Σ [(r − c) × f + τ] = I α.
      Eigen::Vector2d f = mass[i] * (a + gravity * up) + distal_force;
      double m = inertia[i] * alpha(t, i) + distal_moment + cross2(d - c, distal_force);
      for (const auto& l : loads)
        if (l.segment == i) {
          const Eigen::Vector2d lf = l.force.row(t).transpose(), lp = l.point.row(t).transpose();
          f -= lf;
          m -= cross2(lp - c, lf) + (l.moment.size() ? l.moment[t] : 0.0);
        }
      m -= cross2(p - c, f);
      out.force(t, 2 * i) = f.x();
      out.force(t, 2 * i + 1) = f.y();
      out.moment(t, i) = m;
      distal_force = f;
      distal_moment = m;
      com_sum += mass[i] * c;
    }
    out.com_total.row(t) = (com_sum / total_mass).transpose();
  }
  out.check_finite();
  return out;
}

}  // namespace manikin::dynamics
