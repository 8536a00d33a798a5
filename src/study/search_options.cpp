#include "drivesweep/study/search_options.hpp"

#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/suggest.hpp"
#include "drivesweep/study/nlopt_algorithms.hpp"

namespace drivesweep {
namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// "; did you mean \"X\"? " or "; ", to go before the list of valid names.
std::string hinted(const std::string& did_you_mean) {
  return did_you_mean.empty() ? "; " : did_you_mean + " ";
}

// Why `name` cannot be the main algorithm, or "" when it can.
std::string algorithm_rule(const std::string& name) {
  if (find_algorithm(name) != nullptr) return "";
  if (is_gradient_algorithm_name(name)) {
    return "needs gradients, which the drivetrain model does not give; derivative-free ones: " +
           algorithm_names();
  }
  std::vector<std::string_view> names;
  for (const AlgorithmInfo& a : nlopt_algorithms()) names.push_back(a.name);
  return "not an NLopt algorithm drivesweep can use" + hinted(did_you_mean(name, names)) +
         "valid: " + algorithm_names();
}

std::string local_rule(const std::string& name) {
  const AlgorithmInfo* a = find_algorithm(name);
  if (a != nullptr && a->scope == AlgorithmScope::local) return "";
  std::vector<std::string_view> names;
  for (const AlgorithmInfo& info : nlopt_algorithms()) {
    if (info.scope == AlgorithmScope::local) names.push_back(info.name);
  }
  return "must be a local derivative-free NLopt algorithm" + hinted(did_you_mean(name, names)) +
         "valid: " + local_algorithm_names();
}

}  // namespace

std::vector<SearchOptions::SettingProblem> SearchOptions::validate() const {
  std::vector<SettingProblem> out;
  if (std::string rule = algorithm_rule(algorithm); !rule.empty()) {
    out.push_back({"algorithm", quoted(algorithm), rule});
  }
  const AlgorithmInfo* a = find_algorithm(algorithm);
  if (std::string rule = local_rule(local_algorithm); !rule.empty()) {
    out.push_back({"local_algorithm", quoted(local_algorithm), rule});
  } else if (local_algorithm_given && a != nullptr && !a->needs_local) {
    out.push_back(
        {"local_algorithm", quoted(local_algorithm),
         "only AUGLAG, G_MLSL and G_MLSL_LDS take a local algorithm; " + algorithm + " does not"});
  }
  if (!(max_evaluations >= 1)) {
    out.push_back(
        {"max_evaluations", std::to_string(max_evaluations), "must be a whole number >= 1"});
  }
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0)) {
    out.push_back({"relative_tolerance", format_value(relative_tolerance), "must be > 0 and < 1"});
  }
  if (!(starts >= 1 && starts <= kMaxStarts)) {
    out.push_back({"starts", std::to_string(starts), "must be a whole number from 1 to 1000"});
  }
  return out;
}

}  // namespace drivesweep
