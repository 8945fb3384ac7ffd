#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "manikin/core/error.hpp"
#include "manikin/dynamics/newton_euler.hpp"
#include "manikin/dynamics/statics_derivatives.hpp"
#include "test_util.hpp"

using namespace manikin::dynamics;
using manikin::InvalidArgument;
using manikin::body::Segment;
using manikin::test::error_of;

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

TEST(Dynamics, SinglePendulumByHand) {
  // m = 3 kg, L = 0.8 m, COM at 0.4 L, k_com = 0.3 L: M = I_O α + m g r cos θ; F = m a_C − m g.
  const Segment s{"rod", 0.8, 3.0, 0.4, 0.3};
  const auto model = PlanarTree::chain({s});
  InverseDynamicsData data(model);
  const double g = 9.81, r = 0.32;
  for (const double th : {-1.2, 0.0, 0.7, 2.5}) {
    const double w = 1.7, a = -3.1;
    inverse_dynamics(model, data, Eigen::VectorXd::Constant(1, th), Eigen::VectorXd::Constant(1, w),
                     Eigen::VectorXd::Constant(1, a), g);
    const double I_O = 3.0 * (0.24 * 0.24 + r * r);
    EXPECT_NEAR(data.moment[0], I_O * a + 3.0 * g * r * std::cos(th), 1e-12);
    const Eigen::Vector2d ac(r * (-a * std::sin(th) - w * w * std::cos(th)),
                             r * (a * std::cos(th) - w * w * std::sin(th)));
    EXPECT_NEAR(data.force(0, 0), 3.0 * ac.x(), 1e-12);
    EXPECT_NEAR(data.force(1, 0), 3.0 * ac.y() + 3.0 * g, 1e-12);
  }
}

TEST(Dynamics, StaticsMatchesMomentsOfAllLoadsAboutEachJoint) {
  // A three-link arm holding a load: the moment at each joint is the moment, about that joint, of the
  // weights of the segments beyond it and of the load (simple statics, written out independently).
  const auto model =
      PlanarTree::chain({Segment{"upper", 0.3, 2.0, 0.45, {}}, Segment{"fore", 0.27, 1.3, 0.43, {}},
                         Segment{"hand", 0.09, 0.5, 0.5, {}}},
                        Eigen::Vector2d(0.0, 1.4));
  InverseDynamicsData data(model);
  const Eigen::Vector3d theta(-1.2, 0.1, 0.3);
  ExternalLoad load{2, Eigen::Vector2d::Zero(), Eigen::Vector2d(10.0, -50.0), 0.7};
  statics(model, data, theta, 9.81, {});  // fills kinematics for the load point
  load.point = data.kinematics.distal.col(2);
  statics(model, data, theta, 9.81, {load});
  for (Eigen::Index j = 0; j < 3; ++j) {
    const Eigen::Vector2d O = data.kinematics.proximal.col(j);
    double external = load.moment + cross(load.point - O, load.force);
    Eigen::Vector2d total_force = load.force;
    for (Eigen::Index i = j; i < 3; ++i) {
      const Eigen::Vector2d w(0.0, -9.81 * model.segment(i).mass);
      external += cross(data.kinematics.com.col(i) - O, w);
      total_force += w;
    }
    EXPECT_NEAR(data.moment[j], -external, 1e-12) << j;  // the joint balances what lies beyond it
    EXPECT_NEAR((data.force.col(j) + total_force).norm(), 0.0, 1e-12) << j;
  }
}

TEST(Dynamics, TreeRootBalancesTheWholeBody) {
  // A torso with two arms and a head on the base: the base force and moment balance all weights and loads,
  // whatever the branches, and accelerations enter as m a.
  const auto model = PlanarTree({Segment{"torso", 0.5, 30.0, 0.4, 0.3}, Segment{"arm_r", 0.3, 2.0, 0.45, 0.3},
                                 Segment{"arm_l", 0.3, 2.0, 0.45, 0.3}, Segment{"head", 0.25, 5.0, 0.5, 0.3}},
                                {-1, 0, 0, 0}, Eigen::Vector2d(0.0, 1.0), {1.0, 0.9, 0.9, 1.0});
  InverseDynamicsData data(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd q(4), w(4), a(4);
  for (int trial = 0; trial < 10; ++trial) {
    for (int i = 0; i < 4; ++i) q[i] = u(rng), w[i] = u(rng), a[i] = u(rng);
    manikin::kinematics::BaseMotion base;
    base.acceleration << u(rng), u(rng);
    inverse_dynamics(model, data, q, w, a, 9.81, base);
    const auto& k = data.kinematics;
    // Newton for the whole body: F_base = Σ m (a_C − g); Euler about the base point O:
    // M_base = Σ [I α + (C − O) × m (a_C − g)].
    Eigen::Vector2d F = Eigen::Vector2d::Zero();
    double M = 0.0;
    const Eigen::Vector2d O = model.base();
    for (Eigen::Index i = 0; i < 4; ++i) {
      const auto& s = model.segment(i);
      const Eigen::Vector2d f = s.mass * (k.com_acceleration.col(i) - Eigen::Vector2d(0.0, -9.81));
      F += f;
      M += s.inertia() * a[i] + cross(k.com.col(i) - O, f);
    }
    EXPECT_NEAR((data.force.col(0) - F).norm(), 0.0, 1e-10);
    EXPECT_NEAR(data.moment[0], M, 1e-10);
  }
}

TEST(Dynamics, TrajectoryMatchesFrameByFrameAndChecksInput) {
  const auto model = PlanarTree::chain({Segment{"a", 1.0, 2.0, 0.5, 0.3}, Segment{"b", 0.5, 1.0, 0.25, 0.3}});
  const Eigen::Index T = 5;
  RowMatrixXd q = RowMatrixXd::Random(T, 2), w = RowMatrixXd::Random(T, 2), a = RowMatrixXd::Random(T, 2);
  TrajectoryLoad load{1, RowMatrixXd::Random(T, 2), RowMatrixXd::Random(T, 2), Eigen::VectorXd::Random(T)};
  const RowMatrixXd none(0, 2);
  const auto out = trajectory_inverse_dynamics(model, q, w, a, 9.81, none, none, {load});
  InverseDynamicsData data(model);
  for (Eigen::Index t = 0; t < T; ++t) {
    ExternalLoad l{1, load.point.row(t).transpose(), load.force.row(t).transpose(), load.moment[t]};
    inverse_dynamics(model, data, q.row(t).transpose(), w.row(t).transpose(), a.row(t).transpose(), 9.81, {},
                     {l});
    EXPECT_EQ(out.moment(t, 0), data.moment[0]);
    EXPECT_EQ(out.force(t, 3), data.force(1, 1));
  }
  TrajectoryLoad bad = load;
  bad.segment = 4;
  EXPECT_EQ(error_of([&] { trajectory_inverse_dynamics(model, q, w, a, 9.81, none, none, {bad}); }),
            "loads[0].segment is 4; the tree has segments 0..1");
  EXPECT_EQ(error_of([&] {
              trajectory_inverse_dynamics(model, q, w, RowMatrixXd::Zero(4, 2), 9.81, none, none, {});
            }),
            "alpha has shape (4, 2), expected (5, 2)");
  EXPECT_EQ(error_of([&] { trajectory_inverse_dynamics(model, q, w, a, -1.0, none, none, {}); }),
            "gravity is -1; it must be >= 0 (it acts along -y)");
  const auto no_inertia = PlanarTree::chain({Segment{"torso", 0.5, 30.0, 0.4, {}}});
  InverseDynamicsData d2(no_inertia);
  EXPECT_NO_THROW(statics(no_inertia, d2, Eigen::VectorXd::Constant(1, 1.0)));
  EXPECT_NE(error_of([&] {
              inverse_dynamics(no_inertia, d2, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1),
                               Eigen::VectorXd::Constant(1, 2.0));
            }).find("no radius of gyration"),
            std::string::npos);
}

#include "manikin/dynamics/decomposition.hpp"

TEST(Decomposition, TermsSumToTheTotalsAndOwnTermsAreThePendulumsByHand) {
  const auto model =
      PlanarTree({Segment{"torso", 0.5, 30.0, 0.4, 0.3}, Segment{"arm", 0.3, 2.0, 0.45, 0.3},
                  Segment{"forearm", 0.25, 1.5, 0.43, 0.3}, Segment{"head", 0.25, 5.0, 0.5, 0.3}},
                 {-1, 0, 1, 0}, Eigen::Vector2d(0.0, 1.0), {1.0, 0.9, 1.0, 1.0});
  InverseDynamicsData data(model);
  ForceTerms terms(model);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Eigen::VectorXd q(4), w(4), a(4);
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < 4; ++i) q[i] = u(rng), w[i] = u(rng), a[i] = 5 * u(rng);
    manikin::kinematics::BaseMotion base;
    base.acceleration << u(rng), u(rng);
    ExternalLoad load{2, Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), 10 * u(rng)), u(rng)};
    relative_motion(model, data, terms, q, w, a, 9.81, base, {load});
    Eigen::Matrix2Xd sum = Eigen::Matrix2Xd::Zero(2, 4);
    for (const auto& t : terms.term) sum += t;
    EXPECT_LT((sum - data.force).cwiseAbs().maxCoeff(), 1e-10 * data.force.cwiseAbs().maxCoeff());
  }
  // A single pendulum on a still base: own tangential m r α n, own normal −m r ω² u, no other terms.
  const auto pendulum = PlanarTree::chain({Segment{"rod", 0.8, 3.0, 0.4, 0.3}});
  InverseDynamicsData d1(pendulum);
  ForceTerms t1(pendulum);
  relative_motion(pendulum, d1, t1, Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 2.0),
                  Eigen::VectorXd::Constant(1, -1.0));
  const double r = 0.32;
  const Eigen::Vector2d u1(std::cos(0.5), std::sin(0.5)), n1(-std::sin(0.5), std::cos(0.5));
  EXPECT_LT((t1.term[1].col(0) - 3.0 * r * -1.0 * n1).norm(), 1e-14);
  EXPECT_LT((t1.term[2].col(0) + 3.0 * r * 4.0 * u1).norm(), 1e-14);
  EXPECT_EQ(t1.term[3].col(0).norm() + t1.term[4].col(0).norm() + t1.term[5].col(0).norm(), 0.0);
  EXPECT_DOUBLE_EQ(t1.term[0](1, 0), 3.0 * 9.81);
}

TEST(StaticsDerivatives, MatchFiniteDifferencesOnATreeWithLoads) {
  using manikin::dynamics::ExternalLoad;
  std::vector<manikin::body::Segment> segs;
  for (int i = 0; i < 5; ++i)
    segs.push_back(manikin::body::Segment{"s" + std::to_string(i), 0.3 + 0.1 * i, 1.0 + i, 0.4, {}});
  const manikin::kinematics::PlanarTree tree(segs, {-1, 0, 0, 2, 1}, Eigen::Vector2d(0.2, 1.0),
                                             {1.0, 0.7, 1.0, 1.0, 0.5});
  manikin::dynamics::InverseDynamicsData data(tree), dp(tree), dm(tree);
  Eigen::VectorXd q(5);
  q << 0.3, 1.2, -0.4, 2.0, -1.1;
  // Loads attached to segments 3 and 4 at fixed fractions: their points move with the segments.
  auto loads_at = [&](const manikin::dynamics::InverseDynamicsData& d) {
    return std::vector<ExternalLoad>{
        {3, d.kinematics.distal.col(3), Eigen::Vector2d(12.0, -30.0), 2.0},
        {4, d.kinematics.proximal.col(4) + 0.25 * (d.kinematics.distal.col(4) - d.kinematics.proximal.col(4)),
         Eigen::Vector2d(-5.0, 8.0), 0.0}};
  };
  auto evaluate = [&](manikin::dynamics::InverseDynamicsData& d, const Eigen::VectorXd& theta) {
    manikin::kinematics::forward_kinematics(tree, d.kinematics, theta);
    manikin::dynamics::statics(tree, d, theta, 9.81, loads_at(d));
  };
  evaluate(data, q);
  Eigen::MatrixXd D(5, 5);
  manikin::dynamics::statics_moment_derivatives(tree, data, 9.81, loads_at(data), D);
  const double h = 1e-6;
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    evaluate(dp, qp);
    evaluate(dm, qm);
    const Eigen::VectorXd fd = (dp.moment - dm.moment) / (2 * h);
    EXPECT_LT((fd - D.col(i)).cwiseAbs().maxCoeff(), 1e-6) << "column " << i;
  }
  // The forces do not depend on the angles.
  EXPECT_LT((dp.force - data.force).cwiseAbs().maxCoeff(), 1e-9);
  Eigen::MatrixXd wrong(4, 5);
  EXPECT_THROW(manikin::dynamics::statics_moment_derivatives(tree, data, 9.81, {}, wrong),
               manikin::InvalidArgument);
}

#include "manikin/dynamics/segmentwise.hpp"
#include "manikin/kinematics/trajectory.hpp"

TEST(Segmentwise, EqualsTheRigidChainOnItsOwnMotionAndChecksInput) {
  // A rigid chain's joints, COM accelerations and α, handed to the segment-wise pass, give the chain's own
  // inverse dynamics (the two recursions are written independently).
  const auto model =
      PlanarTree::chain({Segment{"a", 0.45, 7.0, 0.43, 0.32}, Segment{"b", 0.4, 3.0, 0.43, 0.3}});
  const Eigen::Index T = 6;
  RowMatrixXd q = RowMatrixXd::Random(T, 2), w = RowMatrixXd::Random(T, 2), a = RowMatrixXd::Random(T, 2);
  TrajectoryLoad load{1, RowMatrixXd::Random(T, 2), RowMatrixXd::Random(T, 2) * 50.0,
                      Eigen::VectorXd::Random(T)};
  const RowMatrixXd none(0, 2);
  const auto rigid = trajectory_inverse_dynamics(model, q, w, a, 9.81, none, none, {load});
  const auto k = manikin::kinematics::trajectory_kinematics(model, q, w, a, none, none);
  RowMatrixXd joints(T, 6);
  joints << k.proximal.leftCols(2), k.distal.leftCols(2), k.distal.rightCols(2);
  Eigen::VectorXd mass(2), com(2), inertia(2);
  mass << 7.0, 3.0;
  com << 0.43, 0.43;
  inertia << 7.0 * std::pow(0.32 * 0.45, 2), 3.0 * std::pow(0.3 * 0.4, 2);
  const auto seg =
      segmentwise_inverse_dynamics(joints, k.com_acceleration, a, mass, com, inertia, 9.81, {load});
  EXPECT_LT((seg.force - rigid.force).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((seg.moment - rigid.moment).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((seg.com_total - rigid.com_total).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(error_of([&] {
              segmentwise_inverse_dynamics(joints.leftCols(4), k.com_acceleration, a, mass, com, inertia,
                                           9.81, {});
            }),
            "joints has shape (6, 4), expected (any, 6)");
  Eigen::VectorXd light = mass;
  light[1] = 0.0;
  EXPECT_EQ(error_of([&] {
              segmentwise_inverse_dynamics(joints, k.com_acceleration, a, light, com, inertia, 9.81, {});
            }),
            "mass[1] is 0 kg; it must be > 0");
  TrajectoryLoad bad = load;
  bad.segment = 2;
  EXPECT_EQ(error_of([&] {
              segmentwise_inverse_dynamics(joints, k.com_acceleration, a, mass, com, inertia, 9.81, {bad});
            }),
            "loads[0].segment is 2; the chain has segments 0..1");
}
