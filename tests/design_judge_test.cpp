// The two judges behind DesignJudge against each other and against the one-design model: the
// nominal judge gives, for a batch of designs, what compute_metrics and the study's limit give
// one design at a time (checked here by hand); a judge across one scenario, which is the nominal
// values themselves, judges every design as the nominal judge does; and the nominal view of an
// uncertain study's evaluation judges as the nominal study does, with no scenarios or baseline.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// A small grid with one limit that some designs fail. `uncertainty`: the study's uncertainty
// block, or empty.
Study judged_study(const std::string& uncertainty) {
  return test::study_from(R"({"name": "judges", "parameters": {
      "gearbox_reduction": [7, 11, 15, 19, 23, 27],
      "front_wheel_diameter_in": [2.5, 3],
      "rear_wheel_diameter_in": [2.5, 3],
      "current_limit_a": [30, 40, 70],
      "friction_coefficient": 1.1},
    "constraints": {"limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16})" +
                          uncertainty + "}");
}

std::vector<Design> grid_designs(const Study& study) {
  const Grid grid(study);
  std::vector<Design> designs(grid.size());
  for (std::uint64_t i = 0; i < grid.size(); ++i) grid.design_at(i, designs[i]);
  return designs;
}

// Judges `designs` in batches of kBatchLanes (a last, partial one too).
std::vector<Judgement> judge_all(DesignJudge& judge, const Evaluator& evaluator,
                                 const std::vector<Design>& designs) {
  std::vector<Judgement> out(designs.size());
  std::vector<BeltFits> belts;
  for (const Design& d : designs) belts.push_back(evaluator.fit_belts(d));
  for (std::size_t begin = 0; begin < designs.size(); begin += kBatchLanes) {
    const std::size_t n = std::min(kBatchLanes, designs.size() - begin);
    judge.judge_batch(std::span(designs).subspan(begin, n), std::span(belts).subspan(begin, n),
                      std::span(out).subspan(begin, n));
  }
  return out;
}

TEST(DesignJudge, NominalJudgeGivesEachDesignTheOneDesignModelsVerdictAndObjective) {
  const Study study = judged_study("");
  const StudyEvaluation evaluation(study);
  const std::unique_ptr<DesignJudge> judge = evaluation.make_judge();
  EXPECT_TRUE(judge->judges_nominal_metrics());
  EXPECT_EQ(judge->scenario_count(), 0u);
  const std::vector<Design> designs = grid_designs(study);
  ASSERT_EQ(designs.size() % kBatchLanes, 0u);
  const std::vector<Design> odd(designs.begin(), designs.begin() + 13);  // a partial last batch
  for (const std::vector<Design>* set : {&designs, &odd}) {
    const std::vector<Judgement> got = judge_all(*judge, evaluation.nominal(), *set);
    std::size_t feasible = 0, failing_limit = 0;
    for (std::size_t i = 0; i < set->size(); ++i) {
      const Metrics m = compute_metrics((*set)[i], study.simulation, study.distance_m);
      const double t = m[Metric::time_to_distance_s];
      // By hand: the limit traction_ratio >= 1, then the objective reached.
      const Verdict expected = !(m[Metric::traction_ratio] >= 1.0) ? Verdict::limits
                               : std::isfinite(t)                  ? Verdict::feasible
                                                                   : Verdict::unreachable;
      EXPECT_EQ(got[i].rejection.verdict, expected) << "design " << i;
      if (expected == Verdict::limits) ++failing_limit;
      if (expected != Verdict::feasible) continue;
      ++feasible;
      EXPECT_EQ(got[i].objective, t);
      EXPECT_EQ(got[i].key.objective, test::rounded_to_40_bits(t));
    }
    if (set == &designs) {
      EXPECT_GT(feasible, 0u);
      EXPECT_GT(failing_limit, 0u) << "the study should reject some designs by its limit";
    }
  }
}

TEST(DesignJudge, AcrossOneScenarioAtTheNominalValuesJudgesAsTheNominalJudge) {
  // The one scenario is the nominal friction: every design's statistic is its nominal objective.
  const Study nominal = judged_study("");
  const Study uncertain =
      judged_study(R"(, "uncertainty": {"parameters": {"friction_coefficient": [1.1]}})");
  const StudyEvaluation nominal_evaluation(nominal);
  const StudyEvaluation uncertain_evaluation(uncertain);
  const std::unique_ptr<DesignJudge> at_nominal = nominal_evaluation.make_judge();
  const std::unique_ptr<DesignJudge> across = uncertain_evaluation.make_judge();
  EXPECT_FALSE(across->judges_nominal_metrics());
  EXPECT_EQ(across->scenario_count(), 1u);
  const std::vector<Design> designs = grid_designs(nominal);
  const std::vector<Judgement> a = judge_all(*at_nominal, nominal_evaluation.nominal(), designs);
  const std::vector<Judgement> b = judge_all(*across, uncertain_evaluation.nominal(), designs);
  for (std::size_t i = 0; i < designs.size(); ++i) {
    SCOPED_TRACE(testing::Message() << "design " << i);
    EXPECT_EQ(b[i].rejection.verdict, a[i].rejection.verdict);
    EXPECT_EQ(b[i].rejection.limit, a[i].rejection.limit);
    EXPECT_EQ(b[i].nominal_metrics, nullptr);
    if (a[i].rejection.verdict != Verdict::feasible) continue;
    EXPECT_EQ(b[i].objective, a[i].objective);
    EXPECT_EQ(b[i].key.objective, a[i].key.objective);
    EXPECT_EQ(b[i].key.secondary, a[i].key.secondary);
  }
}

TEST(DesignJudge, EachScenarioIsHeardOnceInOrder) {
  const Study uncertain =
      judged_study(R"(, "uncertainty": {"parameters": {"friction_coefficient": [0.6, 0.9, 1.1]}})");
  const StudyEvaluation evaluation(uncertain);
  const Design d = grid_designs(uncertain)[5];
  std::vector<double> heard;
  const DesignJudge::ScenarioListener hear = [&](const Design& s, const Metrics& m) {
    heard.push_back(s.friction_coefficient);
    EXPECT_EQ(
        m[Metric::time_to_distance_s],
        compute_metrics(s, uncertain.simulation, uncertain.distance_m)[Metric::time_to_distance_s]);
  };
  const Judgement across = evaluation.make_judge()->judge_each_scenario(d, hear);
  EXPECT_EQ(heard, (std::vector<double>{0.6, 0.9, 1.1}));
  EXPECT_TRUE(std::isfinite(across.objective));

  heard.clear();
  const StudyEvaluation view = StudyEvaluation::nominal_view(evaluation);
  const Judgement at_nominal = view.make_judge()->judge_each_scenario(d, hear);
  EXPECT_EQ(heard, (std::vector<double>{1.1}));
  ASSERT_NE(at_nominal.nominal_metrics, nullptr);
  EXPECT_EQ(
      at_nominal.objective,
      compute_metrics(d, uncertain.simulation, uncertain.distance_m)[Metric::time_to_distance_s]);
}

// The uncertain study's limit holds with a probability and its objective is a percentile: what
// the nominal study drops, which the nominal view must not read.
TEST(DesignJudge, NominalViewJudgesAsTheNominalStudyWithoutScenariosOrBaseline) {
  Study uncertain =
      judged_study(R"(, "uncertainty": {"parameters": {"friction_coefficient": [0.6, 1.1]}})");
  uncertain.baseline = Baseline{};
  uncertain.constraints.limits[0].probability = 0.5;
  uncertain.objective->statistic = parse_statistic("p50");
  const StudyEvaluation evaluation(uncertain);
  const StudyEvaluation view = StudyEvaluation::nominal_view(evaluation);
  EXPECT_TRUE(evaluation.has_baseline());
  EXPECT_FALSE(view.has_baseline());
  EXPECT_FALSE(view.across_scenarios());
  EXPECT_EQ(&view.study(), &uncertain);
  const Study nominal = nominal_study(uncertain);
  const Evaluator reference(nominal);
  for (const Design& d : grid_designs(uncertain)) {
    const Evaluation want = reference.evaluate(d);
    const Evaluation got = view.nominal().evaluate(d);
    EXPECT_EQ(got.verdict, want.verdict);
    if (want.verdict != Verdict::feasible) continue;
    EXPECT_EQ(view.nominal().rank_key(got.metrics).objective,
              reference.rank_key(want.metrics).objective);
    EXPECT_EQ(view.nominal().rank_key(got.metrics).secondary,
              reference.rank_key(want.metrics).secondary);
  }
}

}  // namespace
}  // namespace drivesweep
