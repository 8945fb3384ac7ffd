#include "manikin/dynamics/newton_euler.hpp"

#include <string>

#include "manikin/core/check.hpp"

namespace manikin::dynamics {
namespace {

inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

void inverse_dynamics(const PlanarTree& model, InverseDynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& theta,
                      const Eigen::Ref<const Eigen::VectorXd>& omega,
                      const Eigen::Ref<const Eigen::VectorXd>& alpha, double gravity,
                      const kinematics::BaseMotion& base, const std::vector<ExternalLoad>& loads) {
  check_finite(gravity, "gravity");
  if (gravity < 0.0)
    throw InvalidArgument("gravity is " + format_number(gravity) + "; it must be >= 0 (it acts along -y)");
  for (std::size_t k = 0; k < loads.size(); ++k) {  // messages are built only on error: no allocation here
    const auto& l = loads[k];
    if (l.segment < 0 || l.segment >= model.size())
      throw InvalidArgument("loads[" + std::to_string(k) + "].segment is " + std::to_string(l.segment) +
                            "; the tree has segments 0.." + std::to_string(model.size() - 1));
    if (!l.point.allFinite() || !l.force.allFinite() || !std::isfinite(l.moment))
      throw InvalidArgument("loads[" + std::to_string(k) + "] has a non-finite point, force or moment");
  }
  kinematics::forward_kinematics(model, data.kinematics, theta, omega, alpha, base);
  const auto& k = data.kinematics;
  const Eigen::Vector2d g(0.0, -gravity);
  data.force.setZero();
  data.moment.setZero();
  // External loads first: they enter the segment they act on (as − Σ f, − Σ (r − C) × f + τ).
  for (const auto& l : loads) {
    data.force.col(l.segment) -= l.force;
    data.moment[l.segment] -= cross(l.point - k.com.col(l.segment), l.force) + l.moment;
  }
  // Children come after their parents: walk backwards, so every child is finished before its parent.
  for (Index i = model.size() - 1; i >= 0; --i) {
    const auto& s = model.segment(i);
    double inertia_alpha = 0.0;
    if (alpha[i] != 0.0) {
      if (!s.gyration)
        throw InvalidArgument("segment '" + s.name + "' has no radius of gyration, and alpha[" +
                              std::to_string(i) + "] is " + format_number(alpha[i]) +
                              ": inverse dynamics needs its moment of inertia (give a gyration)");
      inertia_alpha = s.inertia() * alpha[i];
    }
    const Eigen::Vector2d C = k.com.col(i);
    data.force.col(i) += s.mass * (k.com_acceleration.col(i) - g);
    data.moment[i] += inertia_alpha - cross(k.proximal.col(i) - C, data.force.col(i));
    const int p = model.parent(i);
    if (p >= 0) {
      // What i receives from p, p receives from i with the opposite sign: add F_i to p's force sum and
      // M_i + (P_i − C_p) × F_i to p's moment sum.
      data.force.col(p) += data.force.col(i);
      data.moment[p] += data.moment[i] + cross(k.proximal.col(i) - k.com.col(p), data.force.col(i));
    }
  }
}

void statics(const PlanarTree& model, InverseDynamicsData& data,
             const Eigen::Ref<const Eigen::VectorXd>& theta, double gravity,
             const std::vector<ExternalLoad>& loads) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.size());
  inverse_dynamics(model, data, theta, zero, zero, gravity, {}, loads);
}

namespace detail {

void check_trajectory_loads(const std::vector<TrajectoryLoad>& loads, Index segments, Index frames,
                            const char* body) {
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const auto& l = loads[k];
    const std::string name = "loads[" + std::to_string(k) + "]";
    if (l.segment < 0 || l.segment >= segments)
      throw InvalidArgument(name + ".segment is " + std::to_string(l.segment) + "; the " + body +
                            " has segments 0.." + std::to_string(segments - 1));
    check_shape(l.point, frames, 2, name + ".point");
    check_all_finite(l.point, name + ".point");
    check_shape(l.force, frames, 2, name + ".force");
    check_all_finite(l.force, name + ".force");
    if (l.moment.size() != 0) {
      if (l.moment.size() != frames)
        throw InvalidArgument(name + ".moment has " + std::to_string(l.moment.size()) + " entries for " +
                              std::to_string(frames) + " frames");
      check_all_finite(l.moment, name + ".moment");
    }
  }
}

FrameInputs::FrameInputs(const PlanarTree& model, const Eigen::Ref<const RowMatrixXd>& theta,
                         const Eigen::Ref<const RowMatrixXd>& omega,
                         const Eigen::Ref<const RowMatrixXd>& alpha,
                         const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                         const Eigen::Ref<const RowMatrixXd>& base_position,
                         const std::vector<TrajectoryLoad>& loads)
    : q(model.size()),
      w(model.size()),
      a(model.size()),
      loads(loads.size()),
      theta_(theta),
      omega_(omega),
      alpha_(alpha),
      base_acceleration_(base_acceleration),
      base_position_(base_position),
      model_base_(model.base()),
      trajectory_loads_(loads) {
  const Index frames = theta.rows(), n = model.size();
  for (const auto& [m, name] :
       {std::pair{&theta, "theta"}, std::pair{&omega, "omega"}, std::pair{&alpha, "alpha"}}) {
    check_shape(*m, frames, n, name);
    check_all_finite(*m, name);
  }
  if (base_acceleration.size() != 0) {
    check_shape(base_acceleration, frames, 2, "base_acceleration");
    check_all_finite(base_acceleration, "base_acceleration");
  }
  if (base_position.size() != 0) {
    check_shape(base_position, frames, 2, "base_position");
    check_all_finite(base_position, "base_position");
  }
  check_trajectory_loads(loads, n, frames, "tree");
  for (std::size_t k = 0; k < loads.size(); ++k) this->loads[k].segment = loads[k].segment;
}

void FrameInputs::select(Index t) {
  q = theta_.row(t).transpose();
  w = omega_.row(t).transpose();
  a = alpha_.row(t).transpose();
  if (base_acceleration_.size() != 0) base.acceleration = base_acceleration_.row(t).transpose();
  if (base_position_.size() != 0) displacement = base_position_.row(t).transpose() - model_base_;
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const auto& l = trajectory_loads_[k];
    loads[k].point = l.point.row(t).transpose() - displacement;
    loads[k].force = l.force.row(t).transpose();
    loads[k].moment = l.moment.size() != 0 ? l.moment[t] : 0.0;
  }
}

}  // namespace detail

void TrajectoryDynamics::resize(Index frames, Index segments) {
  force.resize(frames, 2 * segments);
  moment.resize(frames, segments);
  com_total.resize(frames, 2);
}

void TrajectoryDynamics::store(Index t, const InverseDynamicsData& data,
                               const Eigen::Vector2d& displacement) {
  force.row(t) = Eigen::Map<const Eigen::RowVectorXd>(data.force.data(), data.force.size());
  moment.row(t) = data.moment.transpose();
  com_total.row(t) = (data.kinematics.com_total + displacement).transpose();
}

void TrajectoryDynamics::check_finite() const {
  check_result_finite(force, "joint forces");
  check_result_finite(moment, "joint moments");
}

TrajectoryDynamics trajectory_inverse_dynamics(const PlanarTree& model,
                                               const Eigen::Ref<const RowMatrixXd>& theta,
                                               const Eigen::Ref<const RowMatrixXd>& omega,
                                               const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                               const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                               const Eigen::Ref<const RowMatrixXd>& base_position,
                                               const std::vector<TrajectoryLoad>& loads) {
  detail::FrameInputs in(model, theta, omega, alpha, base_acceleration, base_position, loads);
  TrajectoryDynamics out;
  out.resize(in.frames(), model.size());
  InverseDynamicsData data(model);
  for (Index t = 0; t < in.frames(); ++t) {
    in.select(t);
    inverse_dynamics(model, data, in.q, in.w, in.a, gravity, in.base, in.loads);
    out.store(t, data, in.displacement);
  }
  out.check_finite();
  return out;
}

}  // namespace manikin::dynamics
