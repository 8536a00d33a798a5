#include "support/study_text.hpp"

#include <utility>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep::test {
namespace {

void add_section(std::string& text, std::string_view key, std::string_view body) {
  if (body.empty()) return;
  if (text.size() > 1) text += ", ";
  text += '"';
  text += key;
  text += "\": {";
  text += body;
  text += '}';
}

}  // namespace

std::string StudyText::json() const {
  std::string text = "{";
  if (!name.empty()) text += "\"name\": \"" + name + '"';
  if (!model.empty())
    text += std::string(text.size() > 1 ? ", " : "") + "\"model\": \"" + model + '"';
  add_section(text, "parameters", parameters);
  add_section(text, "simulation", simulation);
  add_section(text, "constraints", constraints);
  add_section(text, "objective", objective);
  add_section(text, "search", search);
  if (top) add_section(text, "output", "\"top\": " + std::to_string(*top));
  add_section(text, "report", report);
  return text + "}";
}

StudyText shear_force_question(std::string name, std::string parameters) {
  return {.name = std::move(name),
          .parameters = std::move(parameters),
          .simulation = std::string(kExact5s),
          .constraints = std::string(kShearForceConstraints),
          .objective = std::string(kFastestTo16Ft)};
}

Study study_from(std::string_view text, const std::string& file) {
  return load_study(parse_json_text(text, file));
}

Study study_from(const StudyText& study, const std::string& file) {
  return study_from(study.json(), file);
}

}  // namespace drivesweep::test
