// Tests of `formflight theory`: runs the built executable, parses its JSON with a small
// validating parser written here, and compares the numbers with the library (they must round-trip
// exactly: 17 significant digits). Bad option values must exit with code 2 and print nothing on stdout.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app/io/exit_codes.hpp"
#include "sim/theory/theory.hpp"

namespace {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

// Runs `formflight theory ARGS`; captures stdout, or stderr only when want_stderr.
CommandResult run_theory(const std::string& args, bool want_stderr = false) {
  const std::string redirect = want_stderr ? " 2>&1 1>/dev/null" : " 2>/dev/null";
  const std::string command = std::string("'") + FORMFLIGHT_BINARY + "' theory " + args + redirect;
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Just enough JSON for this output: objects, arrays, strings without escapes, numbers, and the
// literals true, false, null (kind kLiteral, the word in text).
struct Json {
  enum class Kind { kObject, kArray, kString, kNumber, kLiteral } kind = Kind::kNumber;
  double number = 0.0;
  std::string text;
  std::vector<std::string> keys;  // object member names, in order
  std::vector<Json> values;       // object member values or array items

  const Json* find(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &values[i];
    return nullptr;
  }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& s) : s_(s) {}
  // Parses exactly one value followed only by whitespace; false on any syntax error.
  bool parse_document(Json& out) {
    if (!parse_value(out)) return false;
    skip_space();
    return pos_ == s_.size();
  }

 private:
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t' || s_[pos_] == '\r')) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool parse_string(std::string& out) {
    if (!eat('"')) return false;
    const std::size_t end = s_.find('"', pos_);
    if (end == std::string::npos) return false;
    out = s_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return out.find('\\') == std::string::npos;
  }
  bool parse_number(double& out) {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && std::string("+-.eE0123456789").find(s_[pos_]) != std::string::npos) ++pos_;
    if (pos_ == start) return false;
    const std::string token = s_.substr(start, pos_ - start);
    char* end = nullptr;
    out = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size();
  }
  bool parse_value(Json& out) {
    skip_space();
    if (pos_ >= s_.size()) return false;
    const char c = s_[pos_];
    if (c == '{') {
      out.kind = Json::Kind::kObject;
      ++pos_;
      if (eat('}')) return true;
      do {
        std::string key;
        Json value;
        if (!parse_string(key) || !eat(':') || !parse_value(value)) return false;
        out.keys.push_back(key);
        out.values.push_back(value);
      } while (eat(','));
      return eat('}');
    }
    if (c == '[') {
      out.kind = Json::Kind::kArray;
      ++pos_;
      if (eat(']')) return true;
      do {
        Json value;
        if (!parse_value(value)) return false;
        out.values.push_back(value);
      } while (eat(','));
      return eat(']');
    }
    if (c == '"') {
      out.kind = Json::Kind::kString;
      return parse_string(out.text);
    }
    for (const char* word : {"true", "false", "null"})
      if (s_.compare(pos_, std::strlen(word), word) == 0) {
        out.kind = Json::Kind::kLiteral;
        out.text = word;
        pos_ += std::strlen(word);
        return true;
      }
    out.kind = Json::Kind::kNumber;
    return parse_number(out.number);
  }
  const std::string& s_;
  std::size_t pos_ = 0;
};

// True when `key` is a number member of `object` equal bit for bit to `expected`.
bool number_member_is(const Json& object, const std::string& key, double expected) {
  const Json* member = object.find(key);
  return member != nullptr && member->kind == Json::Kind::kNumber && member->number == expected;
}

Json parse_or_fail(const std::string& text) {
  Json document;
  EXPECT_TRUE(JsonParser(text).parse_document(document)) << text;
  EXPECT_EQ(document.kind, Json::Kind::kObject);
  return document;
}

TEST(TheoryCommand, JsonHasCoefficientsAndPowerTable) {
  const CommandResult result = run_theory("--json");
  ASSERT_EQ(result.exit_code, ff::kExitOk);
  const Json doc = parse_or_fail(result.output);
  EXPECT_EQ(doc.keys,
            (std::vector<std::string>{"mean_delta_coeff", "theta2_coeff", "theta_ddot_coeff", "d2_by_power"}));
  // 17 significant digits round-trip, and the executable links the same library: exact equality.
  EXPECT_TRUE(number_member_is(doc, "mean_delta_coeff", ff::theory::mean_delta_coeff()));
  EXPECT_TRUE(number_member_is(doc, "theta2_coeff", ff::theory::theta2_coeff()));
  EXPECT_TRUE(number_member_is(doc, "theta_ddot_coeff", ff::theory::theta_ddot_coeff()));
  const Json* table = doc.find("d2_by_power");
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->kind, Json::Kind::kArray);
  ASSERT_EQ(table->values.size(), 16u);
  std::size_t i = 0;
  for (int k = 0; k <= 16; ++k) {
    if (k == 8) continue;
    const double n = -4.0 + 0.5 * k;
    const Json& row = table->values[i++];
    EXPECT_EQ(row.keys, (std::vector<std::string>{"n", "value"}));
    EXPECT_TRUE(number_member_is(row, "n", n));
    EXPECT_TRUE(number_member_is(row, "value", ff::theory::d2_by_power(n))) << n;
    EXPECT_GT(row.find("value")->number, 0.0);
  }
}

TEST(TheoryCommand, JsonCheckRejectsPerturbedDocument) {
  // Designed to fail: one ulp off is not "equal", and two objects or a truncated object are not one document.
  const CommandResult result = run_theory("--json");
  const Json doc = parse_or_fail(result.output);
  EXPECT_FALSE(number_member_is(doc, "mean_delta_coeff", std::nextafter(ff::theory::mean_delta_coeff(), 2.0)));
  Json scratch;
  EXPECT_FALSE(JsonParser(result.output + result.output).parse_document(scratch));
  EXPECT_FALSE(JsonParser(result.output.substr(0, result.output.size() - 3)).parse_document(scratch));
}

TEST(TheoryCommand, JsonWithPeriodForBothAndOneThruster) {
  const std::string orbit = "--json --a-km 7000 --etilde 0.02 --epsilon 1e-6";
  const CommandResult both = run_theory(orbit);
  const CommandResult one = run_theory(orbit + " --thrusters one");
  ASSERT_EQ(both.exit_code, ff::kExitOk);
  ASSERT_EQ(one.exit_code, ff::kExitOk);
  const Json both_doc = parse_or_fail(both.output);
  const Json one_doc = parse_or_fail(one.output);
  const ff::PowerTerm term{1.0, 1e-6};
  const double expected = ff::theory::theta_period_tu_km(7000.0, 0.02, {&term, 1}, ff::theory::kBothThrustersFactor);
  EXPECT_TRUE(number_member_is(both_doc, "theta_period_tu", expected));
  const double period_tu = both_doc.find("theta_period_tu")->number;
  EXPECT_NEAR(period_tu, 712.0, 1.0);                                  // PHYSICS.md: about 712 tu
  EXPECT_NEAR(both_doc.find("theta_period_days")->number, 6.6, 0.05);  // and 6.6 days
  EXPECT_TRUE(number_member_is(both_doc, "thrusters_factor", 6.0));
  EXPECT_EQ(both_doc.find("thrusters")->text, "all");
  EXPECT_EQ(one_doc.find("thrusters")->text, "one");
  EXPECT_TRUE(number_member_is(one_doc, "thrusters_factor", 3.0));
  // sqrt 2 to a few ulp: two sqrt and a division, plus 17-digit printing (exact).
  EXPECT_NEAR(one_doc.find("theta_period_tu")->number / period_tu, std::sqrt(2.0), 1e-15);
  for (const char* key : {"a_km", "etilde", "epsilon", "power", "theta_angular_frequency_rad_per_tu"})
    EXPECT_NE(both_doc.find(key), nullptr) << key;
  // The table's name of omega is in the JSON too, with the same value.
  const Json* omega = both_doc.find("theta_angular_frequency_rad_per_tu");
  ASSERT_NE(omega, nullptr);
  EXPECT_TRUE(number_member_is(both_doc, "omega_rad_per_tu", omega->number));
}

// The amplitude options: --theta-amplitude-rad 0.02 (t_max = 1) gives the anharmonic factor 0.98553
// (docs/THEORY.md); --delta-a-km gives the amplitude of the energy integral, whose period is the same
// as the one --theta-amplitude-rad gives for that amplitude.
TEST(TheoryCommand, AmplitudeOptionsAddTheAnharmonicPeriod) {
  const std::string orbit = "--json --a-km 7000 --etilde 0.02 --epsilon 1e-6";
  const Json by_amplitude = parse_or_fail(run_theory(orbit + " --theta-amplitude-rad 0.02").output);
  ASSERT_NE(by_amplitude.find("anharmonic_factor"), nullptr);
  EXPECT_NEAR(by_amplitude.find("anharmonic_factor")->number, 0.98553, 2e-5);
  EXPECT_NEAR(by_amplitude.find("theta_period_anharmonic_tu")->number,
              0.98553 * by_amplitude.find("theta_period_tu")->number, 0.02);
  const Json by_drift = parse_or_fail(run_theory(orbit + " --delta-a-km 0.9592").output);
  ASSERT_NE(by_drift.find("theta_amplitude_rad"), nullptr);
  // The two-body paper run: the mean delta_a 0.9592 km gives t_max 1.0026 (measured half range 0.020055 rad).
  EXPECT_NEAR(by_drift.find("theta_amplitude_rad")->number, 0.020055, 0.0002);
}

// Inputs that no Earth pair can have exit with 2 and say why.
TEST(TheoryCommand, NonPhysicalInputsExitTwo) {
  const char* bad[] = {
      "--a-km 6000 --etilde 0.02 --epsilon 1e-6",                             // inside the Earth
      "--a-km 7000000 --etilde 0.02 --epsilon 1e-6",                          // beyond the Moon (metres typed as km)
      "--a-km 7000 --etilde 1.5 --epsilon 1e-6",                              // an orbit through the Earth
      "--a-km 7000 --etilde 0.2 --epsilon 1e-6",                              // perigees: etilde < 0.178 at 7000 km
      "--a-km 7000 --etilde 0.02 --epsilon 0.9",                              // thrust above gravity
      "--a-km 7000 --etilde 0.02 --epsilon 1e-6 --theta-amplitude-rad 0.04",  // at the collision
      "--a-km 7000 --etilde 0.02 --epsilon 1e-6 --delta-a-km 100",
      "--a-km 7000 --etilde 0.02 --epsilon 1e-6 --delta-a-km 1 --theta-amplitude-rad 0.01",
      "--theta-amplitude-rad 0.01",  // needs the orbit
  };
  for (const char* args : bad) {
    const CommandResult out = run_theory(args);
    EXPECT_EQ(out.exit_code, ff::kExitBadInput) << args;
    EXPECT_TRUE(out.output.empty()) << args;
    EXPECT_FALSE(run_theory(args, true).output.empty()) << args << ": no message on stderr";
  }
  // Designed to fail: the same check passes a physical pair just inside the limits.
  EXPECT_EQ(run_theory("--a-km 7000 --etilde 0.17 --epsilon 1e-6").exit_code, ff::kExitOk);
  const std::string message = run_theory("--a-km 6000 --etilde 0.02 --epsilon 1e-6", true).output;
  EXPECT_NE(message.find("inside the Earth"), std::string::npos) << message;
}

// theory SCENARIO: the prediction from the initial states, flagged where the theory does not apply.
TEST(TheoryCommand, ScenarioPredictionWithValidityFlag) {
  const std::string assets = FORMFLIGHT_ASSET_DIR;
  const CommandResult pair = run_theory("--json '" + assets + "/scenarios/tandem_j2.toml'");
  ASSERT_EQ(pair.exit_code, ff::kExitOk);
  const Json doc = parse_or_fail(pair.output);
  ASSERT_NE(doc.find("theta_prediction_valid"), nullptr);
  EXPECT_EQ(doc.find("theta_prediction_valid")->text, "true");
  // The paper's start: the mean a2 - a1 is 0.378 km (J2) above and 0.041 km (thrust) below the osculating.
  EXPECT_NEAR(doc.find("delta_a_j2_offset_km")->number, 0.378, 0.001);
  EXPECT_NEAR(doc.find("delta_a_thrust_offset_km")->number, -0.0408, 0.0005);
  // The run measures 688.94 tu (docs/THEORY.md, grid case j2x1_i30): within 0.5 %.
  EXPECT_NEAR(doc.find("theta_period_predicted_tu")->number / 688.94, 1.0, 0.005);
  const Json triangle = parse_or_fail(run_theory("--json '" + assets + "/scenarios/triangle.toml'").output);
  EXPECT_EQ(triangle.find("theta_prediction_valid")->text, "false");
  EXPECT_EQ(triangle.find("theta_period_predicted_tu")->text, "null");
  EXPECT_NE(triangle.find("theta_prediction_reason")->text.find("more than two"), std::string::npos);
  EXPECT_EQ(run_theory("'" + assets + "/scenarios/missing.toml'").exit_code, ff::kExitBadInput);
  EXPECT_EQ(run_theory("'" + assets + "/scenarios/tandem.toml' --a-km 7000").exit_code, ff::kExitBadInput);
}

TEST(TheoryCommand, OutputIsDeterministic) {
  EXPECT_EQ(run_theory("--json --a-km 7000 --etilde 0.02 --epsilon 1e-6 --power -2").output,
            run_theory("--json --a-km 7000 --etilde 0.02 --epsilon 1e-6 --power -2").output);
}

TEST(TheoryCommand, TablePrintsCoefficientsAndPeriod) {
  const CommandResult result = run_theory("--a-km 7000 --etilde 0.02 --epsilon 1e-6");
  ASSERT_EQ(result.exit_code, ff::kExitOk);
  // 12 significant digits of the computed values (see test_theory for their references).
  for (const char* text : {"mean_delta_coeff", "1.54196442519", "0.142587362480", "1.71104834976", "d2_by_power",
                           "theta_period_tu", "711.648967479"})
    EXPECT_NE(result.output.find(text), std::string::npos) << text;
}

TEST(TheoryCommand, BadOptionValuesExitTwo) {
  const char* bad[] = {
      "--a-km 7000 --etilde -0.02 --epsilon 1e-6",  // etilde <= 0
      "--a-km 7000 --etilde nan --epsilon 1e-6",    // NaN
      "--a-km 0 --etilde 0.02 --epsilon 1e-6",      // a <= 0
      "--a-km 7000 --etilde 0.02 --epsilon inf",    // not finite
      "--a-km 7000 --etilde 0.02 --epsilon -1e-6",  // no restoring force
      "--a-km 7000 --etilde 0.02 --epsilon 1e-6 --power 0",
      "--a-km 7000 --etilde 0.02 --epsilon 1e-6 --thrusters two",
      "--a-km seven --etilde 0.02 --epsilon 1e-6",
      "--a-km 7000 --etilde 0.02",  // incomplete set
      "--power 2",                  // needs the orbit
  };
  for (const char* args : bad) {
    const CommandResult out = run_theory(args);
    EXPECT_EQ(out.exit_code, ff::kExitBadInput) << args;
    EXPECT_TRUE(out.output.empty()) << args;
    EXPECT_FALSE(run_theory(args, true).output.empty()) << args << ": no message on stderr";
  }
}

}  // namespace
