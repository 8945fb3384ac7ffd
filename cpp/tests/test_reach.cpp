#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "manikin/reach/predict_reach.hpp"
#include "test_util.hpp"

using namespace manikin::reach;
using manikin::test::error_of;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;

ReachBody body() {
  ReachBody b;
  b.pelvis = 0.12;
  b.lumbar_thoracic = 0.43;
  b.clavicle = 0.2;
  b.upper_arm = 0.3;
  b.forearm = 0.27;
  b.hand = 0.09;
  return b;
}

ReachVector random_posture(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  ReachVector q;
  for (int i = 0; i < reach_dof; ++i) q[i] = u(rng);
  return q;
}
}  // namespace

TEST(ReachKinematics, HandComputedPoses) {
  const ReachModel m(body());
  ReachKinematics k;
  // All zero: trunk vertical, clavicle to the right, arm hanging.
  reach_kinematics(m, ReachVector::Zero(), k);
  EXPECT_TRUE(k.points.col(l5s1).isApprox(Eigen::Vector3d(0, 0, 0.12)));
  EXPECT_TRUE(k.points.col(sternum).isApprox(Eigen::Vector3d(0, 0, 0.55)));
  EXPECT_TRUE(k.points.col(shoulder).isApprox(Eigen::Vector3d(0.2, 0, 0.55)));
  EXPECT_TRUE(k.points.col(hand_tip).isApprox(Eigen::Vector3d(0.2, 0, 0.55 - 0.66)));
  // Shoulder flexed 90°: the arm points forward (+Y).
  ReachVector q = ReachVector::Zero();
  q[SF] = pi / 2;
  reach_kinematics(m, q, k);
  EXPECT_NEAR((k.points.col(hand_tip) - Eigen::Vector3d(0.2, 0.66, 0.55)).norm(), 0, 1e-12);
  // Abducted 90°: outward (+X). Elbow flexed 90° with the arm hanging: the forearm forward.
  q.setZero();
  q[SA] = pi / 2;
  reach_kinematics(m, q, k);
  EXPECT_NEAR((k.points.col(hand_tip) - Eigen::Vector3d(0.86, 0, 0.55)).norm(), 0, 1e-12);
  q.setZero();
  q[EF] = pi / 2;
  reach_kinematics(m, q, k);
  EXPECT_NEAR((k.points.col(hand_tip) - Eigen::Vector3d(0.2, 0.36, 0.25)).norm(), 0, 1e-12);
  // Pelvis flexed 30° and bent 20°: the pelvis link's direction is (sin PB, sin PF cos PB, cos PF cos PB).
  q.setZero();
  q[PF] = 30 * deg;
  q[PB] = 20 * deg;
  reach_kinematics(m, q, k);
  const Eigen::Vector3d u(std::sin(20 * deg), std::sin(30 * deg) * std::cos(20 * deg),
                          std::cos(30 * deg) * std::cos(20 * deg));
  EXPECT_NEAR((k.points.col(l5s1) - 0.12 * u).norm(), 0, 1e-12);
  const Eigen::Vector2d t = trunk_angles(k.points.col(l5s1));
  EXPECT_NEAR(t[0], 30 * deg, 1e-12);  // eqs (4)-(5) give back PF and PB
  EXPECT_NEAR(t[1], 20 * deg, 1e-12);
}

TEST(ReachKinematics, JacobiansMatchFiniteDifferences) {
  const ReachModel m(body());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const ReachVector q = random_posture(rng);
    ReachKinematics k, kp, km;
    reach_kinematics(m, q, k);
    for (int i = 0; i < reach_dof; ++i) {
      ReachVector qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      reach_kinematics(m, qp, kp, false);
      reach_kinematics(m, qm, km, false);
      const Eigen::Vector3d fd = (kp.points.col(hand_tip) - km.points.col(hand_tip)) / 2e-6;
      EXPECT_NEAR((fd - k.hand_jacobian.col(i)).norm(), 0, 1e-8) << "joint " << i;
      const Eigen::Vector3d fds = (kp.points.col(sternum) - km.points.col(sternum)) / 2e-6;
      EXPECT_NEAR((fds - k.sternum_jacobian.col(i)).norm(), 0, 1e-8) << "joint " << i;
    }
    // The trunk-relation Jacobian.
    Eigen::Matrix<double, 2, reach_dof> jr;
    trunk_residuals(m, q, k, &jr);
    for (int i = 0; i < reach_dof; ++i) {
      ReachVector qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      reach_kinematics(m, qp, kp);
      reach_kinematics(m, qm, km);
      const Eigen::Vector2d fd =
          (trunk_residuals(m, qp, kp).head<2>() - trunk_residuals(m, qm, km).head<2>()) / 2e-6;
      EXPECT_NEAR((fd - jr.col(i)).norm(), 0, 1e-6) << "joint " << i;
    }
  }
}

TEST(ReachKinematics, OneSegmentTrunkLocksThePelvis) {
  const ReachModel m(body(), TrunkModel::one_segment);
  ReachKinematics k;
  reach_kinematics(m, ReachVector::Zero(), k);
  EXPECT_DOUBLE_EQ(k.points.col(l5s1).norm(), 0.0);
  // Its length: the two-segment trunk's hip → sternum distance at rest.
  const ReachModel two(body());
  ReachKinematics k2;
  reach_kinematics(two, reach_start_posture(two), k2);
  EXPECT_NEAR(k.points.col(sternum).z(), (k2.points.col(sternum) - k2.points.col(hip)).norm(), 1e-12);
  EXPECT_NEAR(k2.points.col(sternum).y(), 0.0, 1e-12);  // the rest trunk: the sternum over the hip
  EXPECT_TRUE(k.hand_jacobian.col(PF).isZero());
  EXPECT_TRUE(k.hand_jacobian.col(PB).isZero());
}

TEST(PredictReach, ReachesWithTheTrunkRelationsHeld) {
  const ReachModel m(body());
  ReachKinematics k;
  reach_kinematics(m, reach_start_posture(m), k);
  const Eigen::Vector3d sh = k.points.col(shoulder);
  const double arm = body().arm_length();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(sh + Eigen::Vector3d(0, 1.0 * arm, 0)),
        Eigen::Vector3d(sh + Eigen::Vector3d(0, 1.3 * arm * std::cos(0.0), -0.25)),
        Eigen::Vector3d(sh + 1.3 * arm * Eigen::Vector3d(std::sin(pi / 4), std::cos(pi / 4), 0))}) {
    const ReachResult r = predict_reach(m, target);
    ASSERT_TRUE(r.success) << r.reason;
    EXPECT_LE(r.final_error, 1e-3);
    EXPECT_LE(r.trunk_residuals.leftCols(2).cwiseAbs().maxCoeff(), 0.5 * deg);
    EXPECT_EQ(r.theta.rows(), 11);
    // Bell-shaped: the hand's path steps are largest in the middle.
    Eigen::VectorXd d(10);
    for (int i = 0; i < 10; ++i) d[i] = (r.points.row(i + 1).tail<3>() - r.points.row(i).tail<3>()).norm();
    EXPECT_GT(d[4], d[0]);
    EXPECT_GT(d[5], d[9]);
    // Limits respected.
    const JointRanges rg = default_joint_ranges();
    for (int i = 0; i < r.theta.rows(); ++i)
      for (int j = 0; j < reach_dof; ++j) {
        EXPECT_GE(r.theta(i, j), rg.lower[j] - 1e-12);
        EXPECT_LE(r.theta(i, j), rg.upper[j] + 1e-12);
      }
  }
}

TEST(PredictReach, NullSpaceStepLeavesTheHandStill) {
  // The projector I − J⁺J: a step along it moves the hand tip by O(step²) only.
  const ReachModel m(body());
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const ReachVector q = random_posture(rng) * 0.5;
    ReachKinematics k, kp;
    reach_kinematics(m, q, k);
    const Eigen::Matrix<double, 10, 3> jp =
        k.hand_jacobian.transpose() * (k.hand_jacobian * k.hand_jacobian.transpose()).inverse();
    const Eigen::Matrix<double, 10, 10> null =
        Eigen::Matrix<double, 10, 10>::Identity() - jp * k.hand_jacobian;
    const ReachVector d = null * random_posture(rng);
    for (double h : {1e-2, 1e-3}) {
      reach_kinematics(m, q + h * d.normalized(), kp, false);
      EXPECT_LT((kp.points.col(hand_tip) - k.points.col(hand_tip)).norm(), 5 * h * h);
    }
  }
}

TEST(PredictReach, OutOfReachIsAnAnswer) {
  const ReachModel m(body());
  const ReachResult r = predict_reach(m, Eigen::Vector3d(0.2, 3.0, 0.5));
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.final_error, 1.0);
  EXPECT_NE(r.reason.find("out of reach"), std::string::npos);
  EXPECT_TRUE(r.theta.allFinite());
}

TEST(PredictReach, DeterministicAndThreaded) {
  const ReachModel m(body());
  Eigen::MatrixXd targets(6, 3);
  targets << 0.3, 0.6, 0.5, 0.5, 0.5, 0.3, 0.1, 0.8, 0.6, 0.6, 0.3, 0.0, 0.3, 0.7, 0.2, -0.1, 0.6, 0.5;
  const auto serial = predict_reaches(m, targets, {}, 1);
  const auto threaded = predict_reaches(m, targets, {}, 3);
  for (std::size_t i = 0; i < serial.size(); ++i) EXPECT_EQ(serial[i].theta, threaded[i].theta);
}

TEST(PredictReach, BadInputIsNamed) {
  const ReachModel m(body());
  ReachOptions o;
  o.steps = 0;
  EXPECT_NE(error_of([&] { predict_reach(m, Eigen::Vector3d(0.3, 0.5, 0.5), o); }).find("steps"),
            std::string::npos);
  EXPECT_NE(error_of([&] { predict_reach(m, Eigen::Vector3d(NAN, 0.5, 0.5)); }).find("target"),
            std::string::npos);
  ReachBody b = body();
  b.forearm = -0.1;
  EXPECT_NE(error_of([&] { ReachModel bad(b); }).find("forearm"), std::string::npos);
  o = ReachOptions{};
  o.ranges.weight[SF] = -1;
  EXPECT_NE(error_of([&] { predict_reach(m, Eigen::Vector3d(0.3, 0.5, 0.5), o); }).find("weight[SF]"),
            std::string::npos);
}

TEST(ReachEnvelope, TrunkMotionExtendsTheReach) {
  const ReachModel m(body());
  Eigen::MatrixXd dirs(2, 3);
  dirs << 0, 1, 0, 0.5, 0.8, 0.0;
  ReachOptions fixed;
  // Without trunk motion: the trunk joints held at their start angles.
  const ReachVector start = reach_start_posture(m);
  for (int j : {PF, PB, LF, LB, LR}) fixed.ranges.lower[j] = fixed.ranges.upper[j] = start[j];
  fixed.trunk_relations = false;
  const Eigen::VectorXd with = reach_envelope(m, dirs, {}, 2, 1e-3);
  const Eigen::VectorXd without = reach_envelope(m, dirs, fixed, 2, 1e-3);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(with[i], without[i] + 0.05);
    EXPECT_NEAR(without[i], body().arm_length(), 0.01);  // a fixed trunk: the straight arm from the shoulder
  }
}

TEST(PredictReach, CountsAndLengthsAreBounded) {
  const ReachModel model(ReachBody{});
  ReachOptions o;
  o.steps = max_reach_steps + 1;
  EXPECT_NE(error_of([&] { predict_reach(model, Eigen::Vector3d(0.2, 0.5, 0.3), o); }).find("steps is"),
            std::string::npos);
  o.steps = 10;
  o.max_iterations = 1 << 29;  // 4 × max_iterations overflowed an int
  EXPECT_NE(
      error_of([&] { predict_reach(model, Eigen::Vector3d(0.2, 0.5, 0.3), o); }).find("max_iterations is"),
      std::string::npos);
  o.max_iterations = max_reach_iterations;  // the largest allowed still runs (and reaches)
  EXPECT_TRUE(predict_reach(model, Eigen::Vector3d(0.2, 0.5, 0.3), o).success);
  ReachBody huge;
  huge.upper_arm = 1e99;
  EXPECT_NE(error_of([&] { ReachModel m(huge); }).find("upper_arm length is 1e+99"), std::string::npos);
  ReachBody tiny;
  tiny.hand = 1e-300;
  EXPECT_NE(error_of([&] { ReachModel m(tiny); }).find("hand length"), std::string::npos);
  ReachOptions c;
  c.ranges.centre[SF] = 1e200;
  EXPECT_NE(
      error_of([&] { predict_reach(model, Eigen::Vector3d(0.2, 0.5, 0.3), c); }).find("ranges.centre[SF]"),
      std::string::npos);
}

TEST(ReachEnvelope, EveryLoopEnds) {
  const ReachModel model(ReachBody{});
  const Eigen::MatrixXd d = Eigen::RowVector3d(0.0, 1.0, 0.0);
  EXPECT_NE(error_of([&] { reach_envelope(model, d, {}, 1, 1e-16); }).find("resolution"), std::string::npos);
  const double fine = reach_envelope(model, d, {}, 1, min_envelope_resolution)[0];
  const double coarse = reach_envelope(model, d, {}, 1, 1e-3)[0];
  EXPECT_NEAR(fine, coarse, 1e-3);
}
