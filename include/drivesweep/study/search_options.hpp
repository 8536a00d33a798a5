#pragma once
// The settings of an NLopt search, `"search": {"method": "nlopt", ...}` in a study file.

#include <cstdint>
#include <string>
#include <vector>

namespace drivesweep {

struct SearchOptions {
  std::string algorithm = "LN_COBYLA";  // NLopt's own name (nlopt_algorithms.hpp)
  // The subsidiary optimiser of AUGLAG, G_MLSL and G_MLSL_LDS; ignored by the others.
  std::string local_algorithm = "LN_BOBYQA";
  bool local_algorithm_given = false;  // the study set local_algorithm itself
  int max_evaluations = 2000;          // the budget of all the NLopt runs of a search; > 0
  double relative_tolerance = 1e-10;   // NLopt's xtol_rel and ftol_rel; in (0, 1)
  std::uint64_t seed = 1;              // nlopt::srand and the seeded start points
  int starts = 4;                      // runs on the relaxation (multistart); 1..1000

  // A setting its rule does not allow.
  struct SettingProblem {
    std::string field;  // "max_evaluations"
    std::string value;  // as text, "0"
    std::string rule;   // "must be a whole number >= 1"
  };
  // Every problem at once: unknown or unusable algorithm names, a local_algorithm that is not a
  // local derivative-free one, numbers out of range. Empty for the defaults.
  [[nodiscard]] std::vector<SettingProblem> validate() const;
};

inline constexpr int kMaxStarts = 1000;

}  // namespace drivesweep
