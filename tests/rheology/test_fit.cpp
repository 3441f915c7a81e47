// Flow-curve fit: recover the parameters of curves generated from the laws (with tiny
// deterministic noise), and the file errors with their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "rheology/flow_curve_fit.h"

namespace breach::rheology {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "breach_rheology_tests";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// 30 log-spaced rates 0.1..500 1/s; stress from tau(rate), times (1 + noise * sin(7.3 i)).
std::string curve_csv(double (*tau)(double), double noise) {
  std::string s = "# GENERATED in tests/rheology/test_fit.cpp from a law (not measured data)\n";
  s += "shear_rate_1_s,stress_Pa\n";
  for (int i = 0; i < 30; ++i) {
    const double g = 0.1 * std::pow(5000.0, i / 29.0);
    s += std::to_string(g) + "," + std::to_string(tau(g) * (1 + noise * std::sin(7.3 * i))) + "\n";
  }
  return s;
}

double carbopol(double g) { return 57.12 + 15.35 * std::pow(g, 0.42); }
double bingham_fluid(double g) { return 20.0 + 0.8 * g; }
double power_fluid(double g) { return 3.5 * std::pow(g, 0.6); }

void expect_within(double value, double truth, double rel_tol, const char* what) {
  EXPECT_NEAR(value, truth, rel_tol * std::fabs(truth)) << what;
}

TEST(FlowCurveFit, RecoversHerschelBulkley) {
  for (double noise : {0.0, 1e-3}) {
    const FlowCurve c = read_flow_curve(temp_file("hb.csv", curve_csv(carbopol, noise)).string());
    ASSERT_EQ(c.rate.size(), 30u);
    EXPECT_EQ(c.rate_column, "shear_rate_1_s");
    EXPECT_EQ(c.provenance.size(), 1u);
    const FlowCurveFit f = fit_flow_curve(c, FitLaw::herschel_bulkley);
    EXPECT_TRUE(f.converged);
    EXPECT_EQ(f.points, 30u);
    expect_within(f.value("tau_y"), 57.12, 0.01, "tau_y");
    expect_within(f.value("K"), 15.35, 0.01, "K");
    expect_within(f.value("n"), 0.42, 0.01, "n");
    if (noise > 0) {
      // The stated uncertainties cover the error and are small.
      EXPECT_GT(f.uncertainty("tau_y"), 0);
      EXPECT_LT(std::fabs(f.value("tau_y") - 57.12), 4 * f.uncertainty("tau_y"));
      EXPECT_LT(std::fabs(f.value("n") - 0.42), 4 * f.uncertainty("n"));
      EXPECT_LT(f.uncertainty("n"), 0.01);
      EXPECT_GT(f.residual_rms, 0.01);
      EXPECT_LT(f.residual_rms, 1.0);
    } else {
      EXPECT_LT(f.residual_rms, 1e-3);  // only the 6 digits of the CSV
    }
    const RheologySpec s = f.spec();
    EXPECT_EQ(s.law, "herschel-bulkley");
    EXPECT_NO_THROW(validate(s));
  }
}

TEST(FlowCurveFit, RecoversBinghamAndPowerLaw) {
  const FlowCurveFit b =
      fit_flow_curve(read_flow_curve(temp_file("b.csv", curve_csv(bingham_fluid, 1e-3)).string()), FitLaw::bingham);
  expect_within(b.value("tau_y"), 20.0, 0.01, "tau_y");
  expect_within(b.value("mu_p"), 0.8, 0.01, "mu_p");
  const FlowCurveFit p =
      fit_flow_curve(read_flow_curve(temp_file("p.csv", curve_csv(power_fluid, 1e-3)).string()), FitLaw::power_law);
  expect_within(p.value("K"), 3.5, 0.01, "K");
  expect_within(p.value("n"), 0.6, 0.01, "n");
  EXPECT_EQ(p.parameters[0].unit, "Pa s^n");
}

// The committed example (generated from the HB law, labelled so) fits back to the paper's values.
TEST(FlowCurveFit, CommittedExampleFitsBack) {
  const FlowCurve c = read_flow_curve(std::string(BREACH_SOURCE_DIR) + "/rheology/data/carbopol_hb_generated_flow_curve.csv");
  bool labelled = false;
  for (const std::string& l : c.provenance) labelled = labelled || l.find("GENERATED") != std::string::npos;
  EXPECT_TRUE(labelled);
  const FlowCurveFit f = fit_flow_curve(c, FitLaw::herschel_bulkley);
  expect_within(f.value("tau_y"), 57.12, 0.01, "tau_y");
  expect_within(f.value("K"), 15.35, 0.01, "K");
  expect_within(f.value("n"), 0.42, 0.01, "n");
}

std::string error_of(const std::string& name, const std::string& text, FitLaw law = FitLaw::herschel_bulkley) {
  const std::string path = temp_file(name, text).string();
  try {
    fit_flow_curve(read_flow_curve(path), law);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FlowCurveFit, BadFilesGiveClearMessages) {
  const std::string head = "# provenance\nshear_rate_1_s,stress_Pa\n";
  const std::string rows = "1,72\n2,80\n5,90\n10,100\n20,115\n";
  EXPECT_EQ(error_of("malformed.csv", head + "1,72\n2;80\n"),
            (fs::temp_directory_path() / "breach_rheology_tests/malformed.csv").string() +
                ":4: expected 2 comma-separated values (shear rate 1/s, stress Pa), found 1: '2;80'");
  EXPECT_NE(error_of("word.csv", head + "1,72\n2,abc\n").find("word.csv:4: stress 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of("neg.csv", head + rows + "-1,50\n").find("neg.csv:8: shear rate -1 must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("zero.csv", head + "0,50\n").find("zero.csv:3: shear rate 0 must be > 0"), std::string::npos);
  EXPECT_NE(error_of("nan.csv", head + "1,nan\n").find("nan.csv:3: non-finite value"), std::string::npos);
  EXPECT_NE(error_of("inf.csv", head + "inf,3\n").find("inf.csv:3: non-finite value"), std::string::npos);
  EXPECT_NE(error_of("noheader.csv", "1,72\n2,80\n").find("noheader.csv:1: expected a header line"), std::string::npos);
  EXPECT_NE(error_of("empty.csv", "# only provenance\n").find("empty.csv:1: no header line and no data"),
            std::string::npos);
  // Too short: HB needs 3 + 2 = 5 points, Bingham and power law 4.
  const std::string short_msg = error_of("short.csv", head + "1,72\n2,80\n5,90\n10,100\n");
  EXPECT_NE(short_msg.find("short.csv:6: only 4 data point(s); fitting herschel-bulkley (3 parameters) needs at least 5"),
            std::string::npos)
      << short_msg;
  EXPECT_NE(error_of("short2.csv", head + "1,72\n2,80\n5,90\n", FitLaw::bingham).find("needs at least 4"),
            std::string::npos);
  EXPECT_EQ(error_of("ok.csv", head + rows, FitLaw::bingham), "no error");
  // Missing file.
  try {
    read_flow_curve("/nonexistent/flow.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/flow.csv: cannot open the flow-curve file");
  }
}

TEST(FlowCurveFit, LawNames) {
  EXPECT_EQ(fit_law_from_name("herschel-bulkley"), FitLaw::herschel_bulkley);
  EXPECT_EQ(fit_law_from_name("bingham"), FitLaw::bingham);
  EXPECT_EQ(fit_law_from_name("power-law"), FitLaw::power_law);
  EXPECT_THROW(fit_law_from_name("bi-viscosity"), std::invalid_argument);
}

}  // namespace
}  // namespace breach::rheology
