#include "manikin/posture/posture_problem.hpp"

#include <algorithm>
#include <cmath>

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
      {"ankle_r", shank_r, -1, pi, 29 * deg, 153 * deg},      {"ankle_l", shank_l, -1, pi, 29 * deg, 153 * deg},
      {"knee_r", thigh_r, shank_r, 0.0, 0.0, 174 * deg},      {"knee_l", thigh_l, shank_l, 0.0, 0.0, 174 * deg},
      {"hip_r", torso, thigh_r, -pi, -180 * deg, 50 * deg},   {"hip_l", torso, thigh_l, -pi, -180 * deg, 50 * deg},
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
  lower << (29 - 180) * deg, (29 - 180) * deg, (29 - 180) * deg, (29 - 180) * deg, 10 * deg, -120 * deg, -120 * deg,
      -90 * deg, -90 * deg, 20 * deg;
  upper << (153 - 180) * deg, (153 - 180) * deg, (270 - 180) * deg, (270 - 180) * deg, 135 * deg, 100 * deg, 100 * deg,
      90 * deg, 90 * deg, 120 * deg;
}

Eigen::VectorXd thesis_initial_posture() {
  Eigen::VectorXd q(worker_segment_count);
  q << (75 - 180) * deg, (75 - 180) * deg, (170 - 180) * deg, (170 - 180) * deg, 45 * deg, -90 * deg, -90 * deg,
      -25 * deg, -25 * deg, 45 * deg;
  return q;
}

PostureProblem::PostureProblem(const WorkerModel& model, const PostureTask& task, const PostureOptions& options)
    : model_(model), task_(task), options_(options), statics_(model) {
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
  for (const auto& [w, name] : {std::pair{cr.squared_moments, "criteria.squared_moments"},
                                std::pair{cr.balance, "criteria.balance"}, std::pair{cr.total_torque, "criteria.total_torque"},
                                std::pair{cr.strength, "criteria.strength"}}) {
    check_finite(w, name);
    if (w < 0) throw InvalidArgument(std::string(name) + " is " + format_number(w) + "; weights must be >= 0");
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
      throw InvalidArgument(std::string(name) + " has " + std::to_string(v.size()) + " entries; expected 12 (one per joint)");
    for (Index j = 0; j < v.size(); ++j)
      if (!std::isfinite(v[j]) || v[j] < 0)
        throw InvalidArgument(std::string(name) + "[" + worker_joint_names()[j] + "] is " + format_number(v[j]) +
                              "; it must be finite and >= 0");
  };
  check_joint_vector(cr.moment_weights, "criteria.moment_weights");
  if (cr.strength > 0) {
    if (cr.strength_positive.size() == 0 && cr.strength_negative.size() == 0)
      throw InvalidArgument("criteria.strength is " + format_number(cr.strength) +
                            " but no joint strengths were given (strength_positive / strength_negative, N·m)");
    if (cr.strength_positive.size() == 0) cr.strength_positive = cr.strength_negative;
    if (cr.strength_negative.size() == 0) cr.strength_negative = cr.strength_positive;
    check_joint_vector(cr.strength_positive, "criteria.strength_positive");
    check_joint_vector(cr.strength_negative, "criteria.strength_negative");
    if (cr.strength_positive.maxCoeff() <= 0 && cr.strength_negative.maxCoeff() <= 0)
      throw InvalidArgument("criteria.strength_positive and strength_negative are all 0; give at least one joint strength");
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
    if (!std::isfinite(k.lower[i])) check_finite(k.lower[i], std::string("constraints.lower[") + worker_segment_names()[i] + "]");
    if (!std::isfinite(k.upper[i])) check_finite(k.upper[i], std::string("constraints.upper[") + worker_segment_names()[i] + "]");
    if (k.lower[i] > k.upper[i])
      throw InvalidArgument(std::string("constraints.lower[") + worker_segment_names()[i] + "] is " +
                            format_number(k.lower[i]) + " > upper " + format_number(k.upper[i]));
  }
  for (const auto& r : k.ranges) {
    if (r.segment < 0 || r.segment >= worker_segment_count || r.reference < -1 || r.reference >= worker_segment_count)
      throw InvalidArgument("range '" + r.name + "' refers to segment " + std::to_string(r.segment) + " / reference " +
                            std::to_string(r.reference) + "; segments are 0..9, the floor -1");
    if (!std::isfinite(r.offset)) check_finite(r.offset, "range '" + r.name + "'.offset");
    if (!std::isfinite(r.lower)) check_finite(r.lower, "range '" + r.name + "'.lower");
    if (!std::isfinite(r.upper)) check_finite(r.upper, "range '" + r.name + "'.upper");
    if (r.lower > r.upper)
      throw InvalidArgument("range '" + r.name + "' has lower " + format_number(r.lower) + " > upper " + format_number(r.upper));
  }
  check_finite(k.stability_margin, "constraints.stability_margin");
  if (k.stability_margin < 0)
    throw InvalidArgument("constraints.stability_margin is " + format_number(k.stability_margin) + "; it must be >= 0");
  check_positive(k.stability_smoothing, "constraints.stability_smoothing");
  check_in_range(k.sight_up, 0.0, pi / 2 - 1e-6, "constraints.sight_up");
  check_in_range(k.sight_down, 0.0, pi / 2 - 1e-6, "constraints.sight_down");
  tan_up_ = std::tan(k.sight_up);
  tan_down_ = std::tan(k.sight_down);
  check_finite(k.eye_fraction, "constraints.eye_fraction");
  for (const auto& e : o.extra_variables) {
    if (std::isnan(e.lower) || std::isnan(e.upper) || !std::isfinite(e.initial) || e.lower > e.upper ||
        e.initial < e.lower || e.initial > e.upper)
      throw InvalidArgument("extra variable '" + e.name + "' needs lower <= initial <= upper, all numbers (got " +
                            format_number(e.lower) + ", " + format_number(e.initial) + ", " + format_number(e.upper) + ")");
  }
  for (const auto& c : o.custom_constraints) {
    if (c.size < 1) throw InvalidArgument("custom constraint '" + c.name + "' has size " + std::to_string(c.size) + "; it must be >= 1");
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
  if (split_index_ >= 0) {
    lower_[split_index_] = 0.0;
    upper_[split_index_] = 1.0;
  }
  for (std::size_t e = 0; e < o.extra_variables.size(); ++e) {
    const Index i = n_ - static_cast<Index>(o.extra_variables.size()) + static_cast<Index>(e);
    lower_[i] = o.extra_variables[e].lower;
    upper_[i] = o.extra_variables[e].upper;
  }
  // Constraint and term names (the order of evaluate()).
  if (k.feet_on_floor) eq_names_.push_back("feet_on_floor");
  if (k.hands) {
    left_hand_row_ = static_cast<int>(eq_names_.size()) + 1;
    eq_names_.insert(eq_names_.end(), {"hand_height", "left_hand_x", "left_hand_y"});
    if (task.hand_distance) eq_names_.push_back("hand_distance");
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
      lower_[r.segment] = std::max(lower_[r.segment], r.lower - r.offset);
      upper_[r.segment] = std::min(upper_[r.segment], r.upper - r.offset);
      if (lower_[r.segment] > upper_[r.segment])
        throw InvalidArgument("range '" + r.name + "' does not meet the bounds of segment " +
                              worker_segment_names()[r.segment]);
    }
    k.ranges = relative;
  }
  if (k.range_of_motion)
    for (const auto& r : k.ranges)
      for (const char* end : {".lower", ".upper"}) {
        std::string name;  // one allocation per name (a solve builds a problem per task)
        name.reserve(22 + r.name.size());
        ineq_names_.push_back(std::move(name.append("range_of_motion.").append(r.name).append(end)));
      }
  range_rows_ = static_cast<int>(ineq_names_.size());
  if (k.stability) ineq_names_.insert(ineq_names_.end(), {"stability.backward", "stability.forward"});
  if (k.line_of_sight) ineq_names_.insert(ineq_names_.end(), {"line_of_sight.above", "line_of_sight.below"});
  for (const auto& c : o.custom_constraints)
    for (int r = 0; r < c.size; ++r)
      (c.equality ? eq_names_ : ineq_names_).push_back(c.size == 1 ? c.name : c.name + "[" + std::to_string(r) + "]");
  term_names_ = {"squared_moments", "balance", "total_torque", "strength"};
  for (const auto& c : cr.custom) term_names_.push_back(c.name);
  moment_w_ = cr.moment_weights;
  grad_.setZero(n_);
  scratch_grad_.setZero(n_);
  c_.setZero(inequality_count());
  h_.setZero(equality_count());
  jc_.setZero(inequality_count(), n_);
  jh_.setZero(equality_count(), n_);
  terms_.setZero(static_cast<Index>(term_names_.size()));
}

Eigen::VectorXd PostureProblem::initial() const {
  Eigen::VectorXd x(n_);
  x.head(worker_segment_count) = thesis_initial_posture().cwiseMax(lower_.head(worker_segment_count)).cwiseMin(upper_.head(worker_segment_count));
  if (split_index_ >= 0) x[split_index_] = options_.split;
  for (std::size_t e = 0; e < options_.extra_variables.size(); ++e)
    x[n_ - static_cast<Index>(options_.extra_variables.size()) + static_cast<Index>(e)] = options_.extra_variables[e].initial;
  return x;
}

void PostureProblem::add_gradient(double weight, const Eigen::Ref<const WorkerRowJacobian>& g) {
  grad_.head(worker_segment_count) += weight * g.head(worker_segment_count).transpose();
  if (split_index_ >= 0) grad_[split_index_] += weight * g[worker_segment_count];
}

void PostureProblem::statics_at(const Eigen::VectorXd& x, WorkerStatics& statics, WorkerDerivatives& derivatives) const {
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

double PostureProblem::custom_term(std::size_t k, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) {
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
                                       Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> jacobian) {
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
  if (deadline_ != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= deadline_)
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
    throw InvalidArgument("x has " + std::to_string(x.size()) + " entries; the problem has " + std::to_string(n_));
  if (evaluated_ && x == x_last_ && (with_derivatives_ || !want_derivatives_)) return;
  check_deadline();
  for (Index i = 0; i < n_; ++i)
    if (!std::isfinite(x[i])) throw InvalidArgument("x[" + std::to_string(i) + "] is " + format_number(x[i]));
  const auto& o = options_;
  const auto theta = x.head(worker_segment_count);
  statics_at(x, statics_, deriv_);
  const auto& s = statics_;
  const auto& d = deriv_;
  const auto& cr = o.criteria;

  // Objective.
  f_ = 0.0;
  grad_.setZero();
  terms_.setZero();
  if (cr.squared_moments > 0) {
    WorkerRowJacobian g = WorkerRowJacobian::Zero();
    for (int j = 0; j < worker_joint_count; ++j) {
      terms_[0] += moment_w_[j] * s.moment[j] * s.moment[j];
      g += 2.0 * moment_w_[j] * s.moment[j] * d.moment.row(j);
    }
    add_gradient(cr.squared_moments, g);
  }
  if (cr.balance > 0) {
    const double sum = s.heel_moment_r + s.ball_moment_r + s.heel_moment_l + s.ball_moment_l;
    terms_[1] = sum * sum;
    add_gradient(cr.balance, 2.0 * sum * d.heel_ball.colwise().sum());
  }
  if (cr.total_torque > 0) {
    const double delta = cr.torque_smoothing;
    WorkerRowJacobian g = WorkerRowJacobian::Zero();
    for (int j = 0; j < worker_joint_count; ++j) {
      const double r = std::sqrt(s.moment[j] * s.moment[j] + delta * delta);
      terms_[2] += moment_w_[j] * (r - delta);
      g += moment_w_[j] * (s.moment[j] / r) * d.moment.row(j);
    }
    add_gradient(cr.total_torque, g);
  }
  if (cr.strength > 0) {
    const double delta = cr.strength_smoothing, tau = cr.strength_temperature;
    double ratio[worker_joint_count], dratio[worker_joint_count], top = -1e300;
    bool used[worker_joint_count];
    for (int j = 0; j < worker_joint_count; ++j) {
      const double M = s.moment[j], r = std::sqrt(M * M + delta * delta);
      const double sp = cr.strength_positive[j], sn = cr.strength_negative[j];
      used[j] = sp > 0 || sn > 0;
      ratio[j] = (sp > 0 ? 0.5 * (r + M) / sp : 0.0) + (sn > 0 ? 0.5 * (r - M) / sn : 0.0);
      dratio[j] = (sp > 0 ? 0.5 * (M / r + 1.0) / sp : 0.0) + (sn > 0 ? 0.5 * (M / r - 1.0) / sn : 0.0);
      if (used[j]) top = std::max(top, ratio[j]);
    }
    double z = 0.0;
    for (int j = 0; j < worker_joint_count; ++j)
      if (used[j]) z += std::exp((ratio[j] - top) / tau);
    terms_[3] = top + tau * std::log(z);
    WorkerRowJacobian g = WorkerRowJacobian::Zero();
    for (int j = 0; j < worker_joint_count; ++j)
      if (used[j]) g += std::exp((ratio[j] - top) / tau) / z * dratio[j] * d.moment.row(j);
    add_gradient(cr.strength, g);
  }
  f_ = cr.squared_moments * terms_[0] + cr.balance * terms_[1] + cr.total_torque * terms_[2] + cr.strength * terms_[3];
  for (std::size_t k = 0; k < cr.custom.size(); ++k) {
    const double v = custom_term(k, x, scratch_grad_);
    if (!std::isfinite(v)) throw InvalidArgument("custom term '" + cr.custom[k].name + "' returned " + format_number(v));
    terms_[4 + static_cast<Index>(k)] = v;
    f_ += cr.custom[k].weight * v;
    grad_ += cr.custom[k].weight * scratch_grad_;
  }

  // Constraints.
  const auto& k = o.constraints;
  jc_.setZero();
  jh_.setZero();
  WorkerPointJacobian J_hr, J_hl, J_al;
  worker_point_jacobian(model_, s, forearm_r, 1.0, J_hr);
  worker_point_jacobian(model_, s, forearm_l, 1.0, J_hl);
  worker_point_jacobian(model_, s, shank_l, 1.0, J_al);
  Index e = 0, i = 0;
  if (k.feet_on_floor) {
    h_[e] = s.ankle_l.y() - s.ankle_r.y();
    jh_.row(e++).head(worker_segment_count) = J_al.row(1);
  }
  if (k.hands) {
    h_[e] = s.hand_r.y() - task_.hand_height;
    jh_.row(e++).head(worker_segment_count) = J_hr.row(1);
    const Eigen::Vector2d gap = s.hand_l - s.hand_r - task_.left_hand_offset;
    for (int axis = 0; axis < 2; ++axis) {
      h_[e] = gap[axis];
      jh_.row(e++).head(worker_segment_count) = J_hl.row(axis) - J_hr.row(axis);
    }
    if (task_.hand_distance) {
      h_[e] = s.hand_r.x() - s.ankle_r.x() - *task_.hand_distance;
      jh_.row(e++).head(worker_segment_count) = J_hr.row(0);
    }
  }
  if (k.range_of_motion)
    for (const auto& r : k.ranges) {
      const double phi = theta[r.segment] - (r.reference >= 0 ? theta[r.reference] : 0.0) + r.offset;
      c_[i] = r.lower - phi;
      jc_(i, r.segment) = -1.0;
      if (r.reference >= 0) jc_(i, r.reference) = 1.0;
      ++i;
      c_[i] = phi - r.upper;
      jc_(i, r.segment) = 1.0;
      if (r.reference >= 0) jc_(i, r.reference) = -1.0;
      ++i;
    }
  if (k.stability) {
    // Centre of pressure of all the loads on the body but the ground's: p = −M0 / W, M0 their moment about
    // the origin, W the weight they press on the floor (constant).
    const double M = model_.total_mass(), g = o.gravity;
    const double W = M * g - task_.load_r.y() - task_.load_l.y();
    const double M0 = -g * M * s.com.x() + cross2(s.hand_r, task_.load_r) + cross2(s.hand_l, task_.load_l);
    Eigen::Matrix<double, 1, worker_segment_count> dM0 = -g * M * d.com.row(0);
    dM0 += task_.load_r.y() * J_hr.row(0) - task_.load_r.x() * J_hr.row(1);
    dM0 += task_.load_l.y() * J_hl.row(0) - task_.load_l.x() * J_hl.row(1);
    const double p = -M0 / W;
    const Eigen::Matrix<double, 1, worker_segment_count> dp = -dM0 / W;
    const Foot& f = model_.body().foot;
    const double eps = k.stability_smoothing;
    const double hr = s.ankle_r.x() + f.heel_x, hl = s.ankle_l.x() + f.heel_x;
    const double br = s.ankle_r.x() + f.ball_x, bl = s.ankle_l.x() + f.ball_x;
    const double rh = std::sqrt((hr - hl) * (hr - hl) + eps * eps), rb = std::sqrt((br - bl) * (br - bl) + eps * eps);
    const double rear = 0.5 * (hr + hl - rh) + 0.5 * eps, front = 0.5 * (br + bl + rb) - 0.5 * eps;
    const double drear_dhl = 0.5 * (1.0 + (hr - hl) / rh), dfront_dbl = 0.5 * (1.0 - (br - bl) / rb);
    c_[i] = rear + k.stability_margin - p;
    jc_.row(i++).head(worker_segment_count) = drear_dhl * J_al.row(0) - dp;
    c_[i] = p - front + k.stability_margin;
    jc_.row(i++).head(worker_segment_count) = dp - dfront_dbl * J_al.row(0);
  }
  if (k.line_of_sight) {
    WorkerPointJacobian J_eye;
    worker_point_jacobian(model_, s, neck_head, k.eye_fraction, J_eye);
    const Eigen::Vector2d eye = s.proximal.col(neck_head) + k.eye_fraction * (s.distal.col(neck_head) - s.proximal.col(neck_head));
    const Eigen::Vector2d dv = 0.5 * (s.hand_r + s.hand_l) - eye;
    const WorkerPointJacobian J_d = 0.5 * (J_hr + J_hl) - J_eye;
    const double a = theta[neck_head];
    const Eigen::Vector2d u(std::sin(a), -std::cos(a)), nv(std::cos(a), std::sin(a));  // line of sight, its "up"
    const double along = dv.dot(u), up = dv.dot(nv);
    Eigen::Matrix<double, 1, worker_segment_count> d_along = u.transpose() * J_d, d_up = nv.transpose() * J_d;
    d_along[neck_head] += dv.dot(nv);
    d_up[neck_head] -= dv.dot(u);
    const double tu = tan_up_, td = tan_down_;
    c_[i] = up - tu * along;
    jc_.row(i++).head(worker_segment_count) = d_up - tu * d_along;
    c_[i] = -up - td * along;
    jc_.row(i++).head(worker_segment_count) = -d_up - td * d_along;
  }
  for (const auto& c : o.custom_constraints) {
    auto& values = c.equality ? h_ : c_;
    auto& jac = c.equality ? jh_ : jc_;
    Index& row = c.equality ? e : i;
    custom_constraint(c, x, values.segment(row, c.size), jac.middleRows(row, c.size));
    for (int r = 0; r < c.size; ++r)
      if (!std::isfinite(values[row + r]))
        throw InvalidArgument("custom constraint '" + c.name + "' returned " + format_number(values[row + r]));
    row += c.size;
  }
  x_last_ = x;
  evaluated_ = true;
  // Only custom parts skip their derivatives in evaluate_values(): without them, the evaluation is whole.
  with_derivatives_ = want_derivatives_ || (o.criteria.custom.empty() && o.custom_constraints.empty());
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

PostureEvaluation PostureProblem::evaluation() const {
  return PostureEvaluation{f_, grad_, c_, h_, terms_, jc_, jh_, max_violation(), worst_constraint()};
}

}  // namespace manikin::posture
