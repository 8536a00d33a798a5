#pragma once
// The NLopt algorithms drivesweep can drive: derivative-free ones only, as the drivetrain model
// gives no gradients. Capabilities are NLopt's (its "NLopt Algorithms" page; the LN_NEWUOA_BOUND
// and constraint limits are what NLopt 2.7 enforces).

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace drivesweep {

enum class AlgorithmScope { local, global, augmented };

struct AlgorithmInfo {
  std::string_view name;  // NLopt's name without the NLOPT_ prefix
  AlgorithmScope scope;
  bool takes_constraints;    // nonlinear inequality constraints
  bool needs_local;          // requires a local_algorithm (set_local_optimizer)
  unsigned min_dimension;    // LN_NEWUOA_BOUND needs 2 variables
  std::string_view summary;  // one line for reports
};

[[nodiscard]] std::span<const AlgorithmInfo> nlopt_algorithms() noexcept;
[[nodiscard]] const AlgorithmInfo* find_algorithm(std::string_view name) noexcept;

// True for NLopt names of gradient-based algorithms ("LD_MMA", "GD_STOGO", ...).
[[nodiscard]] bool is_gradient_algorithm_name(std::string_view name) noexcept;

// "LN_COBYLA, LN_BOBYQA, ..." for messages; only those taking constraints when asked.
[[nodiscard]] std::string algorithm_names(bool constrained_only = false);
// The local derivative-free algorithms a local_algorithm may name.
[[nodiscard]] std::string local_algorithm_names();

}  // namespace drivesweep
