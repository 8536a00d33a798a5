#pragma once
// What a study file gives, whether or not each value read: the rules between sections judge
// what the file gives, so that a value that failed to read is reported once, not again as
// missing.

#include <set>
#include <string>
#include <string_view>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"
#include "study/metric_needs.hpp"

namespace drivesweep {

struct StudyGivens {
  explicit StudyGivens(const JsonField& study_root) : root(study_root) {}

  const JsonField& root;               // the study document's top level
  bool model_unread = false;           // "model" given but not read: what it allows is unknown
  std::set<std::string> set_by_parts;  // the parameters the part axes set

  // Whether the file gives the parameter, valid or not, itself or through a part axis.
  [[nodiscard]] bool parameter(std::string_view name) const;
  // Whether the file gives /constraints/belts/<axle>, valid or not: a metric of a belt that
  // failed to read is not reported as needing it too.
  [[nodiscard]] bool belt(std::string_view axle) const;
  // Where /parameters/NAME is, given in the file or not.
  [[nodiscard]] JsonPlace parameter_place(std::string_view name) const;
  // Why `model` does not allow the parameter; "" when it does or the model is unread.
  [[nodiscard]] std::string model_rule(DriveModel model, const ParameterInfo& info) const;
  // What the study gives that some metrics need.
  [[nodiscard]] MetricInputs metric_inputs(const Study& study) const;
};

}  // namespace drivesweep
