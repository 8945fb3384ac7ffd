// The thesis's defaults of the posture problem (Dendamrongvit 2002): its joint ranges, segment bounds and
// initial posture, in the engine's angles.
#include "manikin/core/math.hpp"
#include "manikin/posture/posture_problem.hpp"

namespace manikin::posture {

std::vector<JointRange> thesis_joint_ranges() {
  // lower, upper (degrees) of each worker joint angle (worker_joint_angles: right, left, ..., neck)
  static constexpr double limits[][2] = {{29, 153},  {29, 153},  {0, 174}, {0, 174}, {-180, 50}, {-180, 50},
                                         {-240, 10}, {-240, 10}, {0, 180}, {0, 180}, {-70, 30}};
  std::vector<JointRange> out;
  std::size_t i = 0;
  for (const auto& a : worker_joint_angles()) {
    out.push_back({a.name, a.segment, a.reference, a.offset, limits[i][0] * deg, limits[i][1] * deg});
    ++i;
  }
  return out;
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

}  // namespace manikin::posture
