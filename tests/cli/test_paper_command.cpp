// `formflight paper --quick` end to end: the binary runs once (about 15-30 s on 2 cores), then the
// tests check its outputs: every figure is a PNG of the size its Figure asks for (plus an SVG),
// the reports hold every table row, the numbers the quick runs can check agree with the paper's
// within stated tolerances, nothing half-written is left behind, and a non-empty folder is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/paper/paper_findings.hpp"
#include "app/paper/paper_plot.hpp"
#include "support/paper_report_rows.hpp"
#include "support/process_runner.hpp"

namespace ff {
namespace {

namespace fs = std::filesystem;

// The figures and their pixel sizes, as app/paper/paper_figures.cpp draws them.
const std::map<std::string, std::pair<int, int>>& expected_figures() {
  static const std::map<std::string, std::pair<int, int>> figures = {{"fig01_relative_motion_theta", {1400, 700}},
                                                                     {"fig02_theta_full_vs_j2", {1200, 650}},
                                                                     {"fig03_theta_full_vs_two_body", {1200, 650}},
                                                                     {"fig04_theta_periods", {1200, 650}},
                                                                     {"fig05_extreme_orbits", {1400, 700}},
                                                                     {"fig06_eccentricities", {1200, 650}},
                                                                     {"fig07_second_derivative_vs_power", {1200, 650}},
                                                                     {"fig08_curves_full_xy", {1400, 700}},
                                                                     {"fig09_curves_j2_xy", {1400, 700}},
                                                                     {"fig10_curves_full_one_thruster_xy", {1400, 700}},
                                                                     {"fig11_curves_full_xz", {1400, 700}},
                                                                     {"fig12_triangle", {1400, 600}}};
  return figures;
}

// The quick run's output folder, made once for all tests of this file.
class PaperQuick : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    result_ =
        new test::ProcessResult(test::run_formflight("paper --quick --out '" + (dir_->path() / "out").string() + "'"));
    md_ = new std::string(test::read_text(dir_->path() / "out" / "report.md"));
  }
  static void TearDownTestSuite() {
    delete md_;
    delete result_;
    delete dir_;
  }
  static fs::path out() { return dir_->path() / "out"; }

  static std::vector<std::string> row(const std::string& first) { return test::report_row(*md_, first); }
  static double ours(const std::string& quantity) { return test::report_value(*md_, quantity); }

  static test::TempDir* dir_;
  static test::ProcessResult* result_;
  static std::string* md_;
};
test::TempDir* PaperQuick::dir_ = nullptr;
test::ProcessResult* PaperQuick::result_ = nullptr;
std::string* PaperQuick::md_ = nullptr;

std::uint32_t big_endian32(const std::string& bytes, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
}

// A PNG starts with its 8-byte signature and the IHDR chunk (width, height big-endian).
bool png_of_size(const std::string& bytes, int width, int height) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return false;
  return big_endian32(bytes, 16) == static_cast<std::uint32_t>(width) &&
         big_endian32(bytes, 20) == static_cast<std::uint32_t>(height);
}

TEST_F(PaperQuick, ExitsCleanlyWithProgressOnStderr) {
  EXPECT_EQ(result_->exit_code, 0) << result_->err;
  EXPECT_TRUE(result_->out.empty());
  EXPECT_NE(result_->err.find("paper: done full_i30"), std::string::npos);
  EXPECT_NE(result_->err.find("paper: figure fig12_triangle"), std::string::npos);
}

TEST_F(PaperQuick, EveryFigureIsAPngOfTheExpectedSizeWithAnSvgCopy) {
  for (const auto& [name, size] : expected_figures()) {
    const std::string png = test::read_text(out() / "figures" / (name + ".png"));
    EXPECT_TRUE(png_of_size(png, size.first, size.second)) << name << ".png: " << png.size() << " bytes";
    EXPECT_GT(png.size(), 20000u) << name << ": an almost empty image";  // axes, labels and data: >= 40 kB here
    const std::string svg = test::read_text(out() / "figures" / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name << ".svg";
  }
}

TEST_F(PaperQuick, NothingHalfWrittenIsLeftBehind) {
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out())) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.front(), '.') << "temporary file left: " << entry.path();
    if (entry.is_regular_file()) ++files;
  }
  EXPECT_EQ(files, 2 * expected_figures().size() + 3);  // PNG + SVG per figure, report.md, report.html, timings.json
}

TEST_F(PaperQuick, ReportsHoldEveryTableRow) {
  const std::string html = test::read_text(out() / "report.html");
  for (const char* quantity :
       {"&lt;Delta&gt;/(a etilde) at theta = 0", "theta^2/etilde coefficient of &lt;Delta&gt;/a",
        "theta period (tu), two-body vs analytic", "theta period (tu), J2 vs analytic",
        "theta period (tu), 36x36 + Sun + Moon vs analytic", "theta period ratio, one thruster / two",
        "etilde (max - min)/mean, 36x36 + Sun + Moon", "triangle: mean pair distance, end / start"})
    EXPECT_NE(html.find(quantity), std::string::npos) << quantity;
  for (const char* quantity :
       {"<Delta>/(a etilde) at theta = 0", "theta'' coefficient (theta'' = -c eps theta/(a etilde))",
        "theta period, 36x36 + Sun + Moon vs J2", "theta period, 36x36 + Sun + Moon vs two-body",
        "theta amplitude ratio, one thruster / two",
        "triangle: max \\|z\\| / max in-plane distance from the barycentre",
        "max separation (km), no thrust / eps = 1e-6 g"})
    EXPECT_EQ(row(quantity).size(), 8u) << quantity;
  for (const char* i : {"10", "30", "50", "70", "90"}) {
    const auto cells = row(i);
    ASSERT_EQ(cells.size(), 11u) << "inclination " << i;
    EXPECT_EQ(cells[1], "ok");
  }
  for (const char* id : {"full_i30", "full_i30_one", "full_i10", "full_i90", "full_i30_nothrust", "triangle_j2",
                         "j2_i30", "twobody_i30"})
    EXPECT_EQ(row(id).size(), 9u) << id;
  EXPECT_NE(md_->find("Every number is within its tolerance."), std::string::npos);
  // Every figure embedded in the HTML (it stands alone), linked from the Markdown.
  std::size_t embedded = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1))
    ++embedded;
  EXPECT_EQ(embedded, expected_figures().size());
  for (const auto& [name, size] : expected_figures())
    EXPECT_NE(md_->find("(figures/" + name + ".png)"), std::string::npos);
  const std::string timings = test::read_text(out() / "timings.json");
  EXPECT_NE(timings.find("\"wall_seconds\""), std::string::npos);
  EXPECT_EQ(md_->find("wall_seconds"), std::string::npos);  // report.md holds no wall times
}

TEST_F(PaperQuick, QuadratureCoefficientsAreThePapers) {
  // The paper prints 4 significant digits: half a unit in the last place. The report prints 6.
  EXPECT_TRUE(paper::within(ours("<Delta>/(a etilde) at theta = 0"), 1.542, 5e-4, false));
  EXPECT_TRUE(paper::within(ours("theta^2/etilde coefficient of <Delta>/a"), 0.1426, 5e-5, false));
  EXPECT_TRUE(paper::within(ours("theta'' coefficient (theta'' = -c eps theta/(a etilde))"), 1.711, 5e-4, false));
}

TEST_F(PaperQuick, QuickRunsReproduceThePapersNumbers) {
  // Periods: "only a few percent" off the analytic ones (Fig. 4); 5 %. The quick spans hold ~14 periods.
  const double analytic = ours("theta period (tu), analytic (a = 7000 km, etilde = 0.02, eps = 1e-6)");
  EXPECT_TRUE(paper::within(analytic, 711.6, 0.02, true)) << analytic;  // 2 pi sqrt(a etilde/(1.711 eps)) = 711.6 tu
  for (const char* model : {"two-body", "J2", "36x36 + Sun + Moon"}) {
    const double period = ours(std::string("theta period (tu), ") + model + " vs analytic");
    EXPECT_TRUE(paper::within(period, analytic, 0.05, true)) << model << ": " << period;
  }
  // Fig. 2: full field and J2 give the same theta "within plotting precision": 1 % in period.
  EXPECT_TRUE(paper::within(ours("theta period, 36x36 + Sun + Moon vs J2"), ours("theta period (tu), J2 vs analytic"),
                            0.01, true));
  // One thruster: period sqrt 2 longer in the harmonic theory, whose one-thruster form is the cruder
  // one (its period is 5-8 % long); 10 %, as in the report.
  EXPECT_TRUE(paper::within(ours("theta period ratio, one thruster / two"), std::sqrt(2.0), 0.10, true));
  // etilde "almost constant" (< 5 % of its mean) while e_1 varies by far more (Fig. 6).
  const double etilde_var = ours("etilde (max - min)/mean, 36x36 + Sun + Moon");
  EXPECT_TRUE(paper::within(etilde_var, 0.0, 0.05, false)) << etilde_var;
  EXPECT_GT(ours("e_1 (max - min)/mean, same run"), 10.0 * etilde_var);
  // Fig. 11: the xz-motion "very small compared with the xy-motion": under 5 %.
  EXPECT_TRUE(paper::within(ours("pair: max \\|cross-track\\| / max \\|along-track\\| on the Fig. 8-11 curves"), 0.0,
                            0.05, false));
  // The triangle keeps its size (10 %) and stays flat (the paper: out-of-plane motion <= 1 %).
  EXPECT_TRUE(paper::within(ours("triangle: mean pair distance, end / start"), 1.0, 0.10, true));
  EXPECT_TRUE(
      paper::within(ours("triangle: max \\|z\\| / max in-plane distance from the barycentre"), 0.0, 0.01, false));
  // 1e-6 g holds the pair: theta bounded by 0.1 rad; without thrust the pair separates.
  EXPECT_TRUE(
      paper::within(ours("max \\|theta\\| (rad), eps = 1e-6 g over the run, 36x36 + Sun + Moon"), 0.0, 0.1, false));
  EXPECT_GT(ours("max separation (km), no thrust / eps = 1e-6 g"), 5.0);
}

TEST_F(PaperQuick, DesignedToFailPerturbedNumbersAreRejected) {
  // The same checks as above, fed values perturbed by more than twice each tolerance: each must reject.
  const double period = ours("theta period (tu), 36x36 + Sun + Moon vs analytic");
  const double analytic = ours("theta period (tu), analytic (a = 7000 km, etilde = 0.02, eps = 1e-6)");
  EXPECT_FALSE(paper::within(1.10 * period, analytic, 0.05, true));  // -3 % becomes +7 %
  EXPECT_FALSE(paper::within(0.80 * ours("theta period ratio, one thruster / two"), std::sqrt(2.0), 0.10, true));
  EXPECT_FALSE(paper::within(ours("etilde (max - min)/mean, 36x36 + Sun + Moon") + 0.1, 0.0, 0.05, false));
  EXPECT_FALSE(paper::within(1.542 * 1.001, 1.542, 5e-4, false));  // one part in 1000 of 1.542 is 1.5e-3
  EXPECT_FALSE(paper::within(std::nan(""), 1.542, 5e-4, false));   // a missing row never passes
  // compare() marks a perturbed row as failing, and the report would say NO.
  EXPECT_FALSE(paper::compare("q", "1.711", 1.711, 1.711 * 1.1, 0.10 - 1e-9, true, "", "").pass);
}

TEST(PaperCommand, RefusesANonEmptyFolderWithoutForce) {
  test::TempDir dir;
  test::write_text(dir / "keep.txt", "mine");
  const auto r = test::run_formflight("paper --quick --out '" + dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(dir / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir / "report.md"));
}

TEST(PaperPlot, SameFigureSameBytes) {
  // No timestamps or other run-dependent data in the PNG or SVG: drawing twice gives equal files.
  paper::Figure f("determinism", "", 400, 300);
  paper::PlotSpec p("x (km)", "y (km)", "test");
  paper::Series s("line", {200, 30, 30}, false, 1.5);
  for (int k = 0; k <= 50; ++k) s.x.push_back(k), s.y.push_back(std::sin(0.2 * k));
  p.series.push_back(s);
  f.panels.push_back(p);
  test::TempDir a, b;
  paper::render_figure(f, a.path());
  paper::render_figure(f, b.path());
  for (const char* ext : {".png", ".svg"}) {
    const std::string first = test::read_text(a / (std::string("determinism") + ext));
    EXPECT_FALSE(first.empty());
    EXPECT_TRUE(first == test::read_text(b / (std::string("determinism") + ext))) << ext << " differs";
  }
  EXPECT_TRUE(png_of_size(test::read_text(a / "determinism.png"), 400, 300));
}

}  // namespace
}  // namespace ff
