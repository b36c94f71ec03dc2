// The ICGEM reader: the shipped EGM96 asset against published coefficients, and every kind of
// file defect reported at the right FILE:LINE:COL.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/gravity/gravity_field.hpp"

namespace {

const std::string kEgm96Path = std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc";

// Published EGM96 values (fully normalized, tide free; Lemoine et al. 1998, as listed in the
// project's PHYSICS.md). The asset must hold exactly these doubles: the conversion copies the
// table bit for bit, and a decimal literal with the same digits rounds to the same double.
struct Published {
  int n, m;
  bool sine;
  double value;
};
constexpr Published kPublished[] = {
    {2, 0, false, -0.484165371736e-3}, {2, 2, false, 0.243914352398e-5},  {2, 2, true, -0.140016683654e-5},
    {3, 0, false, 0.957254173792e-6},  {5, 3, false, -0.451955406071e-6}, {7, 1, true, 0.954336911867e-7},
};

// The check used by the real test and by its deliberately failing variant: exact equality.
bool matches_published(const ff::GravityField& field, const Published& p) {
  return (p.sine ? field.s_nm(p.n, p.m) : field.c_nm(p.n, p.m)) == p.value;
}

TEST(Egm96Asset, HeaderIsRead) {
  const ff::GravityField field = ff::read_gfc(kEgm96Path);
  EXPECT_EQ(field.model_name, "EGM96");
  EXPECT_EQ(field.gm_m3_s2, 3.986004415e14);
  EXPECT_EQ(field.radius_m, 6378136.3);
  EXPECT_EQ(field.max_degree, 36);
  EXPECT_EQ(field.tide_system, ff::TideSystem::tide_free);
  EXPECT_EQ(field.c.size(), 703u);
  EXPECT_EQ(field.s.size(), 703u);
}

TEST(Egm96Asset, PublishedCoefficientsAreExact) {
  const ff::GravityField field = ff::read_gfc(kEgm96Path);
  for (const Published& p : kPublished) EXPECT_TRUE(matches_published(field, p)) << (p.sine ? "S" : "C") << p.n << p.m;
  EXPECT_EQ(field.c_nm(0, 0), 1.0);
  EXPECT_EQ(field.c_nm(1, 0), 0.0);
  EXPECT_EQ(field.c_nm(1, 1), 0.0);
  EXPECT_EQ(field.s_nm(1, 1), 0.0);
  for (int n = 0; n <= 36; ++n) EXPECT_EQ(field.s_nm(n, 0), 0.0) << n;
}

TEST(Egm96Asset, PerturbedCoefficientIsRejected) {
  // Deliberately failing input for the check above: the value one part in 1e12 off.
  const ff::GravityField field = ff::read_gfc(kEgm96Path);
  Published off = kPublished[0];
  off.value *= 1.0 + 1e-12;
  EXPECT_FALSE(matches_published(field, off));
  ff::GravityField altered = field;
  altered.c[ff::GravityField::index(5, 3)] = std::nextafter(altered.c_nm(5, 3), 0.0);  // one ulp
  EXPECT_FALSE(matches_published(altered, kPublished[4]));
}

TEST(Egm96Asset, RequestedDegreeKeepsLeadingCoefficients) {
  const ff::GravityField full = ff::read_gfc(kEgm96Path);
  const ff::GravityField part = ff::read_gfc(kEgm96Path, 10);
  EXPECT_EQ(part.max_degree, 10);
  ASSERT_EQ(part.c.size(), ff::GravityField::size_for_degree(10));
  for (int n = 0; n <= 10; ++n)
    for (int m = 0; m <= n; ++m) {
      EXPECT_EQ(part.c_nm(n, m), full.c_nm(n, m));
      EXPECT_EQ(part.s_nm(n, m), full.s_nm(n, m));
    }
}

TEST(Egm96Asset, DegreeAboveTheFileIsAnError) {
  try {
    ff::read_gfc(kEgm96Path, 40);
    FAIL() << "no error";
  } catch (const ff::GfcError& e) {
    EXPECT_EQ(e.line(), 15);  // "max_degree                36" of the asset
    EXPECT_EQ(e.column(), 27);
    EXPECT_EQ(e.message(), "requested degree 40 exceeds the field's max_degree 36");
  }
}

// ----- small files ---------------------------------------------------------------------------

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("formflight_gfc_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string file = (path_ / name).string();
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// A valid degree-3 file; lines are 1-based positions in the returned vector + 1.
// Line 1..8 header, line 9 end_of_head, lines 10..19 the 10 coefficients (0,0)..(3,3).
std::vector<std::string> small_file_lines() {
  std::vector<std::string> lines = {
      "product_type gravity_field", "modelname TEST",        "earth_gravity_constant 3.986004415e+14",
      "radius 6378136.3",           "max_degree 3",          "errors no",
      "norm fully_normalized",      "tide_system zero_tide", "end_of_head =====",
  };
  for (int n = 0; n <= 3; ++n)
    for (int m = 0; m <= n; ++m) {
      const double c = n == 0 ? 1.0 : 1e-6 * (n + 0.1 * m);
      const double s = m == 0 ? 0.0 : -1e-7 * (n + 0.1 * m);
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "gfc %d %d %.12e %.12e", n, m, c, s);
      lines.emplace_back(buffer);
    }
  return lines;
}

std::string join(const std::vector<std::string>& lines, bool final_newline = true) {
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    text += lines[i];
    if (i + 1 < lines.size() || final_newline) text += '\n';
  }
  return text;
}

// The check shared by every error test and its deliberately failing variant: reading `text`
// throws a GfcError at (line, column) whose message contains `fragment`, and what() has the form
// "FILE:LINE:COL: message".
::testing::AssertionResult fails_at(const std::string& text, int line, int column, const std::string& fragment,
                                    int degree = -1) {
  const TempDir dir;
  const std::string file = dir.write("field.gfc", text);
  try {
    ff::read_gfc(file, degree);
  } catch (const ff::GfcError& e) {
    const std::string expected_what =
        file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + e.message();
    if (e.line() != line || e.column() != column || e.message().find(fragment) == std::string::npos ||
        e.what() != expected_what)
      return ::testing::AssertionFailure()
             << "got '" << e.what() << "', expected " << line << ":" << column << " with '" << fragment << "'";
    return ::testing::AssertionSuccess() << e.what();
  }
  return ::testing::AssertionFailure() << "no GfcError";
}

TEST(GfcReader, SmallFileIsRead) {
  const TempDir dir;
  const ff::GravityField field = ff::read_gfc(dir.write("ok.gfc", join(small_file_lines())));
  EXPECT_EQ(field.model_name, "TEST");
  EXPECT_EQ(field.max_degree, 3);
  EXPECT_EQ(field.tide_system, ff::TideSystem::zero_tide);
  EXPECT_EQ(field.c_nm(3, 2), 3.2e-6);
  EXPECT_EQ(field.s_nm(3, 2), -3.2e-7);
}

TEST(GfcReader, ToleratesIcgemVariants) {
  // Upper-case keywords and values, a free-text preamble that mentions keywords, begin_of_head,
  // CRLF line ends, Fortran D exponents, '+' signs, sigma columns, omitted degree 0 and 1 rows.
  std::string text =
      "Some model, degree 2.\r\n"
      "radius of the reference sphere below in metres (free text before begin_of_head)\r\n"
      "begin_of_head ====\r\n"
      "PRODUCT_TYPE Gravity_Field\r\n"
      "modelname  Test Model 2 \r\n"
      "Earth_Gravity_Constant 0.3986004415D+15\r\n"
      "RADIUS +6378136.3\r\n"
      "Max_Degree 2\r\n"
      "ERRORS calibrated\r\n"
      "NORM FULLY_NORMALIZED\r\n"
      "key L M C S sigmaC sigmaS\r\n"
      "END_OF_HEAD\r\n"
      "GFC 2 0 -0.484165371736D-03 0.0 1.0E-12 0.0\r\n"
      "gfc 2 1 -0.186987635955d-09 +0.119528012031D-08 1e-12 1e-12\r\n"
      "\r\n"
      "gfc 2 2 0.243914352398E-05 -0.140016683654E-05 1e-12 1e-12\r\n";
  const TempDir dir;
  const ff::GravityField field = ff::read_gfc(dir.write("variants.gfc", text));
  EXPECT_EQ(field.model_name, "Test Model 2");
  EXPECT_EQ(field.gm_m3_s2, 3.986004415e14);
  EXPECT_EQ(field.radius_m, 6378136.3);
  EXPECT_EQ(field.tide_system, ff::TideSystem::unknown);
  EXPECT_EQ(field.c_nm(0, 0), 1.0);
  EXPECT_EQ(field.c_nm(1, 1), 0.0);
  EXPECT_EQ(field.c_nm(2, 0), -0.484165371736e-3);
  EXPECT_EQ(field.s_nm(2, 1), 0.119528012031e-8);
  EXPECT_EQ(field.s_nm(2, 2), -0.140016683654e-5);
}

TEST(GfcReader, TruncatedInsideALine) {
  auto lines = small_file_lines();
  lines.back() = "gfc 3 3 1.3e-6";  // cut mid-line, no final newline
  EXPECT_TRUE(fails_at(join(lines, false), 19, 15, "file truncated inside a coefficient line"));
}

TEST(GfcReader, TruncatedAfterALine) {
  auto lines = small_file_lines();
  lines.resize(17);  // ends after (3,1)
  EXPECT_TRUE(fails_at(join(lines), 17, static_cast<int>(lines[16].size()) + 1,
                       "missing coefficient n=3 m=2 (max_degree 3 declared at line 5; file truncated?)"));
}

TEST(GfcReader, MissingEndOfHead) {
  auto lines = small_file_lines();
  lines.resize(8);
  EXPECT_TRUE(fails_at(join(lines), 8, static_cast<int>(lines[7].size()) + 1, "missing end_of_head"));
  EXPECT_TRUE(fails_at("", 1, 1, "missing end_of_head"));
}

TEST(GfcReader, MalformedNumbers) {
  auto lines = small_file_lines();
  lines[15] = "gfc 3 0 1.2.3e-6 0.0";
  EXPECT_TRUE(fails_at(join(lines), 16, 9, "malformed number '1.2.3e-6'"));
  lines = small_file_lines();
  lines[15] = "gfc 3 0 3e-6 nan";
  EXPECT_TRUE(fails_at(join(lines), 16, 14, "malformed number 'nan'"));
  lines = small_file_lines();
  lines[15] = "gfc 3 x 3e-6 0.0";
  EXPECT_TRUE(fails_at(join(lines), 16, 7, "malformed order 'x'"));
  lines = small_file_lines();
  lines[3] = "radius 6378e3km";
  EXPECT_TRUE(fails_at(join(lines), 4, 8, "malformed number '6378e3km'"));
  lines = small_file_lines();
  lines[15] = "gfc 3 0 +-3e-6 0.0";
  EXPECT_TRUE(fails_at(join(lines), 16, 9, "malformed number '+-3e-6'"));
  lines = small_file_lines();
  lines[4] = "max_degree 3.5";
  EXPECT_TRUE(fails_at(join(lines), 5, 12, "malformed integer '3.5'"));
}

TEST(GfcReader, DegreeAndOrderOutOfRange) {
  auto lines = small_file_lines();
  lines[18] = "gfc 4 3 1e-6 1e-6";
  EXPECT_TRUE(fails_at(join(lines), 19, 5, "degree 4 out of range 0..3 (max_degree)"));
  lines = small_file_lines();
  lines[18] = "gfc 3 -3 1e-6 1e-6";
  EXPECT_TRUE(fails_at(join(lines), 19, 7, "order -3 is negative"));
  lines = small_file_lines();
  lines[17] = "gfc 2 3 1e-6 1e-6";
  EXPECT_TRUE(fails_at(join(lines), 18, 7, "order 3 exceeds degree 2"));
}

TEST(GfcReader, DuplicateAndMissingEntries) {
  auto lines = small_file_lines();
  lines[17] = "gfc  3 1 1e-6 1e-6";  // (3,1) again instead of (3,2)
  EXPECT_TRUE(fails_at(join(lines), 18, 6, "duplicate coefficient n=3 m=1"));
  lines = small_file_lines();
  lines.erase(lines.begin() + 13);  // drop (2,1)
  EXPECT_TRUE(fails_at(join(lines), 18, static_cast<int>(lines[17].size()) + 1, "missing coefficient n=2 m=1"));
}

TEST(GfcReader, HeaderProblems) {
  auto lines = small_file_lines();
  lines[6] = "norm unnormalized";
  EXPECT_TRUE(fails_at(join(lines), 7, 6, "norm 'unnormalized' is not supported (only fully_normalized)"));
  lines = small_file_lines();
  lines.erase(lines.begin() + 3);  // no radius
  EXPECT_TRUE(fails_at(join(lines), 8, 1, "missing header keyword 'radius' before end_of_head"));
  lines = small_file_lines();
  lines[1] = "RADIUS 6378136.3";
  EXPECT_TRUE(fails_at(join(lines), 4, 1, "duplicate header keyword 'radius'"));
  lines = small_file_lines();
  lines[0] = "product_type topography";
  EXPECT_TRUE(fails_at(join(lines), 1, 14, "product_type 'topography' is not gravity_field"));
}

TEST(GfcReader, UnsupportedDataLines) {
  auto lines = small_file_lines();
  lines[12] = "gfct 2 0 1e-6 0.0 19500101.0000";
  EXPECT_TRUE(fails_at(join(lines), 13, 1, "time-variable coefficients ('gfct') are not supported"));
  lines = small_file_lines();
  lines[12] = "gfc 2 0 1e-6 0.0 5e-12";
  EXPECT_TRUE(fails_at(join(lines), 13, 18, "unexpected column 6 (errors declares 0 sigma columns)"));
  lines = small_file_lines();
  lines[12] = "gfc 2 0 1e-6";
  EXPECT_TRUE(fails_at(join(lines), 13, 13, "expected 5 columns, found 4"));
}

TEST(GfcReader, RequestedDegreeAboveMaxDegree) {
  EXPECT_TRUE(fails_at(join(small_file_lines()), 5, 12, "requested degree 4 exceeds the field's max_degree 3", 4));
}

TEST(GfcReader, UnreadableFile) {
  try {
    ff::read_gfc("/nonexistent/formflight/field.gfc");
    FAIL() << "no error";
  } catch (const ff::GfcError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_STREQ(e.what(), "/nonexistent/formflight/field.gfc: cannot open file");
  }
}

TEST(GfcReader, ErrorCheckRejectsWrongExpectations) {
  // Deliberately failing inputs for fails_at: a valid file, a wrong column, a wrong message.
  EXPECT_FALSE(fails_at(join(small_file_lines()), 1, 1, ""));
  auto lines = small_file_lines();
  lines[15] = "gfc 3 0 1.2.3e-6 0.0";
  EXPECT_FALSE(fails_at(join(lines), 16, 10, "malformed number"));
  EXPECT_FALSE(fails_at(join(lines), 16, 9, "duplicate"));
}

}  // namespace
