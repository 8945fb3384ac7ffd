// Benchmarks of the planar kinematics (figures recorded in docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <random>

#include "manikin/kinematics/forward_kinematics.hpp"
#include "manikin/kinematics/jacobian.hpp"
#include "manikin/kinematics/trajectory.hpp"

using namespace manikin::kinematics;
using manikin::body::Segment;

namespace {

PlanarTree chain_of(int n) {
  std::vector<Segment> segments;
  for (int i = 0; i < n; ++i) segments.push_back(Segment{"s" + std::to_string(i), 0.3, 2.0, 0.45, 0.3});
  return PlanarTree::chain(std::move(segments));
}

Eigen::VectorXd random_angles(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

void BM_ForwardKinematicsAcceleration(benchmark::State& state) {
  const auto model = chain_of(static_cast<int>(state.range(0)));
  PlanarTreeData data(model);
  const auto q = random_angles(model.size(), 1), w = random_angles(model.size(), 2),
             a = random_angles(model.size(), 3);
  for (auto _ : state) {
    forward_kinematics(model, data, q, w, a);
    benchmark::DoNotOptimize(data.com_total_acceleration.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAcceleration)->Arg(2)->Arg(10)->Arg(50);

void BM_PointJacobian(benchmark::State& state) {
  const auto model = chain_of(static_cast<int>(state.range(0)));
  Eigen::Matrix2Xd j(2, model.size());
  const auto q = random_angles(model.size(), 4);
  for (auto _ : state) {
    point_jacobian(model, q, model.size() - 1, 1.0, j);
    benchmark::DoNotOptimize(j.data());
  }
}
BENCHMARK(BM_PointJacobian)->Arg(2)->Arg(10)->Arg(50);

void BM_TrajectoryKinematics(benchmark::State& state) {
  const auto model = chain_of(10);
  const Eigen::Index frames = state.range(0);
  RowMatrixXd theta(frames, 10), omega(frames, 10), alpha(frames, 10), none(0, 2);
  theta.setRandom();
  omega.setRandom();
  alpha.setRandom();
  for (auto _ : state) {
    auto k = trajectory_kinematics(model, theta, omega, alpha, none, none);
    benchmark::DoNotOptimize(k.com_total_acceleration.data());
  }
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(BM_TrajectoryKinematics)->Arg(1000)->Arg(100000);

}  // namespace
