// Tests of the strict JSON reader (include/drivesweep/io/json_field.hpp): member lookup and
// pointers, the unknown-key check, the typed reads and the lines they report.

#include "drivesweep/io/json_field.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// A parsed document and the Diagnostics its fields report to.
class Reading {
 public:
  explicit Reading(std::string_view text, const std::string& path = "s.json")
      : doc_(parse_json_text(text, path)), root_(doc_, diag_) {}

  [[nodiscard]] const JsonField& root() const { return root_; }
  // The member `key` of the top level; fails the test if there is none.
  [[nodiscard]] JsonField at(std::string_view key) const {
    auto v = root_.member(key);
    if (!v) ADD_FAILURE() << "no member " << key;
    return v ? *v : root_;
  }
  [[nodiscard]] const std::vector<std::string>& problems() const { return diag_.problems(); }

 private:
  JsonDocument doc_;
  Diagnostics diag_;
  JsonField root_;
};

// --- structure --------------------------------------------------------------------------------

TEST(JsonField, MemberCarriesItsPointer) {
  const Reading r(R"({"a": {"b": [10, {"c": true}]}})");
  const auto c = r.at("a").member("b");
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pointer(), "/a/b");
  const std::vector<JsonField> elements = c->elements();
  ASSERT_EQ(elements.size(), 2u);
  EXPECT_EQ(elements[0].pointer(), "/a/b/0");
  EXPECT_EQ(elements[0].json(), 10);
  const auto leaf = elements[1].member("c");
  ASSERT_TRUE(leaf.has_value());
  EXPECT_EQ(leaf->pointer(), "/a/b/1/c");
  EXPECT_EQ(leaf->json(), true);
  EXPECT_EQ(r.root().pointer(), "");
  EXPECT_EQ(r.root().file(), "s.json");
}

TEST(JsonField, MemberIsAbsentForMissingKeysAndNonObjects) {
  const Reading r(R"({"a": [1], "n": 3})");
  EXPECT_FALSE(r.root().member("z").has_value());
  EXPECT_FALSE(r.at("a").member("0").has_value());  // an array has no members
  EXPECT_FALSE(r.at("n").member("x").has_value());
  EXPECT_TRUE(r.root().has("n"));
  EXPECT_FALSE(r.root().has("m"));
  EXPECT_THAT(r.at("n").elements(), IsEmpty());
  EXPECT_THAT(r.at("a").members(), IsEmpty());
  EXPECT_THAT(r.problems(), IsEmpty());  // looking up reports nothing
}

TEST(JsonField, PointerTokensAreEscaped) {
  // RFC 6901: "~" is written "~0" and "/" is written "~1".
  const Reading r(R"({"a/b": {"c~d": 1}})");
  const auto inner = r.at("a/b").member("c~d");
  ASSERT_TRUE(inner.has_value());
  EXPECT_EQ(inner->pointer(), "/a~1b/c~0d");
  inner->value_problem("a rule");
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /a~1b/c~0d = 1; a rule"));
}

TEST(JsonField, MembersComeInKeyOrder) {
  const Reading r(R"({"o": {"b": 2, "a": 1}})");
  const std::vector<JsonMember> members = r.at("o").members();
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].key, "a");
  EXPECT_EQ(members[0].value.pointer(), "/o/a");
  EXPECT_EQ(members[1].key, "b");
  EXPECT_EQ(members[1].value.json(), 2);
}

// --- problems ---------------------------------------------------------------------------------

TEST(JsonField, ProblemLinesNameFilePointerValueAndRule) {
  const Reading r(R"({"x": {"y": "long"}})", "studies/k.json");
  const JsonField y = *r.at("x").member("y");
  y.problem("what is wrong");
  y.value_problem("the rule");
  y.place().value_problem("shown", "another rule");
  EXPECT_THAT(r.problems(), ElementsAre("studies/k.json: /x/y: what is wrong",
                                        "studies/k.json: /x/y = \"long\"; the rule",
                                        "studies/k.json: /x/y = shown; another rule"));
}

TEST(JsonField, PlacesNeedNoValueAndTheTopLevelIsShownAsSlash) {
  const Reading r("{}");
  const JsonPlace missing = r.root().place().child("search").child("seed");
  EXPECT_EQ(missing.pointer(), "/search/seed");
  missing.value_problem("1", "a rule");
  r.root().place().child("list").child(std::size_t{3}).problem("fourth");
  r.root().problem("at the top");
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /search/seed = 1; a rule",
                                        "s.json: /list/3: fourth", "s.json: /: at the top"));
}

// --- unknown keys -----------------------------------------------------------------------------

TEST(JsonField, UnknownKeysAreReportedWithTheClosestAllowedKey) {
  const Reading r(R"({"c": {"ride_hieght": 1, "limits": [], "zzzzzzzz": 2}})");
  EXPECT_TRUE(r.at("c").check_keys({"ride_height", "limits"}));
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /c/ride_hieght: unknown key; did you mean \"ride_height\"?",
                          "s.json: /c/zzzzzzzz: unknown key"));
}

TEST(JsonField, CheckKeysOnANonObjectSaysItMustBeOne) {
  const Reading r(R"({"c": [1, 2], "d": {}})");
  EXPECT_FALSE(r.at("c").check_keys({"a"}));
  EXPECT_TRUE(r.at("d").check_keys({"a"}));
  EXPECT_FALSE(r.root().member("c")->expect_object("must be an object {NAME: VALUE}"));
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /c = [1,2]; must be an object",
                                        "s.json: /c = [1,2]; must be an object {NAME: VALUE}"));
}

// --- typed reads ------------------------------------------------------------------------------

TEST(JsonField, NumberAcceptsIntegersAndFloatsAndReadsMinusZeroAsZero) {
  const Reading r(R"({"i": 19, "f": 0.25, "z": -0.0, "s": "3", "b": true})");
  EXPECT_EQ(r.at("i").number(), 19.0);
  EXPECT_EQ(r.at("f").number(), 0.25);
  const auto z = r.at("z").number();
  ASSERT_TRUE(z.has_value());
  EXPECT_EQ(*z, 0.0);
  EXPECT_FALSE(std::signbit(*z));  // no "-0" in any output
  EXPECT_FALSE(r.at("s").number().has_value());
  EXPECT_FALSE(r.at("b").number().has_value());
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /s = \"3\"; must be a number",
                                        "s.json: /b = true; must be a number"));
}

TEST(JsonField, PositiveAndNonNegativeBounds) {
  const Reading r(R"({"zero": 0, "neg": -2.5, "small": 1e-300})");
  EXPECT_FALSE(r.at("zero").positive().has_value());
  EXPECT_EQ(r.at("small").positive(), 1e-300);
  EXPECT_EQ(r.at("zero").non_negative(), 0.0);
  EXPECT_FALSE(r.at("neg").non_negative().has_value());
  EXPECT_FALSE(r.at("neg").positive().has_value());
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /zero = 0; must be > 0", "s.json: /neg = -2.5; must be >= 0",
                          "s.json: /neg = -2.5; must be > 0"));
}

TEST(JsonField, WholeNumberWithinBounds) {
  const Reading r(R"({"a": 1, "b": 1000000, "c": 1000001, "d": 2.5, "e": 0, "f": "7",
                      "g": 3.0})");
  const std::string_view rule = "must be a whole number from 1 to 1000000";
  EXPECT_EQ(r.at("a").whole_number(1, 1e6, rule), 1.0);
  EXPECT_EQ(r.at("b").whole_number(1, 1e6, rule), 1e6);
  EXPECT_EQ(r.at("g").whole_number(1, 1e6, rule), 3.0);  // 3.0 is whole
  EXPECT_FALSE(r.at("c").whole_number(1, 1e6, rule).has_value());
  EXPECT_FALSE(r.at("d").whole_number(1, 1e6, rule).has_value());
  EXPECT_FALSE(r.at("e").whole_number(1, 1e6, rule).has_value());
  EXPECT_FALSE(r.at("f").whole_number(1, 1e6, rule).has_value());
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /c = 1000001; must be a whole number from 1 to 1000000",
                          "s.json: /d = 2.5; must be a whole number from 1 to 1000000",
                          "s.json: /e = 0; must be a whole number from 1 to 1000000",
                          "s.json: /f = \"7\"; must be a whole number from 1 to 1000000"));
}

TEST(JsonField, StringAndBooleanWithTheirRules) {
  const Reading r(R"({"s": "k", "n": 4, "t": true, "y": "yes"})");
  EXPECT_EQ(r.at("s").string(), "k");
  EXPECT_FALSE(r.at("n").string().has_value());
  EXPECT_FALSE(r.at("n").string("must be a name").has_value());
  EXPECT_EQ(r.at("t").boolean(), true);
  EXPECT_FALSE(r.at("y").boolean().has_value());
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /n = 4; must be a string", "s.json: /n = 4; must be a name",
                          "s.json: /y = \"yes\"; must be true or false"));
}

TEST(JsonField, ParsedTakesANameItsParserAccepts) {
  const Reading r(R"({"a": "euler", "b": "rk4", "c": 2})");
  const std::string_view rule = "must be \"exact\" or \"euler\"";
  EXPECT_EQ(r.at("a").parsed(parse_method, rule), Method::euler);
  EXPECT_FALSE(r.at("b").parsed(parse_method, rule).has_value());
  EXPECT_FALSE(r.at("c").parsed(parse_method, rule).has_value());
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /b = \"rk4\"; must be \"exact\" or \"euler\"",
                                        "s.json: /c = 2; must be \"exact\" or \"euler\""));
}

TEST(JsonField, ParameterValuesMeetTheirRule) {
  const Reading r(R"({"a": 0.9, "b": 1.2, "c": 20.5, "d": "x"})");
  const ParameterInfo& efficiency = *find_parameter("drivetrain_efficiency");
  const ParameterInfo& teeth = *find_parameter("front_pulley_teeth");
  EXPECT_EQ(r.at("a").parameter_value(efficiency), 0.9);
  EXPECT_FALSE(r.at("b").parameter_value(efficiency).has_value());
  EXPECT_FALSE(r.at("b").parameter_value(efficiency, " (a note)").has_value());
  EXPECT_FALSE(r.at("c").parameter_value(teeth).has_value());
  EXPECT_FALSE(r.at("d").parameter_value(teeth).has_value());
  EXPECT_THAT(r.problems(), ElementsAre("s.json: /b = 1.2; must be in (0, 1]",
                                        "s.json: /b = 1.2; must be in (0, 1] (a note)",
                                        "s.json: /c = 20.5; must be a whole number of teeth",
                                        "s.json: /d = \"x\"; must be a number"));
}

TEST(JsonField, MetricNames) {
  const Reading r(R"({"a": "top_speed_mph", "b": "top_sped_mph", "c": "velocity", "d": 1})");
  EXPECT_EQ(r.at("a").metric(), Metric::top_speed_mph);
  EXPECT_FALSE(r.at("b").metric().has_value());
  EXPECT_FALSE(r.at("c").metric().has_value());
  EXPECT_FALSE(r.at("d").metric().has_value());
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /b = \"top_sped_mph\"; not a metric; did you mean "
                          "\"top_speed_mph\"? (see drivesweep list metrics)",
                          "s.json: /c = \"velocity\"; not a metric; see drivesweep list metrics",
                          "s.json: /d = 1; must be a metric name (a string)"));
}

TEST(JsonField, ParameterNames) {
  const Reading r(R"({"a": "gearbox_reduction", "b": "gearbox_reductoin", "c": [1]})");
  EXPECT_EQ(r.at("a").parameter_name(), find_parameter("gearbox_reduction"));
  EXPECT_EQ(r.at("b").parameter_name(), nullptr);
  EXPECT_EQ(r.at("c").parameter_name(), nullptr);
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /b = \"gearbox_reductoin\"; not a parameter; did you mean "
                          "\"gearbox_reduction\"? (see drivesweep list parameters)",
                          "s.json: /c = [1]; must be a parameter name"));
}

TEST(JsonField, ForEachParameterReportsUnknownKeysInKeyOrder) {
  // Keys in key order: a_typo, gearbox_reduction, speed_factr, total_weight_lb. Problems come in
  // that order, those of the callback interleaved with the unknown keys.
  const Reading r(R"({"p": {"total_weight_lb": 30, "speed_factr": 1, "gearbox_reduction": "x",
                            "a_typo": 2}})");
  std::vector<std::pair<std::string, std::string>> seen;  // parameter name, pointer
  r.at("p").for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
    seen.emplace_back(std::string(info.name), value.pointer());
    (void)value.number();
  });
  EXPECT_THAT(
      seen,
      ElementsAre(std::pair<std::string, std::string>{"gearbox_reduction", "/p/gearbox_reduction"},
                  std::pair<std::string, std::string>{"total_weight_lb", "/p/total_weight_lb"}));
  EXPECT_THAT(r.problems(),
              ElementsAre("s.json: /p/a_typo: unknown parameter; see drivesweep list parameters",
                          "s.json: /p/gearbox_reduction = \"x\"; must be a number",
                          "s.json: /p/speed_factr: unknown parameter; did you mean "
                          "\"speed_factor\"? (see drivesweep list parameters)"));
}

TEST(JsonField, EveryProblemIsCollectedAndThrownTogether) {
  Diagnostics diag;
  const JsonDocument doc = parse_json_text(R"({"a": "1", "b": -1, "c": {"d": 0}})", "s.json");
  const JsonField root(doc, diag);
  (void)root.member("a")->number();
  (void)root.member("b")->positive();
  (void)root.member("c")->check_keys({"e"});
  ASSERT_EQ(diag.problems().size(), 3u);
  try {
    diag.throw_if_any();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problems(),
                ElementsAre("s.json: /a = \"1\"; must be a number", "s.json: /b = -1; must be > 0",
                            "s.json: /c/d: unknown key; did you mean \"e\"?"));
  }
}

}  // namespace
}  // namespace drivesweep
