// core/parallel.hpp and core/interrupt.hpp: every item once, errors rethrown, interruption carried to the
// worker threads, and posture batches whose custom terms are copied and destroyed by the workers.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <vector>

#include "manikin/core/interrupt.hpp"
#include "manikin/core/parallel.hpp"
#include "manikin/posture/predict_posture.hpp"
#include "test_util.hpp"

using manikin::test::error_of;

TEST(ParallelFor, EveryItemOnceAndTheFirstErrorRethrown) {
  for (int threads : {1, 2, 4, 7}) {
    std::vector<std::atomic<int>> seen(1000);
    manikin::parallel_for(seen.size(), threads, [&](std::size_t i) { ++seen[i]; });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  }
  EXPECT_THROW(manikin::parallel_for(100, 3,
                                     [](std::size_t i) {
                                       if (i == 42) throw manikin::InvalidArgument("item 42");
                                     }),
               manikin::InvalidArgument);
}

TEST(ParallelFor, ThreadCountsAreBounded) {
  EXPECT_NE(error_of([] { manikin::check_threads(0); }).find("threads is 0"), std::string::npos);
  EXPECT_NE(error_of([] { manikin::check_threads(1000); }).find("[1, 256]"), std::string::npos);
  EXPECT_EQ(error_of([] { manikin::check_threads(2); }), "<no error>");
}

TEST(Interrupt, APollThatSaysStopEndsEveryThread) {
  std::atomic<int> polls{0};
  manikin::InterruptScope scope([&] { return ++polls >= 3; }, 0.0);
  std::atomic<int> done{0};
  EXPECT_THROW(manikin::parallel_for(1000000, 3,
                                     [&](std::size_t) {
                                       ++done;
                                       manikin::check_interrupt();
                                     }),
               manikin::Interrupted);
  EXPECT_LT(done.load(), 1000000);
  EXPECT_GE(polls.load(), 3);
}

TEST(Interrupt, WithoutAScopeNothingIsPolled) {
  EXPECT_EQ(manikin::InterruptScope::current(), nullptr);
  EXPECT_NO_THROW(manikin::check_interrupt());
}

TEST(Interrupt, AnInterruptedMultistartStops) {
  using namespace manikin::posture;
  const WorkerModel model(manikin::test::thesis_worker_body());
  const PostureTask t = manikin::test::task(1.0);
  SolverOptions so;
  so.starts = max_starts;
  int polls = 0;
  manikin::InterruptScope scope([&] { return ++polls > 2; }, 0.0);
  EXPECT_THROW(predict_posture(model, t, {}, so), manikin::Interrupted);
}

// The custom terms' callables are copied into every worker's problem and destroyed there: a callable that
// owns shared state (as the bindings' SharedCallable does) must survive that, under the sanitizers too.
TEST(PredictPostures, CustomTermsAreCopiedAndDestroyedByTheWorkers) {
  using namespace manikin::posture;
  const WorkerModel model(manikin::test::thesis_worker_body());
  std::vector<PostureTask> tasks;
  for (int i = 0; i < 40; ++i) tasks.push_back(manikin::test::task(i % 2 ? 5.0 : 1.0));  // half out of reach
  auto calls = std::make_shared<std::atomic<long>>(0);
  PostureOptions o;
  o.criteria.custom.push_back({"counted", 1.0,
                               [calls](const PostureState&, Eigen::Ref<Eigen::VectorXd> g) {
                                 ++*calls;
                                 g.setZero();
                                 return 0.0;
                               },
                               true});
  SolverOptions so;
  so.max_evaluations = 30;
  for (int threads : {1, 2, 4}) {
    const auto rs = predict_postures(model, tasks, o, so, threads);
    ASSERT_EQ(rs.size(), tasks.size());
    for (std::size_t i = 1; i < rs.size(); i += 2) EXPECT_FALSE(rs[i].success);
  }
  EXPECT_GT(calls->load(), 0);
  EXPECT_EQ(calls.use_count(), 2);  // this test's and the options' copy: the workers' copies are gone
}

TEST(PredictPosture, MaxTimeIsKeptAndReported) {
  using namespace manikin::posture;
  const WorkerModel model(manikin::test::thesis_worker_body());
  const PostureTask t = manikin::test::task(1.0);
  SolverOptions so;
  so.starts = 50;
  so.max_time = 1e-300;
  const PostureResult r = predict_posture(model, t, {}, so);
  EXPECT_EQ(r.starts, 1);
  EXPECT_TRUE(r.time_limited);
  EXPECT_NE(r.reason.find("1 of 50 starts"), std::string::npos) << r.reason;
  so.max_time = 1e300;
  EXPECT_NE(error_of([&] { predict_posture(model, t, {}, so); }).find("max_time"), std::string::npos);
  so.max_time = 30;
  so.starts = max_starts + 1;
  EXPECT_NE(error_of([&] { predict_posture(model, t, {}, so); }).find("starts is"), std::string::npos);
}
