// Tests of the NLopt boundary. Expected values are hand-computed: the
// minimum of a shifted quadratic, its constrained minimum on a bound of the constraint.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/study/nlopt_algorithms.hpp"

namespace drivesweep {
namespace {

// (x0 - 0.3)^2 + (x1 - 0.6)^2 on [0, 1]^2: minimum 0 at (0.3, 0.6).
NloptProblem quadratic(int* calls = nullptr) {
  NloptProblem p;
  p.lower = {0.0, 0.0};
  p.upper = {1.0, 1.0};
  p.objective = [calls](std::span<const double> x) {
    if (calls != nullptr) ++*calls;
    return (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.6) * (x[1] - 0.6);
  };
  return p;
}

NloptSettings settings(const std::string& algorithm, int max_evaluations = 2000) {
  NloptSettings s;
  s.algorithm = algorithm;
  s.max_evaluations = max_evaluations;
  s.relative_tolerance = 1e-10;
  return s;
}

TEST(NloptRunner, CobylaFindsTheMinimumOfAQuadratic) {
  const NloptSummary s = run_nlopt(quadratic(), settings("LN_COBYLA"), {0.9, 0.1});
  EXPECT_TRUE(s.succeeded());
  EXPECT_NEAR(s.x[0], 0.3, 1e-7);
  EXPECT_NEAR(s.x[1], 0.6, 1e-7);
  EXPECT_GT(s.evaluations, 0);
  EXPECT_LE(s.evaluations, 2000);
}

TEST(NloptRunner, CobylaHoldsAnInequalityConstraint) {
  NloptProblem p = quadratic();
  p.constraints.push_back([](std::span<const double> x) { return 0.5 - x[0]; });  // x0 >= 0.5
  const NloptSummary s = run_nlopt(p, settings("LN_COBYLA"), {0.9, 0.9});
  EXPECT_NEAR(s.x[0], 0.5, 1e-6);  // the constrained minimum sits on x0 = 0.5
  EXPECT_NEAR(s.x[1], 0.6, 1e-6);
}

// Runs that share a budget make, all together, at most its evaluations: the objective's own
// count says so. The run that spends the last one ends budget_reached, and a run started with
// nothing left calls the objective not once.
TEST(NloptRunner, RunsSharingABudgetMakeAtMostItsEvaluations) {
  for (const char* algorithm : {"LN_COBYLA", "LN_NELDERMEAD", "AUGLAG", "G_MLSL_LDS"}) {
    SCOPED_TRACE(algorithm);
    int calls = 0;
    const NloptProblem p = quadratic(&calls);
    EvaluationBudget budget(50);
    NloptSettings s = settings(algorithm, 1000000);
    s.local_algorithm = "LN_BOBYQA";
    s.budget = &budget;
    const NloptSummary first = run_nlopt(p, s, {0.9, 0.1});
    const NloptSummary second = run_nlopt(p, s, {0.1, 0.9});
    EXPECT_EQ(calls, 50);  // neither run converges to 1e-10 in 50 evaluations
    EXPECT_EQ(budget.spent(), 50u);
    EXPECT_EQ(first.evaluations + second.evaluations, 50);
    EXPECT_EQ(second.termination, Termination::budget_reached);
    const NloptSummary third = run_nlopt(p, s, {0.5, 0.5});
    EXPECT_EQ(calls, 50);
    EXPECT_EQ(third.evaluations, 0);
    EXPECT_EQ(third.termination, Termination::budget_reached);
    EXPECT_TRUE(third.succeeded());  // a point is returned, as after maxeval_reached
  }
}

// A run that converges leaves the rest of the budget to the next.
TEST(NloptRunner, AConvergedRunSpendsOnlyWhatItUsed) {
  int calls = 0;
  EvaluationBudget budget(100000);
  NloptSettings s = settings("LN_COBYLA", 10);  // a budget replaces the per-run maxeval
  s.budget = &budget;
  const NloptSummary r = run_nlopt(quadratic(&calls), s, {0.9, 0.1});
  EXPECT_NE(r.termination, Termination::budget_reached);
  EXPECT_GT(r.evaluations, 10);
  EXPECT_EQ(budget.spent(), static_cast<std::uint64_t>(calls));
  EXPECT_EQ(budget.remaining(), 100000u - static_cast<std::uint64_t>(calls));
}

TEST(EvaluationBudget, TellsItsObserverOfEveryEvaluationAndKeepsTheBestFeasible) {
  std::vector<std::uint64_t> seen;
  EvaluationBudget budget(3, true, [&](const EvaluationBudget& b) { seen.push_back(b.spent()); });
  budget.offer_feasible(2.0);
  budget.offer_feasible(5.0);
  budget.offer_feasible(4.0);  // maximising: 5 stays
  ASSERT_TRUE(budget.best());
  EXPECT_EQ(*budget.best(), 5.0);
  EXPECT_TRUE(budget.try_spend());
  EXPECT_TRUE(budget.try_spend());
  EXPECT_TRUE(budget.try_spend());
  EXPECT_FALSE(budget.try_spend());
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3}));
  EvaluationBudget minimising(1);
  minimising.offer_feasible(2.0);
  minimising.offer_feasible(1.0);
  EXPECT_EQ(*minimising.best(), 1.0);
}

// Every algorithm in the table is accepted by this NLopt build and gets near the minimum.
TEST(NloptRunner, EveryListedAlgorithmRunsOnAQuadratic) {
  for (const AlgorithmInfo& a : nlopt_algorithms()) {
    NloptSettings s = settings(std::string(a.name), 3000);
    s.local_algorithm = "LN_BOBYQA";
    const NloptSummary r = run_nlopt(quadratic(), s, {0.9, 0.1});
    EXPECT_TRUE(r.succeeded()) << a.name << ": " << r.brief_report();
    EXPECT_NEAR(r.value, 0.0, 1e-3) << a.name;
  }
}

TEST(NloptRunner, AlgorithmsThatTakeNoConstraintsAreRefusedByName) {
  NloptProblem p = quadratic();
  p.constraints.push_back([](std::span<const double> x) { return 0.5 - x[0]; });
  for (const AlgorithmInfo& a : nlopt_algorithms()) {
    NloptSettings s = settings(std::string(a.name), 500);
    if (a.takes_constraints) {
      EXPECT_NO_THROW((void)run_nlopt(p, s, {0.9, 0.9})) << a.name;
      continue;
    }
    try {
      (void)run_nlopt(p, s, {0.9, 0.9});
      ADD_FAILURE() << a.name << " took a constraint";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(a.name) + " cannot take constraints"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(NloptRunner, UnknownAlgorithmIsAnInvalidArgument) {
  EXPECT_THROW((void)run_nlopt(quadratic(), settings("LN_COBYLAA"), {0.5, 0.5}),
               std::invalid_argument);
}

struct Boom : std::runtime_error {
  using std::runtime_error::runtime_error;
};

TEST(NloptRunner, ACallbackExceptionStopsTheRunAndIsRethrownUnchanged) {
  int calls = 0;
  NloptProblem p = quadratic();
  p.objective = [&calls](std::span<const double> x) {
    if (++calls == 5) throw Boom("model exploded at call 5");
    return x[0] * x[0];
  };
  try {
    (void)run_nlopt(p, settings("LN_COBYLA"), {0.9, 0.9});
    FAIL() << "no exception";
  } catch (const Boom& e) {
    EXPECT_STREQ(e.what(), "model exploded at call 5");
  }
  EXPECT_EQ(calls, 5);  // NLopt made no further call after the throw
}

TEST(NloptRunner, AConstraintExceptionIsRethrownToo) {
  NloptProblem p = quadratic();
  p.constraints.push_back([](std::span<const double>) -> double { throw Boom("constraint"); });
  EXPECT_THROW((void)run_nlopt(p, settings("LN_COBYLA"), {0.9, 0.9}), Boom);
}

TEST(NloptRunner, TheStopFlagForcesAStopAndKeepsTheBestPoint) {
  std::atomic<bool> stop{false};
  int calls = 0;
  NloptProblem p = quadratic();
  p.objective = [&](std::span<const double> x) {
    if (++calls == 10) stop = true;
    return (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.6) * (x[1] - 0.6);
  };
  NloptSettings s = settings("LN_COBYLA");
  s.stop = &stop;
  const NloptSummary r = run_nlopt(p, s, {0.9, 0.1});
  EXPECT_EQ(r.termination, Termination::forced_stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.evaluations, 10);
  EXPECT_EQ(calls, 10);
  EXPECT_LT(r.value, 0.36 + 0.25);  // no worse than the start (0.6^2 + 0.5^2)
}

TEST(NloptRunner, AnEvaluationTheStopCutShortNeverReachesNlopt) {
  // The tenth evaluation sees the stop half-way (as a design's scenarios cut short do) and
  // returns what it has: a value better than any point's. NLopt must stop without taking it.
  std::atomic<bool> stop{false};
  int calls = 0;
  NloptProblem p = quadratic();
  p.objective = [&](std::span<const double> x) {
    if (++calls == 10) {
      stop = true;
      return -1e9;
    }
    return (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.6) * (x[1] - 0.6);
  };
  NloptSettings s = settings("LN_COBYLA");
  s.stop = &stop;
  const NloptSummary r = run_nlopt(p, s, {0.9, 0.1});
  EXPECT_EQ(r.termination, Termination::forced_stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(calls, 10);
  EXPECT_GE(r.value, 0.0);  // a true value of the quadratic, never the cut-short -1e9
}

TEST(NloptRunner, NonFiniteValuesReachNloptAsAFinitePenalty) {
  NloptProblem nan_everywhere = quadratic();
  nan_everywhere.objective = [](std::span<const double>) { return std::nan(""); };
  const NloptSummary all = run_nlopt(nan_everywhere, settings("LN_COBYLA", 50), {0.5, 0.5});
  EXPECT_EQ(all.value, kNloptPenalty);  // what NLopt saw: the finite penalty, never NaN

  NloptProblem p = quadratic();
  const NloptFunction inner = p.objective;
  p.objective = [inner](std::span<const double> x) {
    return x[0] > 0.7 ? std::numeric_limits<double>::infinity() : inner(x);
  };
  const NloptSummary r = run_nlopt(p, settings("LN_COBYLA"), {0.5, 0.1});
  EXPECT_TRUE(r.succeeded());
  EXPECT_NEAR(r.x[0], 0.3, 1e-6);
  EXPECT_NEAR(r.x[1], 0.6, 1e-6);
}

TEST(NloptRunner, TheSameSeedRepeatsAStochasticRunExactly) {
  NloptSettings s = settings("GN_ISRES", 400);
  s.seed = 42;
  const NloptSummary a = run_nlopt(quadratic(), s, {0.9, 0.1});
  const NloptSummary b = run_nlopt(quadratic(), s, {0.9, 0.1});
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.value, b.value);
  s.seed = 43;
  const NloptSummary c = run_nlopt(quadratic(), s, {0.9, 0.1});
  EXPECT_NE(a.x, c.x);
}

TEST(NloptSummary, RoundoffLimitedIsAFlaggedSuccess) {
  NloptSummary s;
  s.termination = Termination::roundoff_limited;
  EXPECT_TRUE(s.succeeded());
  EXPECT_TRUE(s.flagged());
  EXPECT_NE(s.brief_report().find("round-off limited"), std::string::npos);
  s.termination = Termination::failure;
  EXPECT_FALSE(s.succeeded());
  s.termination = Termination::xtol_reached;
  EXPECT_TRUE(s.succeeded());
  EXPECT_FALSE(s.flagged());
  EXPECT_EQ(to_string(Termination::maxeval_reached), "maxeval_reached");
}

TEST(NloptAlgorithms, GradientNamesAreRecognised) {
  EXPECT_TRUE(is_gradient_algorithm_name("LD_MMA"));
  EXPECT_TRUE(is_gradient_algorithm_name("GD_STOGO"));
  EXPECT_FALSE(is_gradient_algorithm_name("LN_COBYLA"));
  EXPECT_EQ(find_algorithm("LD_MMA"), nullptr);
  ASSERT_NE(find_algorithm("LN_COBYLA"), nullptr);
  EXPECT_TRUE(find_algorithm("LN_COBYLA")->takes_constraints);
  EXPECT_FALSE(find_algorithm("LN_BOBYQA")->takes_constraints);
}

}  // namespace
}  // namespace drivesweep
