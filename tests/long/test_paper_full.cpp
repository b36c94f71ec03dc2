// `formflight paper` over the paper's full spans (1e5 tu = 2.6 years per experiment; about 1.5 min
// on 2 cores, label "long"): the numbers of docs/PAPER.md, read back from report.md.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/paper/paper_findings.hpp"
#include "support/paper_report_rows.hpp"
#include "support/process_runner.hpp"

namespace ff {
namespace {

TEST(PaperFull, ReproducesThePapersNumbersOverTwoPointSixYears) {
  test::TempDir dir;
  const auto r = test::run_formflight("paper --quiet --out '" + (dir.path() / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = test::read_text(dir.path() / "out" / "report.md");
  auto ours = [&md](const std::string& q) { return test::report_value(md, q); };
  const double analytic = ours("theta period (tu), analytic (a = 7000 km, etilde = 0.02, eps = 1e-6)");
  // "The differences in the period length are only a few percent" (Fig. 4): 5 %.
  for (const char* model : {"two-body", "J2", "36x36 + Sun + Moon"})
    EXPECT_TRUE(paper::within(ours(std::string("theta period (tu), ") + model + " vs analytic"), analytic, 0.05, true))
        << model;
  for (const char* i : {"10", "30", "50", "70", "90"}) {
    const auto cells = test::report_row(md, i);
    ASSERT_EQ(cells.size(), 11u) << i;
    EXPECT_EQ(cells[1], "ok") << i;
    const double difference_percent = std::strtod(cells[4].c_str(), nullptr);
    EXPECT_LT(std::abs(difference_percent), 5.0) << "i = " << i;  // a few percent at every inclination
  }
  // Fig. 2: full field and J2 the same within plotting precision after 2.6 years (1 % in period).
  EXPECT_TRUE(paper::within(ours("theta period, 36x36 + Sun + Moon vs J2"), ours("theta period (tu), J2 vs analytic"),
                            0.01, true));
  // One thruster: sqrt 2 of the harmonic theory, within 10 % (docs/PAPER.md: measured -5.5 %).
  EXPECT_TRUE(paper::within(ours("theta period ratio, one thruster / two"), std::sqrt(2.0), 0.10, true));
  // etilde almost constant over 2.6 years (5 %), e_1 not.
  const double etilde_var = ours("etilde (max - min)/mean, 36x36 + Sun + Moon");
  EXPECT_TRUE(paper::within(etilde_var, 0.0, 0.05, false));
  EXPECT_GT(ours("e_1 (max - min)/mean, same run"), 10.0 * etilde_var);
  // 1e-6 g holds the pair for 2.6 years: |theta| <= 0.1 rad.
  EXPECT_TRUE(
      paper::within(ours("max \\|theta\\| (rad), eps = 1e-6 g over the run, 36x36 + Sun + Moon"), 0.0, 0.1, false));
  // Fig. 11: the xz-motion "very small compared with the xy-motion": under 5 %.
  EXPECT_TRUE(paper::within(ours("pair: max \\|cross-track\\| / max \\|along-track\\| on the Fig. 8-11 curves"), 0.0,
                            0.05, false));
  // The triangle keeps its size within 10 %.
  EXPECT_TRUE(paper::within(ours("triangle: mean pair distance, end / start"), 1.0, 0.10, true));
  // Out of plane: the paper says <= 1 %; this tool measured 2.0 % over 2.6 years (J2; docs/PAPER.md,
  // "Where the paper's approximations end"). The report's verdict must follow the paper's bound,
  // and the formation must stay flat (5 %).
  const auto z = test::report_row(md, "triangle: max \\|z\\| / max in-plane distance from the barycentre");
  ASSERT_EQ(z.size(), 8u);
  const double z_ratio = std::strtod(z[2].c_str(), nullptr);
  EXPECT_EQ(z[5], z_ratio <= 0.01 ? "yes" : "NO");
  EXPECT_LT(z_ratio, 0.05);
}

}  // namespace
}  // namespace ff
