// The NLopt adapter (callbacks over a reduced problem) and one local solve (solve_detail.hpp).
#include "solve_detail.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include "manikin/core/interrupt.hpp"
#include "manikin/core/math.hpp"

namespace manikin::posture::detail {
namespace {

/// The NLopt callbacks: one problem seen through a reduction; exceptions kept for rethrowing after the
/// solve.
struct Callbacks {
  PostureProblem& problem;
  const Reduction& reduced;
  Eigen::VectorXd x;
  std::exception_ptr error;
  int evaluations = 0;
  double scale = 1.0;           // the objective is handed to NLopt divided by this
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
  /// Runs fn; an exception stops NLopt (forced_stop), the deadline marked, any other error kept for
  /// rethrowing.
  template <class F>
  static auto guarded(Callbacks* cb, F&& fn) {
    try {
      return fn();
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
  static double objective(unsigned /*n: reduced.size()*/, const double* ys, double* grad, void* data) {
    auto* cb = static_cast<Callbacks*>(data);
    return guarded(cb, [&] {
      cb->at(ys);
      ++cb->evaluations;
      if (grad) cb->reduced.gather(cb->problem.gradient().data(), 1, grad, cb->scale);
      return cb->problem.objective() / cb->scale;
    });
  }
  static void block(unsigned m, double* result, unsigned n, const double* ys, double* grad, void* data,
                    bool equality) {
    auto* cb = static_cast<Callbacks*>(data);
    guarded(cb, [&] {
      cb->at(ys);
      const auto& p = cb->problem;
      const std::vector<int>& rows = equality ? cb->reduced.equalities : cb->reduced.inequalities;
      const Eigen::VectorXd& values = equality ? p.equalities() : p.inequalities();
      const Eigen::MatrixXd& jacobian = equality ? p.equality_jacobian() : p.inequality_jacobian();
      for (unsigned r = 0; r < m; ++r) {
        const Index k = rows[r];
        result[r] = values[k];
        // NLopt's layout: grad[r * n + j] = ∂c_r/∂y_j (row-major m × n); the Jacobian is column-major.
        if (grad)
          cb->reduced.gather(jacobian.data() + k, jacobian.rows(), grad + static_cast<std::size_t>(r) * n);
      }
    });
  }
  static void inequalities(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) {
    block(m, r, n, x, g, d, false);
  }
  static void equalities(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) {
    block(m, r, n, x, g, d, true);
  }
};

/// One NLopt run on the reduced problem from y (clamped into the bounds), y overwritten by the answer.
nlopt::result run_nlopt(PostureProblem& problem, const Reduction& red, std::vector<double>& y,
                        const SolverOptions& so, Clock::time_point deadline, int max_evaluations,
                        int& evaluations, bool stop_on_broken, bool& broken, bool& timed_out) {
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
  Callbacks cb{problem,        red,   Eigen::VectorXd(problem.size()),
               nullptr,        0,     objective_scale(problem, so),
               stop_on_broken, false, false};
  std::vector<double> lo(red.lower.data(), red.lower.data() + n), hi(red.upper.data(), red.upper.data() + n);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(&Callbacks::objective, &cb);
  if (!red.inequalities.empty())
    opt.add_inequality_mconstraint(&Callbacks::inequalities, &cb,
                                   std::vector<double>(red.inequalities.size(), 1e-10));
  if (!red.equalities.empty())
    opt.add_equality_mconstraint(&Callbacks::equalities, &cb,
                                 std::vector<double>(red.equalities.size(), 1e-10));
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

}  // namespace

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation limit reached";
    case nlopt::MAXTIME_REACHED:
      return "time limit reached";
    case nlopt::ROUNDOFF_LIMITED:
      return "roundoff limited";
    case nlopt::FORCED_STOP:
      return "forced stop";
    case nlopt::INVALID_ARGS:
      return "invalid arguments";
    case nlopt::OUT_OF_MEMORY:
      return "out of memory";
    default:
      return "failure";
  }
}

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

/// A local solve from x0: NLopt on the reduced problem, continued with any deferred row its answer
/// breaks (at most once per row, within the start's evaluation and time budgets).
LocalSolve solve_from(PostureProblem& problem, const Reduction& base, const Eigen::VectorXd& x0,
                      const SolverOptions& so, Clock::time_point deadline, bool random_start,
                      bool on_closures) {
  Reduction red = base;
  const int n = red.size();
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    y[static_cast<std::size_t>(j)] =
        std::clamp(x0[red.representative[static_cast<std::size_t>(j)]], red.lower[j], red.upper[j]);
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
    if (!on_closures && so.closure_steps > 0 && so.max_evaluations > so.closure_steps + 1 &&
        !red.equalities.empty()) {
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
          y[static_cast<std::size_t>(j)] =
              std::clamp(y[static_cast<std::size_t>(j)] + step[j], red.lower[j], red.upper[j]);
      }
    }
    carry_at_y(-deferred_margin);
    for (;;) {
      bool broken = false;  // a random start stopped at an iterate that breaks a deferred row
      // NLopt reads a budget of 0 as "no limit": every run gets at least one evaluation.
      out.status = run_nlopt(problem, red, y, so, deadline, std::max(so.max_evaluations - out.evaluations, 1),
                             out.evaluations, random_start, broken, out.timed_out);
      // The problem still holds the breaking iterate: hand over the rows it breaks, go on from the best
      // point.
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

}  // namespace manikin::posture::detail
