#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/results_files.hpp"

namespace drivesweep {

std::string results_csv(const Study& study, const SweepResult& result) {
  const auto params = result_parameters(study);
  const auto metrics = result_metrics(study);
  std::ostringstream out;
  out << "rank";
  for (const ParameterInfo* p : params) out << ',' << p->name;
  for (Metric m : metrics) out << ',' << to_string(m);
  out << '\n';
  for (const Candidate& c : result.candidates) {
    out << c.rank;
    for (const ParameterInfo* p : params) out << ',' << format_value(c.design.*p->member);
    for (Metric m : metrics) {
      out << ',';
      if (info(m).is_boolean) {
        out << (c.metrics[m] != 0.0 ? "true" : "false");
      } else if (auto v = finite_or_none(c.metrics[m])) {
        out << format_value(*v);
      }
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace drivesweep
