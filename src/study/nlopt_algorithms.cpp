#include "drivesweep/study/nlopt_algorithms.hpp"

#include <array>

namespace drivesweep {
namespace {

using S = AlgorithmScope;
constexpr std::array<AlgorithmInfo, 19> kAlgorithms{{
    {"LN_COBYLA", S::local, true, false, 1,
     "Powell's COBYLA: linear models, nonlinear constraints"},
    {"LN_BOBYQA", S::local, false, false, 1, "Powell's BOBYQA: quadratic models, bounds only"},
    {"LN_NEWUOA_BOUND", S::local, false, false, 2, "Powell's NEWUOA with bounds"},
    {"LN_PRAXIS", S::local, false, false, 1, "Brent's principal-axis method"},
    {"LN_NELDERMEAD", S::local, false, false, 1, "Nelder-Mead simplex"},
    {"LN_SBPLX", S::local, false, false, 1, "Rowan's Subplex"},
    {"GN_DIRECT", S::global, false, false, 1, "DIRECT (dividing rectangles)"},
    {"GN_DIRECT_L", S::global, false, false, 1, "locally biased DIRECT"},
    {"GN_DIRECT_L_RAND", S::global, false, false, 1, "locally biased DIRECT, randomised"},
    {"GN_DIRECT_NOSCAL", S::global, false, false, 1, "DIRECT without rescaling"},
    {"GN_DIRECT_L_NOSCAL", S::global, false, false, 1, "DIRECT-L without rescaling"},
    {"GN_ORIG_DIRECT", S::global, true, false, 1, "Gablonsky's original DIRECT"},
    {"GN_ORIG_DIRECT_L", S::global, true, false, 1, "Gablonsky's original DIRECT-L"},
    {"GN_CRS2_LM", S::global, false, false, 1, "controlled random search with local mutation"},
    {"GN_ISRES", S::global, true, false, 1, "improved stochastic ranking evolution strategy"},
    {"GN_ESCH", S::global, false, false, 1, "evolutionary strategy"},
    {"AUGLAG", S::augmented, true, true, 1, "augmented Lagrangian around a local algorithm"},
    {"G_MLSL", S::global, false, true, 1, "multi-level single-linkage multistart"},
    {"G_MLSL_LDS", S::global, false, true, 1, "MLSL with low-discrepancy starts"},
}};

std::string join(bool (*keep)(const AlgorithmInfo&)) {
  std::string out;
  for (const AlgorithmInfo& a : kAlgorithms) {
    if (!keep(a)) continue;
    if (!out.empty()) out += ", ";
    out += a.name;
  }
  return out;
}

}  // namespace

std::span<const AlgorithmInfo> nlopt_algorithms() noexcept { return kAlgorithms; }

const AlgorithmInfo* find_algorithm(std::string_view name) noexcept {
  for (const AlgorithmInfo& a : kAlgorithms) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

bool is_gradient_algorithm_name(std::string_view name) noexcept {
  return name.size() > 3 && (name[0] == 'L' || name[0] == 'G') && name[1] == 'D' && name[2] == '_';
}

std::string algorithm_names(bool constrained_only) {
  return constrained_only ? join([](const AlgorithmInfo& a) { return a.takes_constraints; })
                          : join([](const AlgorithmInfo&) { return true; });
}

std::string local_algorithm_names() {
  return join([](const AlgorithmInfo& a) { return a.scope == AlgorithmScope::local; });
}

}  // namespace drivesweep
