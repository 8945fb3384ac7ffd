#include "manikin/posture/posture_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "manikin/core/check.hpp"
#include "manikin/core/math.hpp"

namespace manikin::posture {
namespace {

void check_vector(const Eigen::Vector2d& v, const char* name) {
  // The message is built only on error: a problem is built for every task of a batch.
  if (!std::isfinite(v.x())) check_finite(v.x(), std::string(name) + "[0]");
  if (!std::isfinite(v.y())) check_finite(v.y(), std::string(name) + "[1]");
}

}  // namespace

std::vector<JointRange> thesis_joint_ranges() {
  return {
      {"ankle_r", shank_r, -1, pi, 29 * deg, 153 * deg},
      {"ankle_l", shank_l, -1, pi, 29 * deg, 153 * deg},
      {"knee_r", thigh_r, shank_r, 0.0, 0.0, 174 * deg},
      {"knee_l", thigh_l, shank_l, 0.0, 0.0, 174 * deg},
      {"hip_r", torso, thigh_r, -pi, -180 * deg, 50 * deg},
      {"hip_l", torso, thigh_l, -pi, -180 * deg, 50 * deg},
      {"shoulder_r", upper_arm_r, torso, 0.0, -240 * deg, 10 * deg},
      {"shoulder_l", upper_arm_l, torso, 0.0, -240 * deg, 10 * deg},
      {"elbow_r", forearm_r, upper_arm_r, 0.0, 0.0, 180 * deg},
      {"elbow_l", forearm_l, upper_arm_l, 0.0, 0.0, 180 * deg},
      {"neck", neck_head, torso, 0.0, -70 * deg, 30 * deg},
  };
}

void thesis_segment_bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) {
  if (lower.size() != worker_segment_count || upper.size() != worker_segment_count)
    throw InvalidArgument("thesis_segment_bounds needs two vectors of 10 entries");
  // Thesis angle Q → engine angle: shanks and thighs Q − π (they point the other way), the rest Q.
  lower << (29 - 180) * deg, (29 - 180) * deg, (29 - 180) * deg, (29 - 180) * deg, 10 * deg, -120 * deg,
      -120 * deg, -90 * deg, -90 * deg, 20 * deg;
  upper << (153 - 180) * deg, (153 - 180) * deg, (270 - 180) * deg, (270 - 180) * deg, 135 * deg, 100 * deg,
      100 * deg, 90 * deg, 90 * deg, 120 * deg;
}

Eigen::VectorXd thesis_initial_posture() {
  Eigen::VectorXd q(worker_segment_count);
  q << (75 - 180) * deg, (75 - 180) * deg, (170 - 180) * deg, (170 - 180) * deg, 45 * deg, -90 * deg,
      -90 * deg, -25 * deg, -25 * deg, 45 * deg;
  return q;
}

/// The quantities every block may read at one point: the variables, the statics and their derivatives,
/// and the point Jacobians (∂/∂θ) of the hands and the left ankle.
struct PostureProblem::Frame {
  const Eigen::VectorXd& x;
  const WorkerStatics& s;
  const WorkerDerivatives& d;
  WorkerPointJacobian hand_r, hand_l, ankle_l;
};

namespace {
using Frame = PostureProblem::Frame;
using Row = Eigen::Matrix<double, 1, worker_segment_count>;

// Criteria: the value (unweighted) and its gradient in the statics' variables.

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

// Constraint families: the rows' values and their Jacobian (the angles' columns; the rows do not depend
// on the split).

void feet_on_floor(const PostureProblem&, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  v[0] = f.s.ankle_l.y() - f.s.ankle_r.y();
  J.row(0).head(worker_segment_count) = f.ankle_l.row(1);
}

void hands(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
           Eigen::Ref<Eigen::MatrixXd> J) {
  const auto& t = p.task();
  v[0] = f.s.hand_r.y() - t.hand_height;
  J.row(0).head(worker_segment_count) = f.hand_r.row(1);
  const Eigen::Vector2d gap = f.s.hand_l - f.s.hand_r - t.left_hand_offset;
  for (int axis = 0; axis < 2; ++axis) {
    v[1 + axis] = gap[axis];
    J.row(1 + axis).head(worker_segment_count) = f.hand_l.row(axis) - f.hand_r.row(axis);
  }
  if (t.hand_distance) {
    v[3] = f.s.hand_r.x() - f.s.ankle_r.x() - *t.hand_distance;
    J.row(3).head(worker_segment_count) = f.hand_r.row(0);
  }
}

void ranges_of_motion(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
                      Eigen::Ref<Eigen::MatrixXd> J) {
  Index i = 0;
  for (const auto& r : p.options().constraints.ranges) {
    const double phi = f.x[r.segment] - (r.reference >= 0 ? f.x[r.reference] : 0.0) + r.offset;
    v[i] = r.lower - phi;
    J(i, r.segment) = -1.0;
    if (r.reference >= 0) J(i, r.reference) = 1.0;
    ++i;
    v[i] = phi - r.upper;
    J(i, r.segment) = 1.0;
    if (r.reference >= 0) J(i, r.reference) = -1.0;
    ++i;
  }
}

void joint_couplings(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
                     Eigen::Ref<Eigen::MatrixXd> J) {
  Index i = 0;
  for (const auto& c : p.options().constraints.couplings) {
    double value = -c.upper;
    for (const auto& a : c.angles) {
      value += a.weight * (f.x[a.segment] - (a.reference >= 0 ? f.x[a.reference] : 0.0) + a.offset);
      J(i, a.segment) += a.weight;
      if (a.reference >= 0) J(i, a.reference) -= a.weight;
    }
    v[i++] = value;
  }
}

void stability(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) {
  // Centre of pressure of all the loads on the body but the ground's: p = −M0 / W, M0 their moment about
  // the origin, W the weight they press on the floor (constant).
  const auto& t = p.task();
  const auto& k = p.options().constraints;
  const auto& s = f.s;
  const double M = p.model().total_mass(), g = p.options().gravity;
  const double W = M * g - t.load_r.y() - t.load_l.y();
  const double M0 = -g * M * s.com.x() + cross2(s.hand_r, t.load_r) + cross2(s.hand_l, t.load_l);
  Row dM0 = -g * M * f.d.com.row(0);
  dM0 += t.load_r.y() * f.hand_r.row(0) - t.load_r.x() * f.hand_r.row(1);
  dM0 += t.load_l.y() * f.hand_l.row(0) - t.load_l.x() * f.hand_l.row(1);
  const double cop = -M0 / W;
  const Row dcop = -dM0 / W;
  const Foot& foot = p.model().body().foot;
  const double eps = k.stability_smoothing;
  const double hr = s.ankle_r.x() + foot.heel_x, hl = s.ankle_l.x() + foot.heel_x;
  const double br = s.ankle_r.x() + foot.ball_x, bl = s.ankle_l.x() + foot.ball_x;
  const double rh = std::sqrt((hr - hl) * (hr - hl) + eps * eps),
               rb = std::sqrt((br - bl) * (br - bl) + eps * eps);
  const double rear = 0.5 * (hr + hl - rh) + 0.5 * eps, front = 0.5 * (br + bl + rb) - 0.5 * eps;
  const double drear_dhl = 0.5 * (1.0 + (hr - hl) / rh), dfront_dbl = 0.5 * (1.0 - (br - bl) / rb);
  v[0] = rear + k.stability_margin - cop;
  J.row(0).head(worker_segment_count) = drear_dhl * f.ankle_l.row(0) - dcop;
  v[1] = cop - front + k.stability_margin;
  J.row(1).head(worker_segment_count) = dcop - dfront_dbl * f.ankle_l.row(0);
}

void line_of_sight(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  const auto& k = p.options().constraints;
  const auto& s = f.s;
  const double a = f.x[neck_head];
  const Eigen::Vector2d u(std::sin(a), -std::cos(a)),
      nv(std::cos(a), std::sin(a));  // line of sight, its "up"
  // The eye: at eye_fraction along the neck_head's axis, eye_forward ahead of it along the line of sight
  // (which turns with the head: ∂u/∂a = nv).
  WorkerPointJacobian J_eye;
  worker_point_jacobian(p.model(), s, neck_head, k.eye_fraction, J_eye);
  J_eye.col(neck_head) += k.eye_forward * nv;
  const Eigen::Vector2d eye = s.proximal.col(neck_head) +
                              k.eye_fraction * (s.distal.col(neck_head) - s.proximal.col(neck_head)) +
                              k.eye_forward * u;
  const Eigen::Vector2d dv = 0.5 * (s.hand_r + s.hand_l) - eye;
  const WorkerPointJacobian J_d = 0.5 * (f.hand_r + f.hand_l) - J_eye;
  const double along = dv.dot(u), up = dv.dot(nv);
  Row d_along = u.transpose() * J_d, d_up = nv.transpose() * J_d;
  d_along[neck_head] += dv.dot(nv);
  d_up[neck_head] -= dv.dot(u);
  const double tu = std::tan(k.sight_up), td = std::tan(k.sight_down);
  v[0] = up - tu * along;
  J.row(0).head(worker_segment_count) = d_up - tu * d_along;
  v[1] = -up - td * along;
  J.row(1).head(worker_segment_count) = -d_up - td * d_along;
}

void contact(const PostureProblem& p, const Frame& f, Eigen::Ref<Eigen::VectorXd> v,
             Eigen::Ref<Eigen::MatrixXd> J) {
  const auto& k = p.options().constraints;
  const auto& s = f.s;
  WorkerPointJacobian J_a, J_b;
  auto centre = [&](const BodySphere& b) {
    return Eigen::Vector2d(s.proximal.col(b.segment) +
                           b.fraction * (s.distal.col(b.segment) - s.proximal.col(b.segment)));
  };
  Index i = 0;
  for (const auto& c : k.contacts) {
    const BodySphere& a = k.spheres[static_cast<std::size_t>(c.a)];
    const BodySphere& b = k.spheres[static_cast<std::size_t>(c.b)];
    const Eigen::Vector2d gap = centre(a) - centre(b);
    const double d = gap.norm();
    v[i] = a.radius + b.radius - d;
    if (d >
        0) {  // coincident centres: the distance has no direction (a zero row; the value still says overlap)
      worker_point_jacobian(p.model(), s, a.segment, a.fraction, J_a);
      worker_point_jacobian(p.model(), s, b.segment, b.fraction, J_b);
      J.row(i).head(worker_segment_count) = -(gap / d).transpose() * (J_a - J_b);
    }
    ++i;
  }
}

// The families' sentences for an infeasible answer.

std::string sentence(const char* format, double v, const std::string& row = {}) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, v, row.c_str());
  return buf;
}
std::string explain_stability(const std::string& row, double v) {
  return sentence(row == "stability.backward"
                      ? "tips over backward: the centre of pressure stays %.3g m outside the base of support"
                      : "tips over forward: the centre of pressure stays %.3g m outside the base of support",
                  v);
}
std::string explain_hands(const std::string& row, double v) {
  return sentence("out of reach: the hands cannot be placed at the task's position (closest miss %.3g m, %s)",
                  v, row);
}
std::string explain_feet(const std::string&, double v) {
  return sentence("the feet cannot both stay on the floor (%.3g m off)", v);
}
std::string explain_sight(const std::string& row, double v) {
  return sentence("no line of sight: the hands stay %.3g m outside the visual cone (%s)", v, row);
}
std::string explain_contact(const std::string& row, double v) {
  return sentence("the body does not fit: two of its volumes overlap by %.3g m (%s)", v, row);
}
std::string explain_ranges(const std::string& row, double v) {
  return "no posture within the ranges of motion (" + row + ", by " + sentence("%.3g", v) + " rad)";
}
std::string explain_other(const std::string& row, double v) {
  return "most violated: " + row + ", by " + sentence("%.3g", v);
}

}  // namespace

WorkerModel heel_raised(const WorkerModel& model, double heel_raise) {
  check_finite(heel_raise, "heel_raise");
  if (!(heel_raise > 0.0 && heel_raise < pi / 2))
    throw InvalidArgument("heel_raise is " + format_number(heel_raise) + " rad; it must lie in (0, pi/2)");
  WorkerBody b = model.body();
  const Foot f = b.foot;
  if (!(f.toe_x > f.ball_x))
    throw InvalidArgument("heel_raise needs a forefoot: foot.toe_x (" + format_number(f.toe_x) +
                          ") must be ahead of foot.ball_x (" + format_number(f.ball_x) + ")");
  // The foot turned by −heel_raise about the ankle (heel up), then the ball on the floor.
  const double c = std::cos(heel_raise), s = std::sin(heel_raise);
  auto turn = [&](double x, double y) { return Eigen::Vector2d(c * x + s * y, -s * x + c * y); };
  const Eigen::Vector2d ball = turn(f.ball_x, f.sole_y), com = turn(f.com_x, f.com_y);
  b.foot.heel_x = ball.x();                         // the support's rear: the ball
  b.foot.ball_x = ball.x() + (f.toe_x - f.ball_x);  // its front: the toe tip, flat on the floor
  b.foot.toe_x = b.foot.ball_x;
  b.foot.sole_y = ball.y();
  b.foot.com_x = com.x();
  b.foot.com_y = com.y();
  return WorkerModel(b);
}

PostureProblem::PostureProblem(const WorkerModel& model, const PostureTask& task,
                               const PostureOptions& options)
    : raised_(task.heel_raise != 0.0 ? std::optional<WorkerModel>(heel_raised(model, task.heel_raise))
                                     : std::nullopt),
      model_(raised_ ? *raised_ : model),
      task_(task),
      options_(options),
      statics_(model_) {
  check_finite(task.hand_height, "hand_height");
  check_vector(task.left_hand_offset, "left_hand_offset");
  if (task.hand_distance) check_finite(*task.hand_distance, "hand_distance");
  check_vector(task.load_r, "load_r");
  check_vector(task.load_l, "load_l");
  auto& o = options_;
  check_finite(o.gravity, "gravity");
  if (o.gravity < 0) throw InvalidArgument("gravity is " + format_number(o.gravity) + "; it must be >= 0");
  if (!std::isfinite(o.gravity * model.total_mass()))
    throw InvalidArgument("gravity is " + format_number(o.gravity) + "; the weight of the body (" +
                          format_number(model.total_mass()) + " kg) overflows");
  check_in_range(o.split, 0.0, 1.0, "split");
  auto& cr = o.criteria;
  for (const auto& [w, name] :
       {std::pair{cr.squared_moments, "criteria.squared_moments"}, std::pair{cr.balance, "criteria.balance"},
        std::pair{cr.total_torque, "criteria.total_torque"}, std::pair{cr.strength, "criteria.strength"}}) {
    check_finite(w, name);
    if (w < 0)
      throw InvalidArgument(std::string(name) + " is " + format_number(w) + "; weights must be >= 0");
  }
  check_positive(cr.torque_smoothing, "criteria.torque_smoothing");
  check_positive(cr.strength_smoothing, "criteria.strength_smoothing");
  check_positive(cr.strength_temperature, "criteria.strength_temperature");
  if (cr.moment_weights.size() == 0) {
    cr.moment_weights = Eigen::VectorXd::Ones(worker_joint_count);
    cr.moment_weights[hip_r] = cr.moment_weights[hip_l] = 0.0;
  }
  auto check_joint_vector = [](const Eigen::VectorXd& v, const char* name) {
    if (v.size() != worker_joint_count)
      throw InvalidArgument(std::string(name) + " has " + std::to_string(v.size()) +
                            " entries; expected 12 (one per joint)");
    for (Index j = 0; j < v.size(); ++j)
      if (!std::isfinite(v[j]) || v[j] < 0)
        throw InvalidArgument(std::string(name) + "[" + worker_joint_names()[j] + "] is " +
                              format_number(v[j]) + "; it must be finite and >= 0");
  };
  check_joint_vector(cr.moment_weights, "criteria.moment_weights");
  if (cr.strength > 0) {
    const bool curves = !cr.strength_curves.empty();
    if (cr.strength_positive.size() == 0 && cr.strength_negative.size() == 0 && !curves)
      throw InvalidArgument(
          "criteria.strength is " + format_number(cr.strength) +
          " but no joint strengths were given (strength_positive / strength_negative, N·m, or "
          "strength_curves)");
    if (cr.strength_positive.size() == 0 && cr.strength_negative.size() == 0) {
      cr.strength_positive = cr.strength_negative = Eigen::VectorXd::Zero(worker_joint_count);
    }
    if (cr.strength_positive.size() == 0) cr.strength_positive = cr.strength_negative;
    if (cr.strength_negative.size() == 0) cr.strength_negative = cr.strength_positive;
    check_joint_vector(cr.strength_positive, "criteria.strength_positive");
    check_joint_vector(cr.strength_negative, "criteria.strength_negative");
    if (curves) {
      ergonomics::PostureAssessmentModel m;  // the curves' checks (joints, segments, coefficients)
      m.strength = cr.strength_curves;
      m.weight_height = cr.strength_weight_height;
      ergonomics::check_assessment_model(m);
      check_positive(cr.strength_floor, "criteria.strength_floor");
      for (const auto& c : cr.strength_curves)
        if (cr.strength_positive[c.joint] > 0 || cr.strength_negative[c.joint] > 0)
          throw InvalidArgument(std::string("criteria: the joint ") + worker_joint_names()[c.joint] +
                                " has both a strength curve and a constant strength; give one");
    }
    if (cr.strength_positive.maxCoeff() <= 0 && cr.strength_negative.maxCoeff() <= 0 && !curves)
      throw InvalidArgument(
          "criteria.strength_positive and strength_negative are all 0; give at least one joint strength");
  }
  for (const auto& c : cr.custom) {
    if (!std::isfinite(c.weight)) check_finite(c.weight, "criteria.custom['" + c.name + "'].weight");
    if (!c.term) throw InvalidArgument("criteria.custom['" + c.name + "'] has no function");
  }
  auto& k = o.constraints;
  if (k.lower.size() == 0 || k.upper.size() == 0) {
    Eigen::VectorXd lo(worker_segment_count), hi(worker_segment_count);
    thesis_segment_bounds(lo, hi);
    if (k.lower.size() == 0) k.lower = lo;
    if (k.upper.size() == 0) k.upper = hi;
  }
  if (k.lower.size() != worker_segment_count || k.upper.size() != worker_segment_count)
    throw InvalidArgument("constraints.lower/upper need 10 entries (one per segment)");
  for (int i = 0; i < worker_segment_count; ++i) {
    if (!std::isfinite(k.lower[i]))
      check_finite(k.lower[i], std::string("constraints.lower[") + worker_segment_names()[i] + "]");
    if (!std::isfinite(k.upper[i]))
      check_finite(k.upper[i], std::string("constraints.upper[") + worker_segment_names()[i] + "]");
    if (k.lower[i] > k.upper[i])
      throw InvalidArgument(std::string("constraints.lower[") + worker_segment_names()[i] + "] is " +
                            format_number(k.lower[i]) + " > upper " + format_number(k.upper[i]));
  }
  for (const auto& r : k.ranges) {
    if (r.segment < 0 || r.segment >= worker_segment_count || r.reference < -1 ||
        r.reference >= worker_segment_count)
      throw InvalidArgument("range '" + r.name + "' refers to segment " + std::to_string(r.segment) +
                            " / reference " + std::to_string(r.reference) +
                            "; segments are 0..9, the floor -1");
    if (!std::isfinite(r.offset)) check_finite(r.offset, "range '" + r.name + "'.offset");
    if (!std::isfinite(r.lower)) check_finite(r.lower, "range '" + r.name + "'.lower");
    if (!std::isfinite(r.upper)) check_finite(r.upper, "range '" + r.name + "'.upper");
    if (r.lower > r.upper)
      throw InvalidArgument("range '" + r.name + "' has lower " + format_number(r.lower) + " > upper " +
                            format_number(r.upper));
  }
  for (const auto& c : k.couplings) {
    if (c.angles.empty()) throw InvalidArgument("coupling '" + c.name + "' has no angles");
    for (const auto& a : c.angles) {
      if (a.segment < 0 || a.segment >= worker_segment_count || a.reference < -1 ||
          a.reference >= worker_segment_count || a.segment == a.reference)
        throw InvalidArgument("coupling '" + c.name + "' refers to segment " + std::to_string(a.segment) +
                              " / reference " + std::to_string(a.reference) +
                              "; segments are 0..9, the floor -1");
      check_finite(a.offset, "coupling '" + c.name + "'.offset");
      check_finite(a.weight, "coupling '" + c.name + "'.weight");
    }
    check_finite(c.upper, "coupling '" + c.name + "'.upper");
  }
  check_finite(k.stability_margin, "constraints.stability_margin");
  if (k.stability_margin < 0)
    throw InvalidArgument("constraints.stability_margin is " + format_number(k.stability_margin) +
                          "; it must be >= 0");
  check_positive(k.stability_smoothing, "constraints.stability_smoothing");
  check_in_range(k.sight_up, 0.0, pi / 2 - 1e-6, "constraints.sight_up");
  check_in_range(k.sight_down, 0.0, pi / 2 - 1e-6, "constraints.sight_down");
  check_finite(k.eye_fraction, "constraints.eye_fraction");
  check_finite(k.eye_forward, "constraints.eye_forward");
  for (const auto& b : k.spheres) {
    if (b.segment < 0 || b.segment >= worker_segment_count)
      throw InvalidArgument("sphere '" + b.name + "' is on segment " + std::to_string(b.segment) +
                            "; segments are 0..9");
    check_finite(b.fraction, "sphere '" + b.name + "'.fraction");
    check_finite(b.radius, "sphere '" + b.name + "'.radius");
    if (b.radius < 0)
      throw InvalidArgument("sphere '" + b.name + "' has radius " + format_number(b.radius) +
                            " m; it must be >= 0");
  }
  const int sphere_count = static_cast<int>(k.spheres.size());
  for (const auto& c : k.contacts)
    if (c.a < 0 || c.a >= sphere_count || c.b < 0 || c.b >= sphere_count || c.a == c.b)
      throw InvalidArgument("contact (" + std::to_string(c.a) + ", " + std::to_string(c.b) +
                            ") needs two different spheres of the " + std::to_string(sphere_count) +
                            " given");
  for (const auto& e : o.extra_variables) {
    if (std::isnan(e.lower) || std::isnan(e.upper) || !std::isfinite(e.initial) || e.lower > e.upper ||
        e.initial < e.lower || e.initial > e.upper)
      throw InvalidArgument("extra variable '" + e.name +
                            "' needs lower <= initial <= upper, all numbers (got " + format_number(e.lower) +
                            ", " + format_number(e.initial) + ", " + format_number(e.upper) + ")");
  }
  for (const auto& c : o.custom_constraints) {
    if (c.size < 1)
      throw InvalidArgument("custom constraint '" + c.name + "' has size " + std::to_string(c.size) +
                            "; it must be >= 1");
    if (!c.function) throw InvalidArgument("custom constraint '" + c.name + "' has no function");
  }

  // Variables and bounds.
  n_ = worker_segment_count;
  if (o.optimize_split) split_index_ = n_++;
  n_ += static_cast<int>(o.extra_variables.size());
  lower_.resize(n_);
  upper_.resize(n_);
  lower_.head(worker_segment_count) = k.lower;
  upper_.head(worker_segment_count) = k.upper;
  for (int i = 0; i < worker_segment_count; ++i) {
    lower_names_.push_back(std::string("bounds.") + worker_segment_names()[i] + ".lower");
    upper_names_.push_back(std::string("bounds.") + worker_segment_names()[i] + ".upper");
  }
  if (split_index_ >= 0) {
    lower_[split_index_] = 0.0;
    upper_[split_index_] = 1.0;
  }
  for (std::size_t e = 0; e < o.extra_variables.size(); ++e) {
    const Index i = n_ - static_cast<Index>(o.extra_variables.size()) + static_cast<Index>(e);
    lower_[i] = o.extra_variables[e].lower;
    upper_[i] = o.extra_variables[e].upper;
  }
  // Raised heels turn the ankle joint with the foot: its ranges (against the floor) and the shanks' bounds
  // move by −heel_raise (the same anatomical ankle angle with the foot turned heel-up).
  if (task.heel_raise != 0.0) {
    for (auto& r : k.ranges)
      if (r.reference < 0 && (r.segment == shank_r || r.segment == shank_l)) r.offset += task.heel_raise;
    for (auto& c : k.couplings)
      for (auto& a : c.angles)
        if (a.reference < 0 && (a.segment == shank_r || a.segment == shank_l)) a.offset += task.heel_raise;
    for (int i : {static_cast<int>(shank_r), static_cast<int>(shank_l)}) {
      lower_[i] -= task.heel_raise;
      upper_[i] -= task.heel_raise;
    }
  }
  // A range against the floor is a bound on one angle: fold it into the bounds (SLSQP's cost grows with
  // the number of general constraints).
  if (k.range_of_motion) {
    std::vector<JointRange> relative;
    relative.reserve(k.ranges.size());
    for (const auto& r : k.ranges) {
      if (r.reference >= 0) {
        relative.push_back(r);
        continue;
      }
      if (r.lower - r.offset >= lower_[r.segment])
        lower_names_[r.segment] = "range_of_motion." + r.name + ".lower";
      if (r.upper - r.offset <= upper_[r.segment])
        upper_names_[r.segment] = "range_of_motion." + r.name + ".upper";
      lower_[r.segment] = std::max(lower_[r.segment], r.lower - r.offset);
      upper_[r.segment] = std::min(upper_[r.segment], r.upper - r.offset);
      if (lower_[r.segment] > upper_[r.segment])
        throw InvalidArgument("range '" + r.name + "' does not meet the bounds of segment " +
                              worker_segment_names()[r.segment]);
    }
    k.ranges = relative;
  }

  // The tables: one registration per criterion and per constraint family (evaluation order).
  add_criterion("squared_moments", cr.squared_moments, squared_moments);
  add_criterion("balance", cr.balance, balance);
  add_criterion("total_torque", cr.total_torque, total_torque);
  add_criterion("strength", cr.strength, strength);
  for (std::size_t c = 0; c < cr.custom.size(); ++c)
    add_criterion(cr.custom[c].name, cr.custom[c].weight, nullptr, static_cast<int>(c));
  if (k.feet_on_floor)
    add_constraint({"feet_on_floor", true, 0, 0, false, 2, explain_feet}, {"feet_on_floor"}, feet_on_floor);
  if (k.hands) {
    std::vector<std::string> rows{"hand_height", "left_hand_x", "left_hand_y"};
    if (task.hand_distance) rows.emplace_back("hand_distance");
    add_constraint({"hands", true, 0, 0, false, 1, explain_hands}, std::move(rows), hands);
  }
  if (k.range_of_motion && !k.ranges.empty()) {
    std::vector<std::string> rows;
    rows.reserve(2 * k.ranges.size());
    for (const auto& r : k.ranges)
      for (const char* end : {".lower", ".upper"}) {
        std::string name;  // one allocation per name (a solve builds a problem per task)
        name.reserve(22 + r.name.size());
        rows.push_back(std::move(name.append("range_of_motion.").append(r.name).append(end)));
      }
    add_constraint({"range_of_motion", false, 0, 0, true, 4, explain_ranges}, std::move(rows),
                   ranges_of_motion);
  }
  if (k.range_of_motion && !k.couplings.empty()) {
    std::vector<std::string> rows;
    rows.reserve(k.couplings.size());
    for (const auto& c : k.couplings) rows.push_back("range_of_motion." + c.name);
    add_constraint({"joint_coupling", false, 0, 0, true, 4, explain_ranges}, std::move(rows),
                   joint_couplings);
  }
  if (k.stability)
    add_constraint({"stability", false, 0, 0, false, 0, explain_stability},
                   {"stability.backward", "stability.forward"}, stability);
  if (k.line_of_sight)
    add_constraint({"line_of_sight", false, 0, 0, false, 3, explain_sight},
                   {"line_of_sight.above", "line_of_sight.below"}, line_of_sight);
  if (!k.contacts.empty()) {
    std::vector<std::string> rows;
    rows.reserve(k.contacts.size());
    for (const auto& c : k.contacts)
      rows.push_back("contact." + k.spheres[static_cast<std::size_t>(c.a)].name + "." +
                     k.spheres[static_cast<std::size_t>(c.b)].name);
    add_constraint({"contact", false, 0, 0, false, 4, explain_contact}, std::move(rows), contact);
  }
  for (std::size_t c = 0; c < o.custom_constraints.size(); ++c) {
    const auto& cc = o.custom_constraints[c];
    std::vector<std::string> rows;
    for (int r = 0; r < cc.size; ++r)
      rows.push_back(cc.size == 1 ? cc.name : cc.name + "[" + std::to_string(r) + "]");
    add_constraint({cc.name, cc.equality, 0, 0, false, 5, explain_other}, std::move(rows), nullptr,
                   static_cast<int>(c));
  }
  grad_.setZero(n_);
  scratch_grad_.setZero(n_);
  c_.setZero(inequality_count());
  h_.setZero(equality_count());
  jc_.setZero(inequality_count(), n_);
  jh_.setZero(equality_count(), n_);
  terms_.setZero(static_cast<Index>(term_names_.size()));
}

void PostureProblem::add_criterion(std::string name, double weight, CriterionFill fill, int custom) {
  term_names_.push_back(std::move(name));
  criteria_.push_back({weight, fill, custom});
}

void PostureProblem::add_constraint(ConstraintBlock block, std::vector<std::string> row_names,
                                    ConstraintFill fill, int custom) {
  auto& names = block.equality ? eq_names_ : ineq_names_;
  block.first = static_cast<int>(names.size());
  block.rows = static_cast<int>(row_names.size());
  for (auto& r : row_names) names.push_back(std::move(r));
  blocks_.push_back(std::move(block));
  fills_.push_back(fill);
  custom_.push_back(custom);
}

const ConstraintBlock* PostureProblem::constraint_block(const std::string& name) const {
  for (const auto& b : blocks_)
    if (b.name == name) return &b;
  return nullptr;
}

int PostureProblem::equality_row(const std::string& name) const {
  const auto it = std::find(eq_names_.begin(), eq_names_.end(), name);
  return it == eq_names_.end() ? -1 : static_cast<int>(it - eq_names_.begin());
}

Eigen::VectorXd PostureProblem::initial() const {
  Eigen::VectorXd x(n_);
  x.head(worker_segment_count) = thesis_initial_posture()
                                     .cwiseMax(lower_.head(worker_segment_count))
                                     .cwiseMin(upper_.head(worker_segment_count));
  if (split_index_ >= 0) x[split_index_] = options_.split;
  for (std::size_t e = 0; e < options_.extra_variables.size(); ++e)
    x[n_ - static_cast<Index>(options_.extra_variables.size()) + static_cast<Index>(e)] =
        options_.extra_variables[e].initial;
  return x;
}

void PostureProblem::statics_at(const Eigen::VectorXd& x, WorkerStatics& statics,
                                WorkerDerivatives& derivatives) const {
  const double split = split_index_ >= 0 ? std::clamp(x[split_index_], 0.0, 1.0) : options_.split;
  worker_statics(model_, statics, x.head(worker_segment_count), Eigen::Vector2d(0.0, ankle_height()),
                 WorkerLoads{task_.load_r, task_.load_l, split, options_.gravity});
  worker_statics_derivatives(model_, statics, derivatives);
}

const PostureState& PostureProblem::perturbed(const Eigen::VectorXd& x, Index i, double step) {
  xp_ = x;
  xp_[i] += step;
  if (!statics_fd_) {
    statics_fd_.emplace(model_);
    deriv_fd_.emplace();
  }
  statics_at(xp_, *statics_fd_, *deriv_fd_);
  fd_state_.emplace(PostureState{xp_, *statics_fd_, *deriv_fd_});
  return *fd_state_;
}

double PostureProblem::custom_term(std::size_t k, const Eigen::VectorXd& x,
                                   Eigen::Ref<Eigen::VectorXd> grad) {
  const auto& c = options_.criteria.custom[k];
  const PostureState state{x, statics_, deriv_};
  grad.setZero();
  if (!want_derivatives_) return c.term(state, empty_);
  if (c.has_gradient) return c.term(state, grad);
  const double value = c.term(state, empty_);
  constexpr double h = 1e-6;
  for (Index i = 0; i < n_; ++i) {
    check_deadline();
    const double fp = c.term(perturbed(x, i, h), empty_);
    const double fm = c.term(perturbed(x, i, -h), empty_);
    grad[i] = (fp - fm) / (2 * h);
  }
  return value;
}

void PostureProblem::custom_constraint(const CustomConstraint& c, const Eigen::VectorXd& x,
                                       Eigen::Ref<Eigen::VectorXd> values,
                                       Eigen::Ref<Eigen::MatrixXd> jacobian) {
  const PostureState state{x, statics_, deriv_};
  if (!want_derivatives_) {
    jacobian.setZero();
    c.function(state, values, empty_matrix_);
    return;
  }
  if (c.has_jacobian) {
    c.function(state, values, jacobian);
    return;
  }
  c.function(state, values, empty_matrix_);
  fd_plus_.resize(c.size);
  fd_minus_.resize(c.size);
  constexpr double h = 1e-6;
  for (Index i = 0; i < n_; ++i) {
    check_deadline();
    c.function(perturbed(x, i, h), fd_plus_, empty_matrix_);
    c.function(perturbed(x, i, -h), fd_minus_, empty_matrix_);
    jacobian.col(i) = (fd_plus_ - fd_minus_) / (2 * h);
  }
}

void PostureProblem::check_deadline() const {
  if (deadline_ != std::chrono::steady_clock::time_point::max() &&
      std::chrono::steady_clock::now() >= deadline_)
    throw DeadlineReached();
}

void PostureProblem::evaluate_values(const Eigen::VectorXd& x) {
  want_derivatives_ = false;
  try {
    evaluate(x);
  } catch (...) {
    want_derivatives_ = true;
    throw;
  }
  want_derivatives_ = true;
}

void PostureProblem::evaluate(const Eigen::VectorXd& x) {
  if (x.size() != n_)
    throw InvalidArgument("x has " + std::to_string(x.size()) + " entries; the problem has " +
                          std::to_string(n_));
  if (evaluated_ && x == x_last_ && (with_derivatives_ || !want_derivatives_)) return;
  check_deadline();
  for (Index i = 0; i < n_; ++i)
    if (!std::isfinite(x[i])) throw InvalidArgument("x[" + std::to_string(i) + "] is " + format_number(x[i]));
  statics_at(x, statics_, deriv_);
  Frame frame{x, statics_, deriv_, {}, {}, {}};
  worker_point_jacobian(model_, statics_, forearm_r, 1.0, frame.hand_r);
  worker_point_jacobian(model_, statics_, forearm_l, 1.0, frame.hand_l);
  worker_point_jacobian(model_, statics_, shank_l, 1.0, frame.ankle_l);

  // The objective: Σ weight · term over the criteria (a weight of 0 leaves a built-in term at 0).
  f_ = 0.0;
  grad_.setZero();
  terms_.setZero();
  for (std::size_t t = 0; t < criteria_.size(); ++t) {
    const auto& c = criteria_[t];
    const Index row = static_cast<Index>(t);
    if (c.custom >= 0) {
      const double v = custom_term(static_cast<std::size_t>(c.custom), x, scratch_grad_);
      if (!std::isfinite(v))
        throw InvalidArgument("custom term '" + term_names_[t] + "' returned " + format_number(v));
      terms_[row] = v;
      f_ += c.weight * v;
      grad_ += c.weight * scratch_grad_;
      continue;
    }
    if (!(c.weight > 0)) continue;
    WorkerRowJacobian g = WorkerRowJacobian::Zero();
    terms_[row] = c.fill(*this, frame, g);
    f_ += c.weight * terms_[row];
    grad_.head(worker_segment_count) += c.weight * g.head(worker_segment_count).transpose();
    if (split_index_ >= 0) grad_[split_index_] += c.weight * g[worker_segment_count];
  }

  // The constraints, block by block.
  jc_.setZero();
  jh_.setZero();
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const auto& block = blocks_[b];
    auto values = (block.equality ? h_ : c_).segment(block.first, block.rows);
    auto jacobian = (block.equality ? jh_ : jc_).middleRows(block.first, block.rows);
    if (fills_[b]) {
      fills_[b](*this, frame, values, jacobian);
      continue;
    }
    custom_constraint(options_.custom_constraints[static_cast<std::size_t>(custom_[b])], x, values, jacobian);
    for (int r = 0; r < block.rows; ++r)
      if (!std::isfinite(values[r]))
        throw InvalidArgument("custom constraint '" + block.name + "' returned " + format_number(values[r]));
  }
  x_last_ = x;
  evaluated_ = true;
  // Only custom parts skip their derivatives in evaluate_values(): without them, the evaluation is whole.
  with_derivatives_ =
      want_derivatives_ || (options_.criteria.custom.empty() && options_.custom_constraints.empty());
}

double PostureProblem::max_violation() const {
  double v = 0.0;
  if (c_.size()) v = std::max(v, c_.maxCoeff());
  if (h_.size()) v = std::max(v, h_.cwiseAbs().maxCoeff());
  if (evaluated_) {
    v = std::max(v, (lower_ - x_last_).maxCoeff());
    v = std::max(v, (x_last_ - upper_).maxCoeff());
  }
  return v;
}

std::string PostureProblem::worst_constraint() const {
  double worst = 0.0;
  std::string name;
  for (Index r = 0; r < c_.size(); ++r)
    if (c_[r] > worst) worst = c_[r], name = ineq_names_[static_cast<std::size_t>(r)];
  for (Index r = 0; r < h_.size(); ++r)
    if (std::abs(h_[r]) > worst) worst = std::abs(h_[r]), name = eq_names_[static_cast<std::size_t>(r)];
  return name;
}

std::string PostureProblem::limits_reached(double angle_tolerance) const {
  std::string out;
  auto add = [&](const std::string& name) { out += out.empty() ? name : ", " + name; };
  if (!evaluated_) return out;
  for (int i = 0; i < worker_segment_count; ++i) {
    if (x_last_[i] - lower_[i] <= angle_tolerance) add(lower_names_[static_cast<std::size_t>(i)]);
    if (upper_[i] - x_last_[i] <= angle_tolerance) add(upper_names_[static_cast<std::size_t>(i)]);
  }
  for (const auto& b : blocks_)
    if (b.linear && !b.equality)
      for (int r = b.first; r < b.first + b.rows; ++r)
        if (c_[r] >= -angle_tolerance) add(ineq_names_[static_cast<std::size_t>(r)]);
  return out;
}

std::string PostureProblem::active_constraints(double tolerance) const {
  std::string out;
  for (const auto& b : blocks_)
    if (!b.linear && !b.equality)
      for (int r = b.first; r < b.first + b.rows; ++r)
        if (c_[r] >= -tolerance) out += (out.empty() ? "" : ", ") + ineq_names_[static_cast<std::size_t>(r)];
  return out;
}

std::string PostureProblem::explain_violations(double tol) const {
  struct Worst {
    double violation = 0.0;
    int block = -1, row = -1;
  };
  std::vector<Worst> worst(blocks_.size());
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const auto& block = blocks_[b];
    for (int r = 0; r < block.rows; ++r) {
      const double v = block.equality ? std::abs(h_[block.first + r]) : c_[block.first + r];
      if (v > worst[b].violation) worst[b] = {v, static_cast<int>(b), block.first + r};
    }
  }
  std::stable_sort(worst.begin(), worst.end(), [&](const Worst& a, const Worst& b) {
    return (a.block < 0 ? 1 << 30 : blocks_[a.block].priority) <
           (b.block < 0 ? 1 << 30 : blocks_[b.block].priority);
  });
  std::string out;
  for (const auto& w : worst) {
    if (w.block < 0 || !(w.violation > tol)) continue;
    const auto& block = blocks_[static_cast<std::size_t>(w.block)];
    const auto& row = (block.equality ? eq_names_ : ineq_names_)[static_cast<std::size_t>(w.row)];
    const std::string s = block.explain ? block.explain(row, w.violation) : explain_other(row, w.violation);
    out += out.empty() ? s : "; also " + s;
  }
  return out;
}

PostureEvaluation PostureProblem::evaluation() const {
  return PostureEvaluation{f_, grad_, c_, h_, terms_, jc_, jh_, max_violation(), worst_constraint()};
}

}  // namespace manikin::posture
