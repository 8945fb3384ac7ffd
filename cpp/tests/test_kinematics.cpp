#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "manikin/core/error.hpp"
#include "manikin/kinematics/forward_kinematics.hpp"
#include "manikin/kinematics/jacobian.hpp"
#include "manikin/kinematics/trajectory.hpp"
#include "test_util.hpp"

using namespace manikin::kinematics;
using manikin::InvalidArgument;
using manikin::body::Segment;
using manikin::test::error_of;

namespace {

PlanarTree three_link_chain() {
  return PlanarTree::chain(
      {Segment{"a", 1.0, 2.0, 0.5, 0.3}, Segment{"b", 0.5, 1.0, 0.25, 0.3}, Segment{"c", 0.3, 0.5, 0.4, 0.3}},
      Eigen::Vector2d(0.1, -0.2));
}

/// A torso on the base with two arms at 0.9 of its length and a head at its top.
PlanarTree small_tree() {
  return PlanarTree({Segment{"torso", 0.5, 30.0, 0.4, 0.3}, Segment{"arm_r", 0.3, 2.0, 0.45, 0.3},
                     Segment{"arm_l", 0.3, 2.0, 0.45, 0.3}, Segment{"forearm_r", 0.25, 1.5, 0.43, 0.3},
                     Segment{"head", 0.25, 5.0, 0.5, 0.3}},
                    {-1, 0, 0, 1, 0}, Eigen::Vector2d(0.0, 1.0), {1.0, 0.9, 0.9, 1.0, 1.0});
}

Eigen::VectorXd random_vector(Eigen::Index n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace

TEST(Kinematics, HandSolvedChain) {
  const auto model = three_link_chain();
  PlanarTreeData data(model);
  const double pi = M_PI;
  Eigen::Vector3d theta(pi / 2, 0.0, -pi / 4);
  forward_kinematics(model, data, theta);
  const double r = 0.3 / std::sqrt(2.0);
  EXPECT_NEAR(data.proximal(0, 0), 0.1, 1e-15);
  EXPECT_NEAR(data.distal(0, 0), 0.1, 1e-15);
  EXPECT_NEAR(data.distal(1, 0), 0.8, 1e-15);
  EXPECT_NEAR(data.distal(0, 1), 0.6, 1e-15);
  EXPECT_NEAR(data.distal(1, 1), 0.8, 1e-15);
  EXPECT_NEAR(data.distal(0, 2), 0.6 + r, 1e-15);
  EXPECT_NEAR(data.distal(1, 2), 0.8 - r, 1e-15);
  EXPECT_NEAR(data.com(1, 0), 0.3, 1e-15);
  EXPECT_NEAR(data.com(0, 1), 0.1 + 0.125, 1e-15);
  // COM against an independent mass-weighted sum written out by hand.
  const double x = (2.0 * 0.1 + 1.0 * 0.225 + 0.5 * (0.6 + 0.4 * r)) / 3.5;
  const double y = (2.0 * 0.3 + 1.0 * 0.8 + 0.5 * (0.8 - 0.4 * r)) / 3.5;
  EXPECT_NEAR(data.com_total.x(), x, 1e-15);
  EXPECT_NEAR(data.com_total.y(), y, 1e-15);
}

TEST(Kinematics, TreeAttachesChildrenAlongTheParent) {
  const auto model = small_tree();
  EXPECT_FALSE(model.is_chain());
  PlanarTreeData data(model);
  Eigen::VectorXd theta(5);
  theta << M_PI / 2, -M_PI / 2, -M_PI / 3, 0.0, M_PI / 2;
  forward_kinematics(model, data, theta);
  EXPECT_NEAR(data.proximal(1, 1), 1.0 + 0.9 * 0.5, 1e-15);  // shoulder at 0.9 of the torso
  EXPECT_NEAR(data.proximal(1, 2), 1.45, 1e-15);
  EXPECT_NEAR(data.distal(1, 1), 1.15, 1e-15);
  EXPECT_NEAR(data.proximal(0, 3), data.distal(0, 1), 1e-15);  // forearm at the elbow
  EXPECT_NEAR(data.distal(0, 3), 0.25, 1e-15);
  EXPECT_NEAR(data.proximal(1, 4), 1.5, 1e-15);  // head on top of the torso
  EXPECT_EQ(model.path(3), (std::vector<Eigen::Index>{0, 1, 3}));
  EXPECT_EQ(model.index("head"), 4);
}

TEST(Kinematics, AStaticPostureAfterAMovingOneHasNoStaleMotion) {
  // Zero velocities and accelerations take the positions-only path; the same data used for a moving
  // posture just before must come back with every velocity and acceleration exactly zero.
  std::mt19937 rng(3);
  const auto model = small_tree();
  const Eigen::Index n = model.size();
  PlanarTreeData data(model), fresh(model);
  const Eigen::VectorXd q = random_vector(n, rng, M_PI), zero = Eigen::VectorXd::Zero(n);
  BaseMotion moving;
  moving.velocity << 0.4, 0.2;
  moving.acceleration << -1.0, 0.3;
  forward_kinematics(model, data, q, random_vector(n, rng, 3.0), random_vector(n, rng, 10.0), moving);
  forward_kinematics(model, data, q, zero, zero, BaseMotion{});
  forward_kinematics(model, fresh, q);
  EXPECT_EQ(data.distal, fresh.distal);
  EXPECT_EQ(data.com_total, fresh.com_total);
  for (const Eigen::Matrix2Xd* m :
       {&data.proximal_velocity, &data.distal_velocity, &data.com_velocity, &data.proximal_acceleration,
        &data.distal_acceleration, &data.com_acceleration})
    EXPECT_TRUE(m->isZero(0.0));
  EXPECT_TRUE(data.com_total_velocity.isZero(0.0) && data.com_total_acceleration.isZero(0.0));
  // A moving base alone is motion: it is not skipped.
  forward_kinematics(model, data, q, zero, zero, moving);
  EXPECT_EQ(data.com_acceleration.col(0), moving.acceleration);
}

TEST(Kinematics, VelocitiesAndAccelerationsMatchFiniteDifferences) {
  std::mt19937 rng(7);
  for (const auto& model : {three_link_chain(), small_tree()}) {
    const Eigen::Index n = model.size();
    PlanarTreeData data(model), plus(model), minus(model);
    BaseMotion base;
    base.velocity << 0.3, -0.1;
    base.acceleration << -0.2, 0.5;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = random_vector(n, rng, M_PI), w = random_vector(n, rng, 3.0),
                            a = random_vector(n, rng, 10.0);
      forward_kinematics(model, data, q, w, a, base);
      // Along θ(t) = q + w t + a t²/2 with the base moving as p0 + v t + a t²/2: central differences.
      const double h = 1e-5;
      auto at = [&](double t, PlanarTreeData& d) {
        const Eigen::VectorXd qt = q + w * t + 0.5 * a * t * t;
        const Eigen::VectorXd wt = w + a * t;
        BaseMotion b;
        b.velocity = base.velocity + base.acceleration * t;
        forward_kinematics(model, d, qt, wt, b);
        // Positions for a moving base: shift by the base displacement.
        const Eigen::Vector2d shift = base.velocity * t + 0.5 * base.acceleration * t * t;
        d.proximal.colwise() += shift;
        d.distal.colwise() += shift;
        d.com.colwise() += shift;
        d.com_total += shift;
      };
      at(h, plus);
      at(-h, minus);
      EXPECT_LT(((plus.distal - minus.distal) / (2 * h) - data.distal_velocity).cwiseAbs().maxCoeff(), 1e-8);
      EXPECT_LT(((plus.com - minus.com) / (2 * h) - data.com_velocity).cwiseAbs().maxCoeff(), 1e-8);
      EXPECT_LT(
          ((plus.com_total - minus.com_total) / (2 * h) - data.com_total_velocity).cwiseAbs().maxCoeff(),
          1e-8);
      EXPECT_LT(((plus.distal_velocity - minus.distal_velocity) / (2 * h) - data.distal_acceleration)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-6);
      EXPECT_LT(
          ((plus.com_velocity - minus.com_velocity) / (2 * h) - data.com_acceleration).cwiseAbs().maxCoeff(),
          1e-6);
      EXPECT_LT(((plus.com_total_velocity - minus.com_total_velocity) / (2 * h) - data.com_total_acceleration)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-6);
    }
  }
}

TEST(Kinematics, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(11);
  for (const auto& model : {three_link_chain(), small_tree()}) {
    const Eigen::Index n = model.size();
    PlanarTreeData plus(model), minus(model);
    Eigen::Matrix2Xd jac(2, n), fd(2, n), jcom(2, n), fdcom(2, n);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = random_vector(n, rng, M_PI);
      for (Eigen::Index seg = 0; seg < n; ++seg) {
        const double fraction = model.segment(seg).com;
        point_jacobian(model, q, seg, fraction, jac);
        for (Eigen::Index j = 0; j < n; ++j) {
          const double h = 1e-6;
          Eigen::VectorXd qp = q, qm = q;
          qp[j] += h;
          qm[j] -= h;
          forward_kinematics(model, plus, qp);
          forward_kinematics(model, minus, qm);
          fd.col(j) = (plus.com.col(seg) - minus.com.col(seg)) / (2 * h);
          fdcom.col(j) = (plus.com_total - minus.com_total) / (2 * h);
        }
        EXPECT_LT((jac - fd).cwiseAbs().maxCoeff(), 1e-8);
      }
      com_jacobian(model, q, jcom);
      EXPECT_LT((jcom - fdcom).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

TEST(Kinematics, TrajectoryMatchesFrameByFrame) {
  const auto model = small_tree();
  std::mt19937 rng(3);
  const Eigen::Index frames = 7, n = model.size();
  RowMatrixXd theta(frames, n), omega(frames, n), alpha(frames, n), base_acc(frames, 2), none(0, 2);
  for (Eigen::Index t = 0; t < frames; ++t) {
    theta.row(t) = random_vector(n, rng, 3.0).transpose();
    omega.row(t) = random_vector(n, rng, 3.0).transpose();
    alpha.row(t) = random_vector(n, rng, 3.0).transpose();
    base_acc.row(t) = random_vector(2, rng, 1.0).transpose();
  }
  const auto k = trajectory_kinematics(model, theta, omega, alpha, none, base_acc);
  const auto jac = trajectory_point_jacobian(model, theta, 3, 1.0);
  PlanarTreeData data(model);
  Eigen::Matrix2Xd j(2, n);
  for (Eigen::Index t = 0; t < frames; ++t) {
    BaseMotion b;
    b.acceleration = base_acc.row(t).transpose();
    forward_kinematics(model, data, theta.row(t).transpose(), omega.row(t).transpose(),
                       alpha.row(t).transpose(), b);
    for (Eigen::Index i = 0; i < n; ++i) {
      EXPECT_EQ(k.distal(t, 2 * i), data.distal(0, i));
      EXPECT_EQ(k.distal(t, 2 * i + 1), data.distal(1, i));
      EXPECT_EQ(k.com_acceleration(t, 2 * i + 1), data.com_acceleration(1, i));
    }
    EXPECT_EQ(k.com_total(t, 0), data.com_total.x());
    point_jacobian(model, theta.row(t).transpose(), 3, 1.0, j);
    EXPECT_EQ(jac(t, n + 2), j(1, 2));
  }
}

TEST(Kinematics, BadInputIsAnErrorNamingTheValue) {
  const auto model = three_link_chain();
  PlanarTreeData data(model);
  EXPECT_EQ(error_of([&] { forward_kinematics(model, data, Eigen::Vector2d(0, 0)); }),
            "theta has 2 entries; the tree has 3 segments");
  EXPECT_EQ(error_of([&] {
              forward_kinematics(model, data,
                                 Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0));
            }),
            "theta[1] is nan; it must be finite");
  EXPECT_EQ(error_of([] { PlanarTree({Segment{"a", 1, 1, 0.5, {}}}, {0}); }),
            "parents[0] is 0; it must be -1 (the base) or the index of an earlier segment (0..-1)");
  EXPECT_EQ(error_of([] { PlanarTree({Segment{"a", 1, 1, 0.5, {}}, Segment{"a", 1, 1, 0.5, {}}}, {-1, 0}); }),
            "segment name 'a' appears twice; names must be unique");
  EXPECT_EQ(error_of([] {
              PlanarTree({Segment{"a", 1, 1, 0.5, {}}, Segment{"b", 1, 1, 0.5, {}}}, {-1, 0}, {0, 0},
                         {1, 1.5});
            }),
            "attach[1] is 1.5; it must be in [0, 1]");
  EXPECT_EQ(error_of([] { PlanarTree::chain({}); }),
            "segments is empty; a planar tree needs at least one segment");
  EXPECT_EQ(error_of([] { PlanarTree::chain({Segment{"a", -1, 1, 0.5, {}}}); }),
            "segment 'a': length is -1; it must be > 0");
  RowMatrixXd theta = RowMatrixXd::Zero(4, 3);
  theta(2, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { trajectory_kinematics(model, theta); }),
            "theta[2, 1] is inf; every entry must be finite");
  EXPECT_EQ(error_of([&] { trajectory_kinematics(model, RowMatrixXd::Zero(4, 2)); }),
            "theta has shape (4, 2), expected (4, 3)");
  EXPECT_EQ(error_of([&] { trajectory_point_jacobian(model, RowMatrixXd::Zero(1, 3), 5, 1.0); }),
            "segment index 5 is out of range [0, 3)");
  EXPECT_EQ(error_of([&] { model.index("zz"); }), "no segment named 'zz'; the segments are: a, b, c");
}
