// The starts: projection of a random start onto the hand and feet closures (solve_detail.hpp).
#include "solve_detail.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "manikin/core/math.hpp"

namespace manikin::posture::detail {
namespace {

/// Absolute angles (a1, a2) of a two-link chain from base b to target t (lengths l1, l2) whose second link
/// turns from the first by an angle of sign `bend` (+1: counter-clockwise, 0…π; −1: clockwise). A target
/// out of reach gets the chain stretched toward it.
std::pair<double, double> two_link(const Eigen::Vector2d& b, const Eigen::Vector2d& t, double l1, double l2,
                                   int bend) {
  const Eigen::Vector2d d = t - b;
  const double r = d.norm(), phi = std::atan2(d.y(), d.x());
  const double c = std::clamp((l1 * l1 + r * r - l2 * l2) / (2 * l1 * std::max(r, 1e-12)), -1.0, 1.0);
  const double a1 = phi - bend * std::acos(c);
  const Eigen::Vector2d w = t - b - l1 * Eigen::Vector2d(std::cos(a1), std::sin(a1));
  return {a1, w.norm() > 1e-12 ? std::atan2(w.y(), w.x()) : a1};
}

}  // namespace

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

}  // namespace manikin::posture::detail
