// What NLopt sees of a posture problem: the tied arms and the deferred ranges of motion (solve_detail.hpp).
#include "solve_detail.hpp"

#include <algorithm>
#include <cmath>

#include "manikin/core/math.hpp"

namespace manikin::posture::detail {
namespace {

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
    if (!(span < 2 * pi) || std::max(p.lower()[a], p.lower()[b]) > std::min(p.upper()[a], p.upper()[b]))
      return false;
  }
  return true;
}

}  // namespace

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
  const int left_x = tie ? p.equality_row("left_hand_x") : -1,
            left_y = tie ? p.equality_row("left_hand_y") : -1;
  for (int e = 0; e < p.equality_count(); ++e)
    if (e != left_x && e != left_y) r.equalities.push_back(e);
  // Linear inequality blocks (the ranges of motion, rad) may be deferred; the rest are carried from the
  // start.
  for (const auto& b : p.constraint_blocks())
    if (!b.equality)
      for (int c = b.first; c < b.first + b.rows; ++c)
        (so.defer_ranges && b.linear ? r.deferred : r.inequalities).push_back(c);
  return r;
}

}  // namespace manikin::posture::detail
