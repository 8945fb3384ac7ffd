// The thesis's defaults of the posture problem (Dendamrongvit 2002): its joint ranges, segment bounds and
// initial posture, in the engine's angles.
#include "manikin/core/math.hpp"
#include "manikin/posture/posture_problem.hpp"

namespace manikin::posture {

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

}  // namespace manikin::posture
