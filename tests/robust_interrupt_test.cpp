// A stop (Ctrl-C, SIGTERM) while an uncertain study's designs are judged across their
// scenarios: RobustJudge gives up between batches of scenarios and says so; a sweep stopped so
// counts only the designs judged whole and is marked interrupted; and the progress it reports
// counts the (design, scenario) pairs computed, where a robust run's time goes.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// 36 raw designs, level and matched (no geometric constraint), each judged in `samples` draws
// of the friction coefficient.
Study robust_study(std::uint64_t samples) {
  return test::study_from(
      R"({"name": "robust-stop", "parameters": {"gearbox_reduction": [11, 15, 19, 23, 27, 31],)"
      R"( "current_limit_a": [30, 40, 50, 60, 70, 80]},)"
      R"( "objective": {"minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "worst"},)"
      R"( "output": {"top": 5}, "uncertainty": {"parameters": {"friction_coefficient":)"
      R"( {"distribution": "uniform", "from": 0.7, "to": 1.1}}, "samples": )" +
      std::to_string(samples) + "}}");
}

TEST(RobustInterrupt, AJudgeStoppedBeforeItsScenariosSaysItWasInterrupted) {
  const Study study = robust_study(1000);
  const Evaluator evaluator(study);
  const ScenarioSet scenarios(*study.uncertainty);
  RobustJudge judge(study, evaluator, scenarios);
  std::atomic<bool> stop{false};
  judge.stop_on(&stop);
  const Design d = study.base;
  (void)judge.judge(d);
  EXPECT_FALSE(judge.interrupted());
  stop = true;
  (void)judge.judge(d);
  EXPECT_TRUE(judge.interrupted());
  std::vector<Design> group(kBatchLanes, d);
  std::vector<RobustOutcome> out(kBatchLanes);
  judge.judge_batch(group, out);
  EXPECT_TRUE(judge.interrupted());
  stop = false;
  judge.judge_batch(group, out);
  EXPECT_FALSE(judge.interrupted());
}

TEST(RobustInterrupt, ASweepStoppedMidDesignCountsOnlyWholeDesigns) {
  // 36 designs x 20,000 scenarios fit in one chunk of work: before the judges polled the stop,
  // the chunk ran to its end and the run was not even marked interrupted. The progress
  // callback's first call, as the run starts, sets the stop.
  const Study study = robust_study(20000);
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "--no-prune");
    std::atomic<bool> stop{false};
    SweepOptions options;
    options.jobs = 1;
    options.top = study.top;
    options.prune = prune;
    options.stop = &stop;
    options.progress = [&](const SweepProgress&) { stop = true; };
    const SweepResult r = run_sweep(study, options);
    EXPECT_TRUE(r.interrupted);
    EXPECT_LT(r.counts.evaluated(), r.counts.total);
  }
}

TEST(RobustInterrupt, ProgressCountsThePairsOfEveryDesignJudged) {
  // No geometric constraint: every one of the 36 raw designs is judged in the 300 scenarios.
  const Study study = robust_study(300);
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "--no-prune");
    SweepOptions options;
    options.jobs = 2;
    options.top = study.top;
    options.prune = prune;
    SweepProgress last;
    options.progress = [&](const SweepProgress& p) { last = p; };
    const SweepResult r = run_sweep(study, options);
    ASSERT_FALSE(r.interrupted);
    EXPECT_EQ(last.designs, 36u);
    EXPECT_EQ(last.pairs, 36u * 300u);
    EXPECT_EQ(last.pairs_estimated, last.pairs);  // all the work done: the estimate is exact
  }
}

}  // namespace
}  // namespace drivesweep
