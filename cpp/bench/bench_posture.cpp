// Posture prediction benchmarks: the thesis's worker (Dendamrongvit 2002, Tables 4.1-4.3) and its 24
// Appendix D tasks (three hand heights × eight directions of a 50 N load per hand), corrected model.
//   BM_PostureEvaluate         one evaluation: statics, analytic derivatives, objective, all constraints
//   BM_PostureLocalSolve       one local SLSQP solve from the thesis's INIT, cycling over the 24 tasks,
//                              at ftol_rel 1e-ftol, xtol_rel 1e-xtol (8/6: the defaults), with the
//                              solver's reductions (tied arms, deferred ranges, closure steps) on or
//                              off; counters: median_us (median over the 24 tasks of each solve's own
//                              time) and evaluations (median)
//   BM_PostureStudy            the 24 tasks × 200 seeded starts, on 1 and 2 threads, random starts put on
//                              the closures (the default) or not
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "manikin/posture/predict_posture.hpp"
#include "test_util.hpp"  // the thesis worker body, shared with the C++ tests

namespace {
using namespace manikin::posture;

/// Appendix D: heights 1.5, 1.0, 0.5 m; load 50 N per hand at 0°, 45°, ..., 315° from +x (x forward).
std::vector<PostureTask> appendix_d_tasks() {
  std::vector<PostureTask> tasks;
  const double pi = 3.14159265358979323846;
  for (double h : {1.5, 1.0, 0.5})
    for (int k = 0; k < 8; ++k) {
      // The thesis's case order: (Fx, Fy) = 50(cos, sin) of 0°, 45°, ... with its +Fx toward the body.
      const double a = k * pi / 4;
      PostureTask t;
      t.hand_height = h;
      t.load_r = Eigen::Vector2d(-50 * std::cos(a), 50 * std::sin(a));
      t.load_l = t.load_r;
      tasks.push_back(t);
    }
  return tasks;
}

const WorkerModel& model() {
  static const WorkerModel m(manikin::test::thesis_worker_body());
  return m;
}

void BM_PostureEvaluate(benchmark::State& state) {
  const auto tasks = appendix_d_tasks();
  PostureProblem p(model(), tasks[0], PostureOptions{});
  Eigen::VectorXd x = p.initial();
  double sum = 0;
  for (auto _ : state) {
    x[0] += 1e-9;  // a new point each time: the problem caches the last one
    p.evaluate(x);
    sum += p.objective();
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_PostureEvaluate);

void BM_PostureLocalSolve(benchmark::State& state) {
  const auto tasks = appendix_d_tasks();
  std::vector<double> times, evals;
  std::size_t i = 0;
  int feasible = 0;
  SolverOptions so;
  so.ftol_rel = std::pow(10.0, -static_cast<double>(state.range(0)));
  so.xtol_rel = std::pow(10.0, -static_cast<double>(state.range(1)));
  if (state.range(2) == 0) {
    so.tie_arms = so.defer_ranges = false;
    so.closure_steps = 0;
  }
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const PostureResult r = predict_posture(model(), tasks[i % tasks.size()], PostureOptions{}, so);
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    evals.push_back(r.evaluations);
    feasible += r.success;
    ++i;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  state.counters["median_us"] = median(times);
  state.counters["evaluations"] = median(evals);
  state.counters["feasible_fraction"] = static_cast<double>(feasible) / static_cast<double>(i);
}
BENCHMARK(BM_PostureLocalSolve)
    ->Args({8, 6, 1})
    ->Args({8, 6, 0})
    ->Args({12, 10, 1})
    ->Args({12, 10, 0})
    ->Args({10, 8, 1})
    ->ArgNames({"ftol", "xtol", "reductions"})
    ->Iterations(24 * 40);

void BM_PostureStudy(benchmark::State& state) {
  const auto tasks = appendix_d_tasks();
  SolverOptions so;
  so.starts = 200;
  so.project_starts = state.range(1) != 0;
  int ok = 0;
  for (auto _ : state) {
    const auto results =
        predict_postures(model(), tasks, PostureOptions{}, so, static_cast<int>(state.range(0)));
    ok = static_cast<int>(
        std::count_if(results.begin(), results.end(), [](const auto& r) { return r.success; }));
  }
  state.counters["tasks_feasible"] = ok;
}
BENCHMARK(BM_PostureStudy)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->ArgNames({"threads", "project_starts"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
