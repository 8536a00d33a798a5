#include "drivesweep/report/results_json.hpp"

#include <cstdio>

#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_json.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json counts_json(const Counts& c) {
  ordered_json rejected = ordered_json::object();
  for (Verdict v :
       {Verdict::ride_height, Verdict::wheel_speed_match, Verdict::limits, Verdict::unreachable}) {
    rejected[std::string(to_string(v))] = c.rejected(v);
  }
  return {{"total", c.total}, {"feasible", c.feasible}, {"rejected", rejected}};
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

ordered_json results_json_object(const Study& study, const SweepResult& result,
                                 const DesignReview& review) {
  const auto params = result_parameters(study);
  const auto metrics = result_metrics(study);
  ordered_json j;
  j["study"] = study.name;
  j["tool"] = "drivesweep";
  j["version"] = DRIVESWEEP_VERSION;
  j["study_hash"] = hex(study.hash);
  j["interrupted"] = result.interrupted;
  j["counts"] = counts_json(result.counts);
  ordered_json candidates = ordered_json::array();
  for (const Candidate& c : result.candidates) {
    candidates.push_back({{"rank", c.rank},
                          {"grid_index", c.grid_index},
                          {"parameters", parameters_json(c.design, params)},
                          {"metrics", metrics_json(c.metrics, metrics)}});
  }
  j["candidates"] = std::move(candidates);
  add_review_json(study, review, j);  // "pareto" and "sensitivity", when the study asks
  return j;
}

std::string results_json(const Study& study, const SweepResult& result,
                         const DesignReview& review) {
  return results_json_object(study, result, review).dump(2) + "\n";
}

}  // namespace drivesweep
