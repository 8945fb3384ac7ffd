#include "manikin/posture/predict_posture.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <Eigen/Cholesky>
#include <nlopt.hpp>
#include <tuple>
#include <utility>

#include "manikin/core/check.hpp"
#include "manikin/core/math.hpp"
#include "manikin/core/interrupt.hpp"
#include "manikin/core/parallel.hpp"

namespace manikin::posture {
namespace {

using Clock = std::chrono::steady_clock;

/// What NLopt sees of a PostureProblem: variables y with x = expand(y), and a subset of the rows. Both
/// reductions are exact (the answer is a local solution of the whole problem, checked on all of it):
/// - tied arms: when the hands must coincide and both elbows bend the same way, the two-link inverse
///   kinematics from the common shoulder is unique, so every feasible posture has the left arm equal to
///   the right; the left arm's angles are then the right arm's, and the left hand's two equalities,
///   identically zero, are left out (10 → 8 variables, 5 → 3 equalities on the thesis's tasks);
/// - deferred ranges of motion: a range-of-motion row (linear in x) is handed to NLopt only once it is
///   near (within deferred_margin) or past its limit; a solve whose answer breaks a row it did not
///   carry is continued from there with that row added. SLSQP's subproblem grows with every row it
///   carries, and at the thesis's optima at most 2 of the 18 are active (docs/benchmarks.md).
struct Reduction {
  std::vector<int> of;              // full variable i → reduced variable of[i]
  std::vector<int> representative;  // reduced variable j → one full variable it stands for
  std::vector<int> equalities;      // equality rows handed to NLopt
  std::vector<int> inequalities;    // inequality rows handed to NLopt
  std::vector<int> deferred;        // inequality rows not (yet) handed to NLopt
  Eigen::VectorXd lower, upper;     // bounds of y
  int size() const { return static_cast<int>(representative.size()); }
  void expand(const double* y, Eigen::VectorXd& x) const {
    for (std::size_t i = 0; i < of.size(); ++i) x[static_cast<Index>(i)] = y[of[i]];
  }
  /// out[of[i]] = Σ row[i · stride] / divisor: a gradient or Jacobian row in x mapped to y (size() entries).
  void gather(const double* row, Index stride, double* out, double divisor = 1.0) const {
    std::fill(out, out + size(), 0.0);
    for (std::size_t i = 0; i < of.size(); ++i) out[of[i]] += row[static_cast<Index>(i) * stride] / divisor;
  }
  /// Hands NLopt the deferred rows whose value (c ≤ 0 feasible) is above `above`; true if any.
  bool carry(const Eigen::VectorXd& values, double above) {
    const auto moved = std::stable_partition(deferred.begin(), deferred.end(), [&](int c) { return !(values[c] > above); });
    if (moved == deferred.end()) return false;
    inequalities.insert(inequalities.end(), moved, deferred.end());
    deferred.erase(moved, deferred.end());
    return true;
  }
};

constexpr double deferred_margin = 0.1;  // rad: a range-of-motion row this close to its limit is carried

/// Whether [a, b] lies inside [lo, hi].
bool inside(double a, double b, double lo, double hi) { return a >= lo && b <= hi; }

/// The arms may be tied when the hands coincide and both elbows are confined to the same bend (the
/// relative angle θ_forearm − θ_upper_arm within [0, π] on both sides, or within [−π, 0]), with each
/// arm segment's two bounds spanning less than a turn (so that an angle is fixed by its direction).
bool arms_tie(const PostureProblem& p) {
  const auto& k = p.options().constraints;
  if (!k.hands || !k.range_of_motion || p.task().left_hand_offset != Eigen::Vector2d::Zero()) return false;
  double lo[2] = {-1e300, -1e300}, hi[2] = {1e300, 1e300};
  for (const auto& r : k.ranges)
    for (int s = 0; s < 2; ++s)
      if (r.segment == (s ? forearm_l : forearm_r) && r.reference == (s ? upper_arm_l : upper_arm_r)) {
        lo[s] = std::max(lo[s], r.lower - r.offset);
        hi[s] = std::min(hi[s], r.upper - r.offset);
      }
  const bool flexed = inside(lo[0], hi[0], 0.0, pi) && inside(lo[1], hi[1], 0.0, pi);
  const bool extended = inside(lo[0], hi[0], -pi, 0.0) && inside(lo[1], hi[1], -pi, 0.0);
  if (!flexed && !extended) return false;
  for (auto [a, b] : {std::pair{upper_arm_r, upper_arm_l}, std::pair{forearm_r, forearm_l}}) {
    const double span = std::max(p.upper()[a], p.upper()[b]) - std::min(p.lower()[a], p.lower()[b]);
    if (!(span < 2 * pi) || std::max(p.lower()[a], p.lower()[b]) > std::min(p.upper()[a], p.upper()[b])) return false;
  }
  return true;
}

Reduction reduction(const PostureProblem& p, const SolverOptions& so) {
  Reduction r;
  const int n = p.size();
  const bool tie = so.tie_arms && arms_tie(p);
  r.of.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (tie && (i == upper_arm_l || i == forearm_l)) continue;
    r.of[static_cast<std::size_t>(i)] = r.size();
    r.representative.push_back(i);
  }
  if (tie) {
    r.of[upper_arm_l] = r.of[upper_arm_r];
    r.of[forearm_l] = r.of[forearm_r];
  }
  r.lower.setConstant(r.size(), -HUGE_VAL);
  r.upper.setConstant(r.size(), HUGE_VAL);
  for (int i = 0; i < n; ++i) {
    const int j = r.of[static_cast<std::size_t>(i)];
    r.lower[j] = std::max(r.lower[j], p.lower()[i]);
    r.upper[j] = std::min(r.upper[j], p.upper()[i]);
  }
  for (int e = 0; e < p.equality_count(); ++e)
    if (!tie || (e != p.left_hand_row() && e != p.left_hand_row() + 1)) r.equalities.push_back(e);
  for (int c = 0; c < p.inequality_count(); ++c)
    (so.defer_ranges && c < p.range_of_motion_rows() ? r.deferred : r.inequalities).push_back(c);
  return r;
}

/// The NLopt callbacks: one problem seen through a reduction; exceptions kept for rethrowing after the
/// solve.
struct Callbacks {
  PostureProblem& problem;
  const Reduction& reduced;
  Eigen::VectorXd x;
  std::exception_ptr error;
  int evaluations = 0;
  double scale = 1.0;  // the objective is handed to NLopt divided by this
  bool stop_on_broken = false;  // stop at an iterate that breaks a deferred row by more than deferred_margin
  bool deferred_broken = false;
  bool timed_out = false;  // the problem's deadline (max_time) stopped the solve

  void at(const double* ys) {
    // Ctrl-C is checked before every evaluation, and the problem checks its deadline (max_time) there
    // and between the calls of a custom term's central differences, so that a slow (Python) term cannot
    // carry a solve far past max_time.
    check_interrupt();
    reduced.expand(ys, x);
    // SLSQP can step to a non-finite point from a degenerate subproblem: that ends this local solve (a
    // failed start), not the prediction.
    if (!x.allFinite()) throw nlopt::forced_stop();
    problem.evaluate(x);
    if (stop_on_broken)
      for (int c : reduced.deferred)
        if (problem.inequalities()[c] > deferred_margin) {
          deferred_broken = true;
          throw nlopt::forced_stop();
        }
  }
  static double objective(unsigned /*n: reduced.size()*/, const double* ys, double* grad, void* data) {
    auto* cb = static_cast<Callbacks*>(data);
    try {
      cb->at(ys);
      ++cb->evaluations;
      if (grad) cb->reduced.gather(cb->problem.gradient().data(), 1, grad, cb->scale);
      return cb->problem.objective() / cb->scale;
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (const DeadlineReached&) {
      cb->timed_out = true;
      throw nlopt::forced_stop();
    } catch (...) {
      cb->error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }
  static void block(unsigned m, double* result, unsigned n, const double* ys, double* grad, void* data, bool equality) {
    auto* cb = static_cast<Callbacks*>(data);
    try {
      cb->at(ys);
      const auto& p = cb->problem;
      const std::vector<int>& rows = equality ? cb->reduced.equalities : cb->reduced.inequalities;
      const Eigen::VectorXd& values = equality ? p.equalities() : p.inequalities();
      const Eigen::MatrixXd& jacobian = equality ? p.equality_jacobian() : p.inequality_jacobian();
      for (unsigned r = 0; r < m; ++r) {
        const Index k = rows[r];
        result[r] = values[k];
        // NLopt's layout: grad[r * n + j] = ∂c_r/∂y_j (row-major m × n); the Jacobian is column-major.
        if (grad) cb->reduced.gather(jacobian.data() + k, jacobian.rows(), grad + static_cast<std::size_t>(r) * n);
      }
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (const DeadlineReached&) {
      cb->timed_out = true;
      throw nlopt::forced_stop();
    } catch (...) {
      cb->error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }
  static void inequalities(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) { block(m, r, n, x, g, d, false); }
  static void equalities(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) { block(m, r, n, x, g, d, true); }
};

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation limit reached";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "forced stop";
    case nlopt::INVALID_ARGS: return "invalid arguments";
    case nlopt::OUT_OF_MEMORY: return "out of memory";
    default: return "failure";
  }
}

struct LocalSolve {
  Eigen::VectorXd x;
  double objective = 0.0, violation = 0.0;
  nlopt::result status = nlopt::FAILURE;
  int evaluations = 0;
  bool timed_out = false;  // the deadline stopped this solve before NLopt's own tests did
};

/// The automatic objective scale: the square of a tenth of the body's weight times its height, so that
/// the objective of a typical posture is of order 1 (SLSQP's steps and stopping tests are scale
/// sensitive).
double objective_scale(const PostureProblem& problem, const SolverOptions& so) {
  if (so.objective_scale > 0) return so.objective_scale;
  const auto& b = problem.model().body();
  const double height = b.shank.length + b.thigh.length + b.torso.length + b.neck_head.length;
  const double w = 0.1 * problem.model().total_mass() * problem.options().gravity * height;
  return std::max(w * w, 1e-12);
}

/// One NLopt run on the reduced problem from y (clamped into the bounds), y overwritten by the answer.
nlopt::result run_nlopt(PostureProblem& problem, const Reduction& red, std::vector<double>& y, const SolverOptions& so,
                        Clock::time_point deadline, int max_evaluations, int& evaluations, bool stop_on_broken,
                        bool& broken, bool& timed_out) {
  const unsigned n = static_cast<unsigned>(red.size());
  const nlopt::algorithm algo = so.algorithm == PostureAlgorithm::slsqp ? nlopt::LD_SLSQP : nlopt::AUGLAG;
  nlopt::opt opt(algo, n);
  if (so.algorithm == PostureAlgorithm::auglag_lbfgs) {
    nlopt::opt local(nlopt::LD_LBFGS, n);
    local.set_ftol_rel(so.ftol_rel);
    local.set_xtol_rel(so.xtol_rel);
    local.set_maxeval(max_evaluations);
    opt.set_local_optimizer(local);
  }
  Callbacks cb{problem, red, Eigen::VectorXd(problem.size()), nullptr, 0, objective_scale(problem, so), stop_on_broken, false,
               false};
  std::vector<double> lo(red.lower.data(), red.lower.data() + n), hi(red.upper.data(), red.upper.data() + n);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(&Callbacks::objective, &cb);
  if (!red.inequalities.empty())
    opt.add_inequality_mconstraint(&Callbacks::inequalities, &cb, std::vector<double>(red.inequalities.size(), 1e-10));
  if (!red.equalities.empty())
    opt.add_equality_mconstraint(&Callbacks::equalities, &cb, std::vector<double>(red.equalities.size(), 1e-10));
  opt.set_ftol_rel(so.ftol_rel);
  opt.set_xtol_rel(so.xtol_rel);
  opt.set_maxeval(max_evaluations);
  // NLopt's own clock as a second guard (0 would mean no limit); the callbacks check the deadline.
  opt.set_maxtime(std::max(std::chrono::duration<double>(deadline - Clock::now()).count(), 1e-3));
  for (unsigned j = 0; j < n; ++j) y[j] = std::clamp(y[j], lo[j], hi[j]);
  double f = 0.0;
  nlopt::result status = nlopt::FAILURE;
  try {
    status = opt.optimize(y, f);
  } catch (const nlopt::roundoff_limited&) {
    status = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    status = nlopt::FORCED_STOP;
  } catch (const std::runtime_error&) {
    status = nlopt::FAILURE;
  }
  if (cb.error) std::rethrow_exception(cb.error);
  evaluations += cb.evaluations;
  broken = cb.deferred_broken;
  if (cb.timed_out || status == nlopt::MAXTIME_REACHED) timed_out = true;
  return status;
}

/// A local solve from x0: NLopt on the reduced problem, continued with any deferred row its answer
/// breaks (at most once per row, within the start's evaluation and time budgets).
LocalSolve solve_from(PostureProblem& problem, const Reduction& base, const Eigen::VectorXd& x0, const SolverOptions& so,
                      Clock::time_point deadline, bool random_start = false, bool on_closures = false) {
  Reduction red = base;
  const int n = red.size();
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) y[static_cast<std::size_t>(j)] = std::clamp(x0[red.representative[static_cast<std::size_t>(j)]], red.lower[j], red.upper[j]);
  Eigen::VectorXd x(problem.size());
  auto carry_at_y = [&](double above) {  // the deferred rows above `above` at y
    red.expand(y.data(), x);
    if (!x.allFinite()) return false;
    problem.evaluate(x);
    return red.carry(problem.inequalities(), above);
  };
  LocalSolve out;
  problem.set_deadline(deadline);
  try {
  // Minimum-norm Gauss–Newton steps toward the equalities (the closures) before SLSQP, kept while they
  // reduce |h|: a start near the closures needs fewer SLSQP iterations (docs/benchmarks.md).
  // They use at most closure_steps + 1 evaluations, and leave NLopt at least one.
  if (!on_closures && so.closure_steps > 0 && so.max_evaluations > so.closure_steps + 1 && !red.equalities.empty()) {
    const Index meq = static_cast<Index>(red.equalities.size());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(meq, n);
    Eigen::VectorXd h(meq), step(n);
    std::vector<double> previous = y;
    double norm_before = HUGE_VAL;
    for (int k = 0;; ++k) {
      red.expand(y.data(), x);
      problem.evaluate(x);
      ++out.evaluations;
      for (Index r = 0; r < meq; ++r) {
        const Index e = red.equalities[static_cast<std::size_t>(r)];
        h[r] = problem.equalities()[e];
        const Eigen::MatrixXd& jh = problem.equality_jacobian();
        red.gather(jh.data() + e, jh.rows(), jacobian.row(r).data());
      }
      const double norm = h.norm();
      if (!(norm < norm_before)) {  // no progress (or not finite): back to the last point
        y = previous;
        break;
      }
      if (k == so.closure_steps || norm < 1e-12) break;
      norm_before = norm;
      step = -jacobian.transpose() * (jacobian * jacobian.transpose()).ldlt().solve(h);
      if (!step.allFinite()) break;
      previous = y;
      for (int j = 0; j < n; ++j)
        y[static_cast<std::size_t>(j)] = std::clamp(y[static_cast<std::size_t>(j)] + step[j], red.lower[j], red.upper[j]);
    }
  }
  carry_at_y(-deferred_margin);
  for (;;) {
    bool broken = false;  // a random start stopped at an iterate that breaks a deferred row
    // NLopt reads a budget of 0 as "no limit": every run gets at least one evaluation.
    out.status = run_nlopt(problem, red, y, so, deadline, std::max(so.max_evaluations - out.evaluations, 1),
                           out.evaluations, random_start, broken, out.timed_out);
    // The problem still holds the breaking iterate: hand over the rows it breaks, go on from the best point.
    if (broken) red.carry(problem.inequalities(), 1e-10);
    if ((out.status == nlopt::FORCED_STOP && !broken) || out.status == nlopt::MAXTIME_REACHED ||
        out.evaluations >= so.max_evaluations || Clock::now() >= deadline)
      break;
    if (!broken && !carry_at_y(1e-10)) break;  // the answer breaks no deferred row: done
  }
  } catch (const DeadlineReached&) {
    out.timed_out = true;  // y holds the last point accepted
  }
  problem.set_deadline(Clock::time_point::max());
  out.x.resize(problem.size());
  red.expand(y.data(), out.x);
  if (!out.x.allFinite()) out.x = x0;
  problem.evaluate_values(out.x);
  out.objective = problem.objective();
  out.violation = problem.max_violation();
  return out;
}

/// Why the best posture found is infeasible: every group of constraints it violates beyond `tol`, the
/// physical causes first (tipping, then the hands' reach, the feet, the line of sight, the ranges of
/// motion), each with its largest violation (m, or rad for the ranges).
std::string describe(const PostureProblem& p, double tol) {
  struct Group {
    const char* prefix;
    double worst = 0.0;
    std::string name;
  };
  std::array<Group, 6> groups{{{"stability"}, {"hand"}, {"feet_on_floor"}, {"line_of_sight"}, {"range_of_motion"}, {""}}};
  auto add = [&](const std::string& name, double v) {
    for (auto& g : groups)
      if (name.rfind(g.prefix, 0) == 0 || (g.prefix == std::string("hand") && name.rfind("left_hand", 0) == 0)) {
        if (v > g.worst) g.worst = v, g.name = name;
        return;
      }
  };
  for (Index i = 0; i < p.inequalities().size(); ++i) add(p.inequality_names()[static_cast<std::size_t>(i)], p.inequalities()[i]);
  for (Index i = 0; i < p.equalities().size(); ++i) add(p.equality_names()[static_cast<std::size_t>(i)], std::abs(p.equalities()[i]));
  std::string out;
  char buf[256];
  for (const auto& g : groups) {
    if (g.worst <= tol) continue;
    const std::string prefix(g.prefix);
    if (prefix == "stability")
      std::snprintf(buf, sizeof buf, "tips over %s: the centre of pressure stays %.3g m outside the base of support",
                    g.name == "stability.backward" ? "backward" : "forward", g.worst);
    else if (prefix == "hand")
      std::snprintf(buf, sizeof buf, "out of reach: the hands cannot be placed at the task's position (closest miss %.3g m, %s)",
                    g.worst, g.name.c_str());
    else if (prefix == "feet_on_floor")
      std::snprintf(buf, sizeof buf, "the feet cannot both stay on the floor (%.3g m off)", g.worst);
    else if (prefix == "line_of_sight")
      std::snprintf(buf, sizeof buf, "no line of sight: the hands stay %.3g m outside the visual cone (%s)", g.worst,
                    g.name.c_str());
    else if (prefix == "range_of_motion")
      std::snprintf(buf, sizeof buf, "no posture within the ranges of motion (%s, by %.3g rad)", g.name.c_str(), g.worst);
    else
      std::snprintf(buf, sizeof buf, "most violated: %s, by %.3g", g.name.c_str(), g.worst);
    out += out.empty() ? std::string(buf) : "; also " + std::string(buf);
  }
  return out.empty() ? "no feasible posture found (the bounds are violated by " + format_number(p.max_violation()) + ")"
                     : out;
}

void fill(PostureResult& r, const PostureProblem& p) {
  const auto& s = p.statics();
  r.objective = p.objective();
  r.terms = p.terms();
  r.term_names = p.term_names();
  r.max_violation = p.max_violation();
  r.worst_constraint = p.worst_constraint();
  r.moment = s.moment;
  r.force = s.force;
  r.proximal = s.proximal.leftCols(worker_segment_count);
  r.distal = s.distal.leftCols(worker_segment_count);
  r.heel_ball << s.heel_moment_r, s.ball_moment_r, s.heel_moment_l, s.ball_moment_l;
  r.com = s.com;
  r.cop = s.cop;
  r.hand_r = s.hand_r;
  r.hand_l = s.hand_l;
  r.ankle_l = s.ankle_l;
  r.hip = s.hip;
  r.reaction_r = s.reaction_r;
  r.reaction_l = s.reaction_l;
  r.split = s.split;
  const Foot& f = p.model().body().foot;
  const double rear = std::min(s.ankle_r.x(), s.ankle_l.x()) + f.heel_x;
  const double front = std::max(s.ankle_r.x(), s.ankle_l.x()) + f.ball_x;
  r.balance_margin = std::min(s.cop.x() - rear, front - s.cop.x());
}

/// Answers that need no solve: a hand too high or too far for the body, loads that lift the worker.
bool precheck(const PostureProblem& p, PostureResult& r) {
  const auto& b = p.model().body();
  const auto& t = p.task();
  const auto& o = p.options();
  char buf[256];
  const double arm = b.upper_arm.length + b.forearm.length;
  const double top = p.ankle_height() + b.shank.length + b.thigh.length + b.shoulder_attach * b.torso.length + arm;
  if (o.constraints.hands) {
    const double highest = std::max(t.hand_height, t.hand_height + t.left_hand_offset.y());
    if (highest > top) {
      std::snprintf(buf, sizeof buf, "out of reach: a hand at %.3f m is above the highest the body reaches (%.3f m)",
                    highest, top);
      r.reason = buf;
      return true;
    }
    if (t.left_hand_offset.norm() > 2 * arm) {
      std::snprintf(buf, sizeof buf, "out of reach: the hands are %.3f m apart; the arms span at most %.3f m",
                    t.left_hand_offset.norm(), 2 * arm);
      r.reason = buf;
      return true;
    }
  }
  const double W = p.model().total_mass() * o.gravity - t.load_r.y() - t.load_l.y();
  if (o.constraints.stability && !(W > 0)) {
    std::snprintf(buf, sizeof buf, "the hand loads (%.1f N upward in all) lift the worker off the floor (weight %.1f N)",
                  t.load_r.y() + t.load_l.y(), p.model().total_mass() * o.gravity);
    r.reason = buf;
    return true;
  }
  return false;
}

void check_solver(const SolverOptions& so, const PostureProblem& p) {
  if (so.starts < 1 || so.starts > max_starts)
    throw InvalidArgument("starts is " + std::to_string(so.starts) + "; it must be in [1, " + std::to_string(max_starts) + "]");
  if (so.max_evaluations < 1 || so.max_evaluations > max_evaluations_limit)
    throw InvalidArgument("max_evaluations is " + std::to_string(so.max_evaluations) + "; it must be in [1, " +
                          std::to_string(max_evaluations_limit) + "]");
  check_positive(so.max_time, "max_time");
  if (so.max_time > max_time_limit)
    throw InvalidArgument("max_time is " + format_number(so.max_time) + " s; it must be at most " +
                          format_number(max_time_limit) + " s");
  check_positive(so.ftol_rel, "ftol_rel");
  check_positive(so.xtol_rel, "xtol_rel");
  if (so.closure_steps < 0 || so.closure_steps > 100)
    throw InvalidArgument("closure_steps is " + std::to_string(so.closure_steps) + "; it must be in [0, 100]");
  check_positive(so.feasibility_tolerance, "feasibility_tolerance");
  check_positive(so.same_optimum, "same_optimum");
  check_positive(so.best_tolerance, "best_tolerance");
  check_finite(so.objective_scale, "objective_scale");
  if (so.objective_scale < 0) throw InvalidArgument("objective_scale is " + format_number(so.objective_scale) + "; it must be >= 0 (0: automatic)");
  if (so.initial.size() != 0) {
    if (so.initial.size() != p.size())
      throw InvalidArgument("initial has " + std::to_string(so.initial.size()) + " entries; the problem has " +
                            std::to_string(p.size()) + " variables");
    for (Index i = 0; i < so.initial.size(); ++i)
      if (!std::isfinite(so.initial[i])) throw InvalidArgument("initial[" + std::to_string(i) + "] is " + format_number(so.initial[i]));
  }
}

/// Absolute angles (a1, a2) of a two-link chain from base b to target t (lengths l1, l2) whose second link
/// turns from the first by an angle of sign `bend` (+1: counter-clockwise, 0…π; −1: clockwise). A target
/// out of reach gets the chain stretched toward it.
std::pair<double, double> two_link(const Eigen::Vector2d& b, const Eigen::Vector2d& t, double l1, double l2, int bend) {
  const Eigen::Vector2d d = t - b;
  const double r = d.norm(), phi = std::atan2(d.y(), d.x());
  const double c = std::clamp((l1 * l1 + r * r - l2 * l2) / (2 * l1 * std::max(r, 1e-12)), -1.0, 1.0);
  const double a1 = phi - bend * std::acos(c);
  const Eigen::Vector2d w = t - b - l1 * Eigen::Vector2d(std::cos(a1), std::sin(a1));
  return {a1, w.norm() > 1e-12 ? std::atan2(w.y(), w.x()) : a1};
}

/// A random start put on the closures: the arms reach for the hands' positions (the right hand's x kept
/// when the hand distance is free) with the elbows bent the anatomical way, the left leg reaches from the
/// hip to the floor at its ankle's x with the knee bent the anatomical way; then clamped into the bounds.
/// Starts that satisfy the equalities converge in fewer SLSQP iterations (docs/benchmarks.md).
void project_start(PostureProblem& problem, Eigen::VectorXd& x) {
  problem.evaluate_values(x);
  const WorkerStatics& s = problem.statics();
  const WorkerBody& b = problem.model().body();
  const PostureTask& task = problem.task();
  const Eigen::Vector2d hand_r(task.hand_distance ? *task.hand_distance : s.hand_r.x(), task.hand_height);
  const Eigen::Vector2d hand_l = hand_r + task.left_hand_offset;
  const double lu = b.upper_arm.length, lf = b.forearm.length;
  std::tie(x[upper_arm_r], x[forearm_r]) = two_link(s.proximal.col(upper_arm_r), hand_r, lu, lf, +1);
  std::tie(x[upper_arm_l], x[forearm_l]) = two_link(s.proximal.col(upper_arm_l), hand_l, lu, lf, +1);
  // The left leg from the hip down: thigh (hip → knee) then shank (knee → ankle), θ_thigh − θ_shank ≥ 0.
  const Eigen::Vector2d ankle_l(s.ankle_l.x(), s.ankle_r.y());
  std::tie(x[thigh_l], x[shank_l]) = two_link(s.hip, ankle_l, b.thigh.length, b.shank.length, -1);
  for (int i : {upper_arm_r, forearm_r, upper_arm_l, forearm_l, thigh_l, shank_l})
    x[i] = std::clamp(x[i], problem.lower()[i], problem.upper()[i]);
}

/// splitmix64 → uniform doubles in [0, 1): the starts' generator, the same on every platform.
class StartGenerator {
 public:
  explicit StartGenerator(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

}  // namespace

PostureResult predict_posture(const WorkerModel& model, const PostureTask& task, const PostureOptions& options,
                              const SolverOptions& so) {
  const auto t0 = Clock::now();
  PostureProblem problem(model, task, options);
  check_solver(so, problem);
  PostureResult r;
  if (precheck(problem, r)) {
    r.x = so.initial.size() ? so.initial : problem.initial();
    problem.evaluate_values(r.x);
    fill(r, problem);
    r.theta = r.x.head(worker_segment_count);
    r.status = "not solved";
    r.solve_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  StartGenerator rng(so.seed);
  const Index n = problem.size();
  const Reduction reduced = reduction(problem, so);
  r.solver_variables = reduced.size();
  std::vector<LocalSolve> solves;
  solves.reserve(static_cast<std::size_t>(so.starts));
  Eigen::VectorXd x0(n);
  const Clock::time_point deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(so.max_time));
  bool timed_out = false;
  const bool project = so.project_starts && options.constraints.hands && options.constraints.feet_on_floor;
  for (int start = 0; start < so.starts; ++start) {
    if (start == 0) {
      x0 = so.initial.size() ? so.initial : problem.initial();
    } else {
      for (Index i = 0; i < n; ++i) {
        const double lo = std::max(problem.lower()[i], -10.0), hi = std::min(problem.upper()[i], 10.0);
        x0[i] = lo + (hi - lo) * rng.uniform();
      }
      if (project) project_start(problem, x0);
    }
    // The first start always runs (with at least one evaluation), so that there is an answer; later
    // ones only within max_time.
    if (start > 0) check_interrupt();
    if (start > 0 && Clock::now() >= deadline) {
      timed_out = true;
      break;
    }
    solves.push_back(solve_from(problem, reduced, x0, so, std::max(deadline, Clock::now() + std::chrono::milliseconds(1)),
                                start > 0, start > 0 && project));
    r.evaluations += solves.back().evaluations;
    timed_out = timed_out || solves.back().timed_out;
    // SLSQP can stop on a small objective change while a constraint is still off by a little (seen at
    // 1e-6 to 1e-4 m from starts put on the closures): one more solve from there finishes the job.
    LocalSolve& last = solves.back();
    if (last.violation > so.feasibility_tolerance && last.violation < 1e-2) {
      if (Clock::now() < deadline) {
        LocalSolve again = solve_from(problem, reduced, last.x, so, deadline);
        r.evaluations += again.evaluations;
        timed_out = timed_out || again.timed_out;
        if (again.violation < last.violation) {
          again.evaluations += last.evaluations;
          last = again;
        }
      }
    }
  }
  r.starts = static_cast<int>(solves.size());
  // The best feasible local solution, else the least violating one.
  const double tol = so.feasibility_tolerance;
  std::size_t best = 0;
  for (std::size_t k = 1; k < solves.size(); ++k) {
    const auto &a = solves[k], &b = solves[best];
    const bool fa = a.violation <= tol, fb = b.violation <= tol;
    if ((fa && !fb) || (fa && fb && a.objective < b.objective) || (!fa && !fb && a.violation < b.violation)) best = k;
  }
  const LocalSolve& w = solves[best];
  problem.evaluate_values(w.x);
  fill(r, problem);
  r.x = w.x;
  r.theta = w.x.head(worker_segment_count);
  r.status = status_name(w.status);
  r.success = w.violation <= tol;
  // Distinct optima among the feasible solutions, and the starts that reached the best.
  std::vector<const LocalSolve*> optima;
  for (const auto& s : solves) {
    if (s.violation > tol) continue;
    ++r.starts_feasible;
    if (s.objective <= w.objective + so.best_tolerance * std::abs(w.objective) + 1e-12) ++r.n_starts_at_best;
    const bool known = std::any_of(optima.begin(), optima.end(), [&](const LocalSolve* o) {
      return (o->x.head(worker_segment_count) - s.x.head(worker_segment_count)).cwiseAbs().maxCoeff() < so.same_optimum;
    });
    if (!known) optima.push_back(&s);
  }
  r.n_local_optima = static_cast<int>(optima.size());
  r.time_limited = timed_out;
  const std::string cut = "time limit (max_time " + format_number(so.max_time) + " s) reached after " +
                          std::to_string(r.starts) + " of " + std::to_string(so.starts) + " starts";
  if (!r.success) {
    r.reason = describe(problem, tol);
    if (timed_out) r.reason += " (" + cut + ")";
  } else if (timed_out) {
    r.reason = cut + ": the multistart is incomplete, so the answer may differ from an untimed run";
  }
  if (!std::isfinite(r.objective) || !r.moment.allFinite() || !r.com.allFinite())
    throw InvalidArgument("the computed objective or moments are not finite (objective " + format_number(r.objective) +
                          "): the weights, gravity, loads or body are too large for double precision (overflow)");
  r.solve_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

std::vector<PostureResult> predict_postures(const WorkerModel& model, const std::vector<PostureTask>& tasks,
                                            const PostureOptions& options, const SolverOptions& solver, int threads,
                                            bool warm_start, int block) {
  if (tasks.empty()) throw InvalidArgument("tasks is empty; give at least one task");
  check_threads(threads);
  if (block < 1 || block > 1000000) throw InvalidArgument("block is " + std::to_string(block) + "; it must be in [1, 1000000]");
  // Validate every task before any work starts (a bad task anywhere fails the call at once).
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    try {
      PostureProblem check(model, tasks[k], options);
      check_solver(solver, check);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("tasks[" + std::to_string(k) + "]: " + e.what());
    }
  }
  std::vector<PostureResult> results(tasks.size());
  // Blocks only tie tasks together for warm starts; without them every task is its own block, which
  // balances the threads best.
  if (!warm_start) block = 1;
  const std::size_t blocks = (tasks.size() + static_cast<std::size_t>(block) - 1) / static_cast<std::size_t>(block);
  parallel_for(blocks, threads, [&](std::size_t b) {
    SolverOptions so = solver;
    const std::size_t begin = b * static_cast<std::size_t>(block);
    const std::size_t end = std::min(tasks.size(), begin + static_cast<std::size_t>(block));
    for (std::size_t k = begin; k < end; ++k) {
      if (warm_start && k > begin) so.initial = results[k - 1].x;
      results[k] = predict_posture(model, tasks[k], options, so);
    }
  });
  return results;
}

}  // namespace manikin::posture
