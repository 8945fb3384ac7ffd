// Per-frame cost of the absolute Newton–Euler pass for N = 2, 5, 10 segments; where Pinocchio's C++ library
// is found (the pip package `pin` ships it), its RNEA on the same chain (revolute-Z joints) in the same run.
#include <benchmark/benchmark.h>

#include <random>

#include "manikin/dynamics/newton_euler.hpp"

#ifdef MANIKIN_BENCH_PINOCCHIO
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#endif

using namespace manikin;
using body::Segment;

namespace {

std::vector<Segment> segments(int n) {
  std::vector<Segment> s;
  for (int i = 0; i < n; ++i) s.push_back(Segment{"s" + std::to_string(i), 0.3 + 0.01 * i, 2.0, 0.45, 0.3});
  return s;
}

Eigen::VectorXd random_vector(Eigen::Index n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

void BM_ManikinInverseDynamics(benchmark::State& state) {
  const auto model = kinematics::PlanarTree::chain(segments(static_cast<int>(state.range(0))));
  dynamics::InverseDynamicsData data(model);
  const auto q = random_vector(model.size(), 1, 3.0), w = random_vector(model.size(), 2, 5.0),
             a = random_vector(model.size(), 3, 20.0);
  for (auto _ : state) {
    dynamics::inverse_dynamics(model, data, q, w, a);
    benchmark::DoNotOptimize(data.moment.data());
  }
}
BENCHMARK(BM_ManikinInverseDynamics)->Arg(2)->Arg(5)->Arg(10);

void BM_ManikinTrajectoryInverseDynamics(benchmark::State& state) {
  const auto model = kinematics::PlanarTree::chain(segments(10));
  const Eigen::Index frames = state.range(0);
  dynamics::RowMatrixXd q = dynamics::RowMatrixXd::Random(frames, 10), none(0, 2);
  for (auto _ : state) {
    auto out = dynamics::trajectory_inverse_dynamics(model, q, q, q, 9.81, none, none, {});
    benchmark::DoNotOptimize(out.moment.data());
  }
  state.SetItemsProcessed(state.iterations() * frames * 10);  // segment-frames
}
BENCHMARK(BM_ManikinTrajectoryInverseDynamics)->Arg(100000);

#ifdef MANIKIN_BENCH_PINOCCHIO
void BM_PinocchioRnea(benchmark::State& state) {
  const auto segs = segments(static_cast<int>(state.range(0)));
  pinocchio::Model model;
  model.gravity.linear(Eigen::Vector3d(0.0, -9.81, 0.0));
  pinocchio::JointIndex parent = 0;
  pinocchio::SE3 placement = pinocchio::SE3::Identity();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto& s = segs[i];
    parent = model.addJoint(parent, pinocchio::JointModelRZ(), placement, "j" + std::to_string(i));
    Eigen::Matrix3d inertia = Eigen::Vector3d(1e-3, 1e-3, s.inertia()).asDiagonal();
    model.appendBodyToJoint(parent,
                            pinocchio::Inertia(s.mass, Eigen::Vector3d(s.com * s.length, 0, 0), inertia));
    placement = pinocchio::SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(s.length, 0, 0));
  }
  pinocchio::Data data(model);
  const auto q = random_vector(model.nq, 1, 3.0), v = random_vector(model.nv, 2, 5.0),
             a = random_vector(model.nv, 3, 20.0);
  for (auto _ : state) {
    pinocchio::rnea(model, data, q, v, a);
    benchmark::DoNotOptimize(data.tau.data());
  }
}
BENCHMARK(BM_PinocchioRnea)->Arg(2)->Arg(5)->Arg(10);
#endif

}  // namespace
