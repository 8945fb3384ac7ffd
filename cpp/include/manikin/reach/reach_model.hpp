#pragma once
/// @file
/// The seated upper body of Jung & Lim's reach model: a 3-D chain of homogeneous transforms from the hip
/// joint (the fixed reference point) to the tip of the hand, with a two-segment trunk (pelvis link hip →
/// L5/S1, lumbar-thoracic link L5/S1 → sternum) or the one-segment comparison trunk (hip → sternum).
///
/// Frame (the paper's): X to the worker's right, Y forward, Z up, origin at the hip joint (the midpoint of
/// the two hip joint centres), m. A left-hand reach is the mirror image (X → −X) of a right-hand one.
///
/// The ten degrees of freedom, rad, in this order (ReachJoint):
///   PF, PB   pelvis link flexion (forward +) and lateral bending (toward the reaching side +), absolute:
///            the pelvis link's direction is F(PF)·B(PB)·ẑ, so PF and PB are exactly the paper's eqs (4)–(5)
///            angles of that link from the vertical;
///   LF, LB, LR  L5/S1 flexion, lateral bending and axial rotation, relative to the pelvis link;
///   SF, SA, SR  shoulder flexion (arm forward +), abduction (arm outward +), rotation about the arm
///            (internal +: the forearm of a flexed elbow swings toward the body);
///   EF       elbow flexion (0: straight arm);  WF  wrist flexion (toward the palm, the palm facing in).
/// where F(a) = Rx(−a) tilts +Z toward +Y and B(b) = Ry(b) tilts +Z toward +X. The clavicle runs from the
/// sternum along the lumbar-thoracic link's local +X (perpendicular to that link, as the paper assumes).
/// At all-zero angles the trunk is vertical and the arm hangs straight down.

#include <Eigen/Core>
#include <array>

namespace manikin::reach {

inline constexpr int reach_dof = 10;
enum ReachJoint : int { PF = 0, PB, LF, LB, LR, SF, SA, SR, EF, WF };
/// "PF", "PB", ...
const std::array<const char*, reach_dof>& reach_joint_names();

/// The points of the chain, in order (ReachPoint): hip, L5/S1, sternum, shoulder, elbow, wrist, hand tip.
inline constexpr int reach_point_count = 7;
enum ReachPoint : int { hip = 0, l5s1, sternum, shoulder, elbow, wrist, hand_tip };
const std::array<const char*, reach_point_count>& reach_point_names();

using ReachVector = Eigen::Matrix<double, reach_dof, 1>;
using ReachJacobian = Eigen::Matrix<double, 3, reach_dof>;
using ReachPoints = Eigen::Matrix<double, 3, reach_point_count>;

enum class TrunkModel {
  two_segment,  ///< pelvis link + lumbar-thoracic link, tied by the paper's regressions
  one_segment   ///< hip → sternum as one link (the paper's comparison model): PF, PB locked at 0
};

/// Link lengths, m (all ≥ 0; the pelvis link may be 0 only with the one-segment trunk).
/// Bounds of a non-zero link length, m (a human link is millimetres to a metre; outside, a unit mistake).
constexpr double min_link_length = 1e-3;
constexpr double max_link_length = 10.0;

struct ReachBody {
  double pelvis = 0.123;           ///< hip joint → L5/S1
  double lumbar_thoracic = 0.430;  ///< L5/S1 → sternum
  double clavicle = 0.200;         ///< sternum → shoulder joint
  double upper_arm = 0.282, forearm = 0.269, hand = 0.086;
  /// The one-segment trunk's length (hip → sternum); 0: the two-segment trunk's hip → sternum distance
  /// in its rest posture.
  double trunk = 0.0;
  /// Arm length (shoulder → hand tip, straight arm), m.
  double arm_length() const { return upper_arm + forearm + hand; }
};

/// The fixed part: lengths and trunk model. Throws InvalidArgument for bad lengths.
class ReachModel {
 public:
  explicit ReachModel(const ReachBody& body, TrunkModel trunk = TrunkModel::two_segment);
  const ReachBody& body() const { return body_; }
  TrunkModel trunk() const { return trunk_; }
  /// Link lengths actually used (the one-segment trunk: pelvis 0, lumbar_thoracic = trunk length).
  double pelvis_length() const { return pelvis_; }
  double lumbar_thoracic_length() const { return lumbar_; }
  /// Whether joint i moves (the one-segment trunk locks PF and PB).
  bool free(int joint) const { return trunk_ == TrunkModel::two_segment || (joint != PF && joint != PB); }

 private:
  ReachBody body_;
  TrunkModel trunk_;
  double pelvis_ = 0, lumbar_ = 0;
};

/// Positions of every point and the hand-tip and sternum Jacobians at one posture (the scratch space).
struct ReachKinematics {
  ReachPoints points = ReachPoints::Zero();                ///< columns in ReachPoint order, m
  ReachJacobian hand_jacobian = ReachJacobian::Zero();     ///< ∂(hand tip)/∂θ, m/rad
  ReachJacobian sternum_jacobian = ReachJacobian::Zero();  ///< ∂(sternum)/∂θ, m/rad
};

/// Forward kinematics (and, with jacobians, both Jacobians) of posture θ (rad). No allocation.
void reach_kinematics(const ReachModel& model, const ReachVector& theta, ReachKinematics& out,
                      bool jacobians = true);

}  // namespace manikin::reach
