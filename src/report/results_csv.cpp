#include "drivesweep/report/results_csv.hpp"

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {

ResultsCsvWriter::ResultsCsvWriter(const Study& study, const std::vector<std::string>& extra)
    : parameters_(result_parameters(study)), metrics_(result_metrics(study)) {
  out_ << "rank";
  for (const ParameterInfo* p : parameters_) out_ << ',' << p->name;
  for (Metric m : metrics_) out_ << ',' << to_string(m);
  for (const std::string& e : extra) out_ << ',' << e;
  out_ << '\n';
}

void ResultsCsvWriter::add_row(std::size_t rank, const Design& d, const Metrics& m,
                               const std::vector<std::string>& extra) {
  out_ << rank;
  for (const ParameterInfo* p : parameters_) out_ << ',' << format_value(d.*p->member);
  for (Metric metric : metrics_) {
    out_ << ',';
    if (info(metric).is_boolean) {
      out_ << (m[metric] != 0.0 ? "true" : "false");
    } else if (auto v = finite_or_none(m[metric])) {
      out_ << format_value(*v);
    }
  }
  for (const std::string& e : extra) out_ << ',' << e;
  out_ << '\n';
}

std::string results_csv(const Study& study, const SweepResult& result) {
  if (!study.uncertainty) {
    ResultsCsvWriter csv(study);
    for (const Candidate& c : result.candidates) csv.add_row(c.rank, c.design, c.metrics);
    return csv.text();
  }
  // An uncertain study's rows end with their values across the scenarios.
  ResultsCsvWriter csv(study, robust_csv_headers(study));
  for (const Candidate& c : result.candidates) {
    csv.add_row(c.rank, c.design, c.metrics, robust_csv_values(c));
  }
  return csv.text();
}

}  // namespace drivesweep
