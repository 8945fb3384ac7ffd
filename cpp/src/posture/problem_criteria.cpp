// The posture problem's criteria: each one's value (unweighted) and its gradient in the statics' variables.
#include <algorithm>
#include <cmath>

#include "manikin/core/math.hpp"
#include "problem_detail.hpp"

namespace manikin::posture::detail {

double squared_moments(const PostureProblem& p, const Frame& f, WorkerRowJacobian& g) {
  const auto& w = p.options().criteria.moment_weights;
  double v = 0.0;
  for (int j = 0; j < worker_joint_count; ++j) {
    v += w[j] * f.s.moment[j] * f.s.moment[j];
    g += 2.0 * w[j] * f.s.moment[j] * f.d.moment.row(j);
  }
  return v;
}

double balance(const PostureProblem&, const Frame& f, WorkerRowJacobian& g) {
  const double sum = f.s.heel_moment_r + f.s.ball_moment_r + f.s.heel_moment_l + f.s.ball_moment_l;
  g = 2.0 * sum * f.d.heel_ball.colwise().sum();
  return sum * sum;
}

double total_torque(const PostureProblem& p, const Frame& f, WorkerRowJacobian& g) {
  const auto& cr = p.options().criteria;
  const double delta = cr.torque_smoothing;
  double v = 0.0;
  for (int j = 0; j < worker_joint_count; ++j) {
    const double r = std::sqrt(f.s.moment[j] * f.s.moment[j] + delta * delta);
    v += cr.moment_weights[j] * (r - delta);
    g += cr.moment_weights[j] * (f.s.moment[j] / r) * f.d.moment.row(j);
  }
  return v;
}

double strength(const PostureProblem& p, const Frame& f, WorkerRowJacobian& g) {
  const auto& cr = p.options().criteria;
  const double delta = cr.strength_smoothing, tau = cr.strength_temperature;
  double ratio[worker_joint_count], dratio[worker_joint_count], top = -1e300;
  double sp[worker_joint_count], sn[worker_joint_count];
  // the curves' strengths and their slopes in the curve's angle (N·m, N·m/rad), floored smoothly
  double dsp[worker_joint_count] = {}, dsn[worker_joint_count] = {};
  const ergonomics::JointStrength* curve[worker_joint_count] = {};
  bool used[worker_joint_count];
  for (int j = 0; j < worker_joint_count; ++j) {
    sp[j] = cr.strength_positive[j];
    sn[j] = cr.strength_negative[j];
  }
  const double wh = cr.strength_weight_height, eps = cr.strength_floor;
  for (const auto& c : cr.strength_curves) {
    const int j = c.joint;
    curve[j] = &c;
    const double angle = c.angle_scale * (f.x[c.segment] - (c.reference >= 0 ? f.x[c.reference] : 0.0)) +
                         c.angle_offset + c.heel_raise_scale * p.task().heel_raise;
    for (int side = 0; side < 2; ++side) {
      const ergonomics::StrengthCurve& k = side == 0 ? c.positive : c.negative;
      const double phase = k.c2 * (angle - k.c3);
      const bool active = std::abs(phase) <= pi / 2;
      const double S = active ? k.c1 * wh * std::cos(phase) : 0.0;
      const double dS = active ? -k.c1 * wh * k.c2 * std::sin(phase) : 0.0;
      const double root = std::sqrt(S * S + eps * eps);
      (side == 0 ? sp : sn)[j] = 0.5 * (S + root);
      (side == 0 ? dsp : dsn)[j] = 0.5 * (1.0 + S / root) * dS;
    }
  }
  for (int j = 0; j < worker_joint_count; ++j) {
    const double M = f.s.moment[j], r = std::sqrt(M * M + delta * delta);
    used[j] = sp[j] > 0 || sn[j] > 0;
    ratio[j] = (sp[j] > 0 ? 0.5 * (r + M) / sp[j] : 0.0) + (sn[j] > 0 ? 0.5 * (r - M) / sn[j] : 0.0);
    dratio[j] =
        (sp[j] > 0 ? 0.5 * (M / r + 1.0) / sp[j] : 0.0) + (sn[j] > 0 ? 0.5 * (M / r - 1.0) / sn[j] : 0.0);
    if (used[j]) top = std::max(top, ratio[j]);
  }
  double z = 0.0;
  for (int j = 0; j < worker_joint_count; ++j)
    if (used[j]) z += std::exp((ratio[j] - top) / tau);
  for (int j = 0; j < worker_joint_count; ++j) {
    if (!used[j]) continue;
    const double share = std::exp((ratio[j] - top) / tau) / z;
    g += share * dratio[j] * f.d.moment.row(j);
    if (const auto* c = curve[j]) {  // the strengths move with the joint's angle
      const double M = f.s.moment[j], r = std::sqrt(M * M + delta * delta);
      const double dangle =
          -(0.5 * (r + M) / (sp[j] * sp[j])) * dsp[j] - (0.5 * (r - M) / (sn[j] * sn[j])) * dsn[j];
      g[c->segment] += share * dangle * c->angle_scale;
      if (c->reference >= 0) g[c->reference] -= share * dangle * c->angle_scale;
    }
  }
  return top + tau * std::log(z);
}

}  // namespace manikin::posture::detail
