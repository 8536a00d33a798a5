// The only file that includes nlopt.hpp.

#include "drivesweep/search/nlopt_runner.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <stdexcept>

#include "drivesweep/study/nlopt_algorithms.hpp"
#include "drivesweep/sweep/stop_request.hpp"

namespace drivesweep {
namespace {

// What every callback of one run shares.
struct RunState {
  nlopt::opt* opt = nullptr;
  const std::atomic<bool>* stop = nullptr;
  EvaluationBudget* budget = nullptr;
  std::exception_ptr error;  // the first exception a callback threw
  int evaluations = 0;
  bool interrupted = false;
  bool budget_spent = false;  // stopped because the budget had no evaluation left

  void force_stop() noexcept {
    try {
      opt->force_stop();  // also stops a subsidiary (AUGLAG, MLSL) optimiser
    } catch (...) {
      // nlopt_set_force_stop cannot fail; nothing to do if it did.
    }
  }
};

struct Callback {
  const NloptFunction* function = nullptr;
  RunState* state = nullptr;
  bool is_objective = false;
};

// The C callback NLopt calls. Never lets an exception into NLopt's C code, never returns NaN or
// infinity, and polls the stop flag before and after each evaluation (a long evaluation that
// saw the flag gives up half-way: its value is then dropped).
double call_back(unsigned n, const double* x, double* gradient, void* data) noexcept {
  auto& cb = *static_cast<Callback*>(data);
  RunState& s = *cb.state;
  if (gradient != nullptr) std::fill(gradient, gradient + n, 0.0);  // derivative-free only
  if (s.error || s.interrupted || s.budget_spent) return kNloptPenalty;
  if (cb.is_objective && stop_requested(s.stop)) {
    s.interrupted = true;
    s.force_stop();
    return kNloptPenalty;
  }
  try {
    if (cb.is_objective) {
      if (s.budget != nullptr && !s.budget->try_spend()) {
        s.budget_spent = true;
        s.force_stop();
        return kNloptPenalty;
      }
      ++s.evaluations;
    }
    const double v = (*cb.function)(std::span<const double>(x, n));
    if (stop_requested(s.stop)) {
      // Stopped while the function ran (it may have given up half-way): its value counts for
      // nothing, and NLopt stops now.
      s.interrupted = true;
      s.force_stop();
      return kNloptPenalty;
    }
    return std::isfinite(v) ? v : kNloptPenalty;
  } catch (...) {
    s.error = std::current_exception();
    s.force_stop();
    return kNloptPenalty;
  }
}

Termination from_result(nlopt::result r) noexcept {
  switch (r) {
    case nlopt::SUCCESS:
      return Termination::success;
    case nlopt::STOPVAL_REACHED:
      return Termination::stopval_reached;
    case nlopt::FTOL_REACHED:
      return Termination::ftol_reached;
    case nlopt::XTOL_REACHED:
      return Termination::xtol_reached;
    case nlopt::MAXEVAL_REACHED:
      return Termination::maxeval_reached;
    case nlopt::MAXTIME_REACHED:
      return Termination::maxtime_reached;
    case nlopt::ROUNDOFF_LIMITED:
      return Termination::roundoff_limited;
    case nlopt::FORCED_STOP:
      return Termination::forced_stop;
    case nlopt::INVALID_ARGS:
      return Termination::invalid_args;
    case nlopt::OUT_OF_MEMORY:
      return Termination::out_of_memory;
    default:
      return Termination::failure;
  }
}

nlopt::opt make_opt(const std::string& algorithm, unsigned n) {
  try {
    return nlopt::opt(algorithm.c_str(), n);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("\"" + algorithm + "\" is not an NLopt algorithm");
  }
}

// NLopt's maxeval: what is left of the budget, else the settings' own.
int max_evaluations(const NloptSettings& s) {
  if (s.budget == nullptr) return s.max_evaluations;
  constexpr std::uint64_t kMaxInt = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  return static_cast<int>(std::min(s.budget->remaining(), kMaxInt));
}

void configure(nlopt::opt& opt, const NloptProblem& p, const NloptSettings& s) {
  opt.set_lower_bounds(p.lower);
  opt.set_upper_bounds(p.upper);
  opt.set_maxeval(max_evaluations(s));
  opt.set_xtol_rel(s.relative_tolerance);
  opt.set_ftol_rel(s.relative_tolerance);
  if (!p.initial_step.empty()) opt.set_initial_step(p.initial_step);
  const AlgorithmInfo* info = find_algorithm(s.algorithm);
  if (info != nullptr && info->needs_local) {
    nlopt::opt local = make_opt(s.local_algorithm, static_cast<unsigned>(p.lower.size()));
    local.set_xtol_rel(s.relative_tolerance);
    local.set_ftol_rel(s.relative_tolerance);
    local.set_maxeval(max_evaluations(s));
    if (!p.initial_step.empty()) local.set_initial_step(p.initial_step);
    opt.set_local_optimizer(local);
  }
}

// Runs optimize() and turns NLopt's exceptions back into its result code.
Termination optimize(nlopt::opt& opt, std::vector<double>& x, double& value, std::string& message) {
  try {
    return from_result(opt.optimize(x, value));
  } catch (const nlopt::roundoff_limited&) {
    return Termination::roundoff_limited;
  } catch (const nlopt::forced_stop&) {
    return Termination::forced_stop;
  } catch (const std::invalid_argument& e) {
    message = e.what();
    return Termination::invalid_args;
  } catch (const std::bad_alloc&) {
    return Termination::out_of_memory;
  } catch (const std::runtime_error& e) {
    message = e.what();
    return Termination::failure;
  }
}

}  // namespace

std::string_view to_string(Termination t) noexcept {
  switch (t) {
    case Termination::success:
      return "success";
    case Termination::stopval_reached:
      return "stopval_reached";
    case Termination::ftol_reached:
      return "ftol_reached";
    case Termination::xtol_reached:
      return "xtol_reached";
    case Termination::maxeval_reached:
      return "maxeval_reached";
    case Termination::maxtime_reached:
      return "maxtime_reached";
    case Termination::budget_reached:
      return "budget_reached";
    case Termination::roundoff_limited:
      return "roundoff_limited";
    case Termination::forced_stop:
      return "forced_stop";
    case Termination::failure:
      return "failure";
    case Termination::invalid_args:
      return "invalid_args";
    case Termination::out_of_memory:
      return "out_of_memory";
  }
  return "failure";
}

bool NloptSummary::succeeded() const noexcept {
  switch (termination) {
    case Termination::success:
    case Termination::stopval_reached:
    case Termination::ftol_reached:
    case Termination::xtol_reached:
    case Termination::maxeval_reached:
    case Termination::maxtime_reached:
    case Termination::budget_reached:
    case Termination::roundoff_limited:
      return true;
    default:
      return false;
  }
}

std::string NloptSummary::brief_report() const {
  std::string s = std::string(to_string(termination)) + " after " + std::to_string(evaluations) +
                  " evaluations";
  if (flagged()) s += " (round-off limited: a success, but check the point)";
  if (interrupted) s += " (interrupted)";
  if (!message.empty()) s += ": " + message;
  return s;
}

NloptSummary run_nlopt(const NloptProblem& problem, const NloptSettings& settings,
                       std::vector<double> start) {
  if (settings.budget != nullptr && settings.budget->exhausted()) {
    NloptSummary spent;  // NLopt's maxeval 0 would mean no limit at all
    spent.termination = Termination::budget_reached;
    spent.x = std::move(start);
    spent.value = kNloptPenalty;
    return spent;
  }
  const auto n = static_cast<unsigned>(problem.lower.size());
  nlopt::opt opt = make_opt(settings.algorithm, n);
  RunState state;
  state.opt = &opt;
  state.stop = settings.stop;
  state.budget = settings.budget;
  Callback objective{&problem.objective, &state, true};
  std::vector<Callback> constraints;
  constraints.reserve(problem.constraints.size());
  for (const NloptFunction& c : problem.constraints) constraints.push_back({&c, &state, false});

  configure(opt, problem, settings);
  opt.set_min_objective(call_back, &objective);
  for (Callback& c : constraints) {
    try {
      opt.add_inequality_constraint(call_back, &c, 0.0);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(settings.algorithm + " cannot take constraints; " +
                                  algorithm_names(true) + " can");
    }
  }
  for (std::size_t i = 0; i < start.size(); ++i) {
    start[i] = std::clamp(start[i], problem.lower[i], problem.upper[i]);
  }
  nlopt::srand(settings.seed);

  NloptSummary summary;
  summary.termination = optimize(opt, start, summary.value, summary.message);
  if (state.error) std::rethrow_exception(state.error);
  if (summary.termination == Termination::invalid_args) {
    throw std::invalid_argument(settings.algorithm + ": " + summary.message);
  }
  summary.x = std::move(start);
  summary.evaluations = state.evaluations;
  summary.interrupted = state.interrupted;
  // NLopt's maxeval was the budget's remainder: reaching it, or the last evaluation refused,
  // is the budget spent.
  const bool out_of_budget =
      state.budget_spent || (settings.budget != nullptr && settings.budget->exhausted() &&
                             summary.termination == Termination::maxeval_reached);
  if (out_of_budget && !state.interrupted) summary.termination = Termination::budget_reached;
  return summary;
}

}  // namespace drivesweep
