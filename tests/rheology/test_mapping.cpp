// DualSPHysics NN mapping: eta_breach(gamma_dot) == rho * eta_dsph(|D| = gamma_dot/2) for HBP
// and bi-viscosity, round trips, and the textbook-HBP conversion (PHYSICS.md 3.3, 11 pitfall 9).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rheology/dualsphysics_mapping.h"

namespace breach::rheology {
namespace {

std::vector<double> rates() {
  std::vector<double> g;
  for (int i = 0; i <= 160; ++i) g.push_back(1e-4 * std::pow(10.0, i / 20.0));  // 1e-4 .. 1e4
  return g;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// The paper's Carbopol as DualSPHysics phase parameters (specific units, rho = 1000).
DualSphysicsNnPhase carbopol_hbp(double m, double n) {
  DualSphysicsNnPhase ph;
  ph.rho = 1000;
  ph.visco = 15.35 / 1000;
  ph.tau_yield = 57.12 / 1000;
  ph.HBP_m = m;
  ph.HBP_n = n;
  return ph;
}

TEST(DualSphysicsMapping, HbpIdentityOverRates) {
  for (double n : {0.3, 0.42, 1.0, 1.4})
    for (double m : {2.0, 20.0, 200.0, 2000.0}) {
      const DualSphysicsNnPhase ph = carbopol_hbp(m, n);
      const HerschelBulkleyPapanastasiou::Params p = hbp_from_dualsphysics(ph);
      EXPECT_FLOAT_EQ(p.m, m / 2);
      EXPECT_FLOAT_EQ(p.tau_y, 57.12f);
      for (double g : rates()) {
        const double breach_eta = apparent_viscosity(real(g), p);
        const double dsph_eta = ph.rho * dualsphysics_eta(ph, g / 2);
        EXPECT_LT(rel(breach_eta, dsph_eta), 2e-6) << "n " << n << " m " << m << " rate " << g;
      }
    }
}

TEST(DualSphysicsMapping, BiViscosityIdentityOverRates) {
  for (double n : {0.42, 1.0})
    for (double B : {0.005, 0.05, 0.5}) {
      DualSphysicsNnPhase ph = carbopol_hbp(0, n);
      ph.tau_max = 57.12 / 1000;
      ph.Bi_multi = B;
      const BiViscosity::Params p = bi_viscosity_from_dualsphysics(ph);
      const double d_switch = ph.tau_max / (2 * B * ph.visco);
      for (double g : rates()) {
        if (std::fabs(g / 2 - d_switch) < 1e-4 * d_switch) continue;  // branch choice at round-off
        const double breach_eta = apparent_viscosity(real(g), p);
        const double dsph_eta = ph.rho * dualsphysics_eta(ph, g / 2);
        EXPECT_LT(rel(breach_eta, dsph_eta), 2e-6) << "n " << n << " B " << B << " rate " << g;
      }
    }
}

TEST(DualSphysicsMapping, RoundTrips) {
  const HerschelBulkleyPapanastasiou::Params hbp{57.12f, 15.35f, 0.42f, 100.0f};
  const DualSphysicsNnPhase ph = dualsphysics_from(hbp, 1000.0);
  const HerschelBulkleyPapanastasiou::Params back = hbp_from_dualsphysics(ph);
  EXPECT_FLOAT_EQ(back.tau_y, hbp.tau_y);
  EXPECT_FLOAT_EQ(back.K, hbp.K);
  EXPECT_FLOAT_EQ(back.n, hbp.n);
  EXPECT_FLOAT_EQ(back.m, hbp.m);
  EXPECT_DOUBLE_EQ(ph.HBP_m, 200.0);
  EXPECT_NEAR(ph.tau_yield, 0.05712, 1e-8);  // float parameters: 7 digits

  const BiViscosity::Params bv{57.12f, 15.35f, 0.42f, 0.005f};
  const DualSphysicsNnPhase pb = dualsphysics_from(bv, 1000.0);
  EXPECT_NEAR(pb.visco, 0.01535, 1e-8);  // the paper's DualSPHysics visco: K/rho unchanged
  EXPECT_NEAR(pb.tau_max, 0.05712, 1e-8);
  const BiViscosity::Params bb = bi_viscosity_from_dualsphysics(pb);
  EXPECT_FLOAT_EQ(bb.tau_c, bv.tau_c);
  EXPECT_FLOAT_EQ(bb.K, bv.K);
  EXPECT_FLOAT_EQ(bb.B, bv.B);
  for (double g : rates()) EXPECT_LT(rel(apparent_viscosity(real(g), bb), 1000.0 * dualsphysics_eta(pb, g / 2)), 2e-6);
}

TEST(DualSphysicsMapping, WrongBranchIsRejected) {
  DualSphysicsNnPhase ph = carbopol_hbp(100, 0.42);
  EXPECT_THROW(bi_viscosity_from_dualsphysics(ph), std::invalid_argument);
  ph.tau_max = 0.05;
  ph.Bi_multi = 0.005;
  EXPECT_THROW(hbp_from_dualsphysics(ph), std::invalid_argument);
}

// A textbook HBP (tau_y, K, n, m in gamma_dot) needs HBP_m = 2 m and visco = K 2^(n-1)/rho.
// (PHYSICS.md 3.3 writes K_code = K_tb 2^(1-n): the exponent's sign there is reversed; this
// test shows which one holds.)
TEST(DualSphysicsMapping, TextbookHbpConversion) {
  const double tau_y = 57.12, K = 15.35, n = 0.42, m = 50, rho = 1000;
  DualSphysicsNnPhase ph;
  ph.rho = rho;
  ph.tau_yield = tau_y / rho;
  ph.HBP_m = 2 * m;
  ph.HBP_n = n;
  ph.visco = K * std::pow(2.0, n - 1) / rho;
  for (double g : rates()) {
    const double textbook = tau_y * (1 - std::exp(-m * g)) / g + K * std::pow(g, n - 1);
    EXPECT_LT(rel(rho * dualsphysics_eta(ph, g / 2), textbook), 1e-12) << g;
  }
  ph.visco = K * std::pow(2.0, 1 - n) / rho;  // the reversed exponent is off by 2^(2(1-n))
  EXPECT_GT(rel(rho * dualsphysics_eta(ph, 500.0), tau_y / 1000 + K * std::pow(1000.0, n - 1)), 0.5);
}

}  // namespace
}  // namespace breach::rheology
