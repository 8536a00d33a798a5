#include "drivesweep/report/results_csv.hpp"

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {
namespace {

// A text field of the CSV (RFC 4180): quoted, its quotes doubled, when it holds a comma, a quote
// or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

ResultsCsvWriter::ResultsCsvWriter(const Study& study, const std::vector<std::string>& extra)
    : parts_(study),
      kinds_(parts_.kinds(false)),
      parameters_(result_parameters(study)),
      metrics_(result_metrics(study)) {
  out_ << "rank";
  for (const std::size_t k : kinds_) out_ << ',' << csv_field(parts_.axis(k).part_kind);
  for (const ParameterInfo* p : parameters_) out_ << ',' << p->name;
  for (Metric m : metrics_) out_ << ',' << to_string(m);
  for (const std::string& e : extra) out_ << ',' << e;
  out_ << '\n';
}

void ResultsCsvWriter::add_row(std::size_t rank, std::uint64_t grid_index, const Design& d,
                               const Metrics& m, const std::vector<std::string>& extra) {
  out_ << rank;
  for (const std::string& name : parts_.names_at(kinds_, grid_index))
    out_ << ',' << csv_field(name);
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
    for (const Candidate& c : result.candidates)
      csv.add_row(c.rank, c.grid_index, c.design, c.metrics);
    return csv.text();
  }
  // An uncertain study's rows end with their values across the scenarios.
  ResultsCsvWriter csv(study, robust_csv_headers(study));
  for (const Candidate& c : result.candidates) {
    csv.add_row(c.rank, c.grid_index, c.design, c.metrics, robust_csv_values(c));
  }
  return csv.text();
}

}  // namespace drivesweep
