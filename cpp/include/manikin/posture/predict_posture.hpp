#pragma once
/// @file
/// predict_posture: solves a PostureProblem with NLopt (C++ API) from one or many seeded starts;
/// predict_postures: many tasks across threads, optionally warm-started from the previous task.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "manikin/posture/posture_problem.hpp"

namespace manikin::posture {

/// NLopt algorithms offered for the local solve (both use the analytic gradients).
enum class PostureAlgorithm {
  slsqp,        ///< NLOPT_LD_SLSQP: sequential quadratic programming (the default: measured fastest)
  auglag_lbfgs  ///< NLOPT_AUGLAG with NLOPT_LD_LBFGS as the subsidiary solver
};

/// Upper bounds of the solver's counts and clock (a larger value is a mistake: it cannot finish).
constexpr int max_starts = 1000000;
constexpr int max_evaluations_limit = 100000000;
constexpr double max_time_limit = 1e7;  ///< s (116 days)

struct SolverOptions {
  PostureAlgorithm algorithm = PostureAlgorithm::slsqp;
  int starts = 1;          ///< local solves: the initial point, then starts − 1 seeded uniform draws in the bounds (≤ max_starts)
  std::uint64_t seed = 0;  ///< same seed, same starts, same answer (splitmix64; independent of the platform)
  Eigen::VectorXd initial; ///< the first start (problem variables); empty: the thesis's INIT posture
  int max_evaluations = 3000;    ///< per start (≤ max_evaluations_limit)
  /// s, per task over all starts (> 0, ≤ max_time_limit): checked before every evaluation, so a solve
  /// ends within max_time plus one evaluation; the first start always runs (at least one evaluation).
  double max_time = 30.0;
  /// NLopt's relative stopping tolerances on the objective and the variables. At 1e-10 / 1e-8 the
  /// thesis's 24 tasks land within 3.4e-6 rad and 1e-10 (relative objective) of a solve at 1e-14 / 1e-13
  /// (docs/benchmarks.md).
  double ftol_rel = 1e-8, xtol_rel = 1e-6;
  /// The objective is divided by this for NLopt; 0: automatic, (0.1 × body weight × height)², N²·m².
  double objective_scale = 0.0;
  double feasibility_tolerance = 1e-6;  ///< max constraint violation (m, rad) of a feasible posture
  double same_optimum = 0.5 * 3.14159265358979323846 / 180.0;  ///< rad: two optima closer than this in every angle are one
  double best_tolerance = 1e-3;  ///< relative: starts within 0.1 % of the best objective "reach the best"
  /// Put each random start on the hand and feet closures (arms and left leg by two-link inverse
  /// kinematics, the anatomical bend) before its solve; only with the hands and feet constraints on.
  bool project_starts = true;
  /// Exact reductions of what NLopt is handed (the answer is checked on the whole problem):
  /// - tie_arms: the left arm's angles are the right arm's when the hands coincide and both elbows bend
  ///   the same way (the arms' inverse kinematics from the common shoulder is then unique, so every
  ///   feasible posture has equal arms): 8 variables and 3 equalities instead of 10 and 5 (a start's
  ///   left arm is then replaced by its right arm);
  /// - defer_ranges: a range-of-motion row is handed to NLopt only once it is within 0.1 rad of its
  ///   limit or broken; a solve whose answer breaks a row it did not carry continues from there with it
  ///   (a random start stops as soon as an iterate breaks one by more than 0.1 rad).
  /// Fewer variables and rows make each SLSQP iteration cheaper (docs/benchmarks.md).
  bool tie_arms = true;
  bool defer_ranges = true;
  /// Minimum-norm Gauss–Newton steps toward the equality constraints (the closures) before a local
  /// solve, each kept only if it brings them closer (0: none); not for random starts already put on
  /// the closures by project_starts.
  int closure_steps = 2;
};

/// The answer for one task. Positions in the right ankle's frame (x = 0 at the right ankle, y = 0 the
/// floor), m; moments N·m; angles rad.
struct PostureResult {
  bool success = false;
  /// Why not, when !success; on success "" unless time_limited (then what the time limit cut short).
  std::string reason;
  /// max_time stopped a local solve or skipped starts: the same seed may give another answer untimed.
  bool time_limited = false;
  std::string status;  ///< NLopt's result of the best start
  Eigen::VectorXd x, theta;
  double split = 0.5, objective = 0.0, max_violation = 0.0;
  std::string worst_constraint;  ///< the most violated constraint of the returned posture ("" if none)
  Eigen::VectorXd terms;
  std::vector<std::string> term_names;
  Eigen::Matrix<double, worker_joint_count, 1> moment = Eigen::Matrix<double, worker_joint_count, 1>::Zero();
  Eigen::Matrix<double, 2, worker_joint_count> force = Eigen::Matrix<double, 2, worker_joint_count>::Zero();
  Eigen::Matrix<double, 2, worker_segment_count> proximal, distal;
  Eigen::Vector4d heel_ball = Eigen::Vector4d::Zero();  ///< heel_r, ball_r, heel_l, ball_l moments
  Eigen::Vector2d com = Eigen::Vector2d::Zero(), cop = Eigen::Vector2d::Zero(), hand_r = Eigen::Vector2d::Zero(),
                  hand_l = Eigen::Vector2d::Zero(), ankle_l = Eigen::Vector2d::Zero(), hip = Eigen::Vector2d::Zero();
  Eigen::Vector2d reaction_r = Eigen::Vector2d::Zero(), reaction_l = Eigen::Vector2d::Zero();
  /// Distance (m) of the centre of pressure from the nearer end of the base of support (rear heel, front
  /// ball); negative when outside.
  double balance_margin = 0.0;
  int evaluations = 0, starts = 0, starts_feasible = 0, n_starts_at_best = 0, n_local_optima = 0;
  int solver_variables = 0;  ///< variables NLopt solved for (the problem's, less the tied arm's two; 0: no solve)
  double solve_time_s = 0.0;
};

/// Solves one task. Throws InvalidArgument for malformed input; an infeasible task is a result with
/// success = false and the reason (out of reach, tips over, no line of sight, ...).
PostureResult predict_posture(const WorkerModel& model, const PostureTask& task, const PostureOptions& options = {},
                              const SolverOptions& solver = {});

/// Solves many tasks on `threads` threads (≥ 1). With warm_start, each task's first start is the previous
/// task's answer within blocks of `block` consecutive tasks (so results do not depend on `threads`).
std::vector<PostureResult> predict_postures(const WorkerModel& model, const std::vector<PostureTask>& tasks,
                                            const PostureOptions& options = {}, const SolverOptions& solver = {},
                                            int threads = 1, bool warm_start = false, int block = 16);

/// splitmix64 → uniform doubles in [0, 1): the starts' generator, the same on every platform.
class StartGenerator {
 public:
  explicit StartGenerator(std::uint64_t seed) : state_(seed) {}
  double uniform();

 private:
  std::uint64_t state_;
};

}  // namespace manikin::posture
