// Rheology laws (STYLE.md 15a): limits, finiteness at rest, continuity at every branch
// switch, monotonic stress, the clamp, and the bi-viscosity consequence of PHYSICS.md 0.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "rheology/bi_viscosity.h"
#include "rheology/bingham.h"
#include "rheology/clamped.h"
#include "rheology/herschel_bulkley.h"
#include "rheology/herschel_bulkley_papanastasiou.h"
#include "rheology/newtonian.h"
#include "rheology/power_law.h"

namespace breach::rheology {
namespace {

// The paper's Carbopol (PHYSICS.md 0).
constexpr real kTauY = 57.12f, kK = 15.35f, kN = 0.42f;
constexpr float kEps = std::numeric_limits<float>::epsilon();

std::vector<real> log_grid(double lo, double hi, int n) {
  std::vector<real> g(n);
  for (int i = 0; i < n; ++i) g[i] = real(lo * std::pow(hi / lo, double(i) / (n - 1)));
  return g;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

static_assert(!Newtonian::has_yield_stress && !Newtonian::is_regularised);
static_assert(!PowerLaw::has_yield_stress && !PowerLaw::is_regularised);
static_assert(Bingham::has_yield_stress && !Bingham::is_regularised);
static_assert(HerschelBulkley::has_yield_stress && !HerschelBulkley::is_regularised);
static_assert(HerschelBulkleyPapanastasiou::has_yield_stress && HerschelBulkleyPapanastasiou::is_regularised);
static_assert(BiViscosity::has_yield_stress && BiViscosity::is_regularised);
static_assert(Clamped<HerschelBulkley>::has_yield_stress && Clamped<HerschelBulkley>::is_regularised);
static_assert(Clamped<PowerLaw>::is_clamped && !Clamped<PowerLaw>::has_yield_stress);

TEST(RheologyLaws, NamesAreTheSceneNames) {
  EXPECT_STREQ(Newtonian::name, "newtonian");
  EXPECT_STREQ(PowerLaw::name, "power-law");
  EXPECT_STREQ(Bingham::name, "bingham");
  EXPECT_STREQ(HerschelBulkley::name, "herschel-bulkley");
  EXPECT_STREQ(HerschelBulkleyPapanastasiou::name, "herschel-bulkley-papanastasiou");
  EXPECT_STREQ(BiViscosity::name, "bi-viscosity");
  EXPECT_STREQ(Clamped<Bingham>::name, "bingham");
}

TEST(RheologyLaws, NewtonianIsConstantAndStressIsLinear) {
  const Newtonian::Params p{0.001f};
  for (real g : log_grid(1e-6, 1e4, 50)) {
    EXPECT_EQ(apparent_viscosity(g, p), 0.001f);
    EXPECT_FLOAT_EQ(stress(g, p), 0.001f * g);
  }
  EXPECT_EQ(apparent_viscosity(0.0f, p), 0.001f);
}

TEST(RheologyLaws, LimitsBetweenLawsAreExact) {
  for (real g : log_grid(1e-3, 1e3, 61)) {
    // power law, n = 1 -> Newtonian; HB, tau_y = 0 -> power law; HB, n = 1 -> Bingham.
    EXPECT_EQ(apparent_viscosity(g, PowerLaw::Params{kK, 1.0f}), apparent_viscosity(g, Newtonian::Params{kK}));
    EXPECT_EQ(apparent_viscosity(g, HerschelBulkley::Params{0.0f, kK, kN}), apparent_viscosity(g, PowerLaw::Params{kK, kN}));
    EXPECT_EQ(apparent_viscosity(g, HerschelBulkley::Params{kTauY, kK, 1.0f}),
              apparent_viscosity(g, Bingham::Params{kTauY, kK}));
    // Bingham with tau_y = 0 -> Newtonian; HBP with tau_y = 0 -> power law.
    EXPECT_EQ(apparent_viscosity(g, Bingham::Params{0.0f, kK}), kK);
    EXPECT_EQ(apparent_viscosity(g, HerschelBulkleyPapanastasiou::Params{0.0f, kK, kN, 100.0f}),
              apparent_viscosity(g, PowerLaw::Params{kK, kN}));
  }
}

TEST(RheologyLaws, HerschelBulkleyMatchesTheFormula) {
  const HerschelBulkley::Params p{kTauY, kK, kN};
  for (real g : log_grid(1e-3, 1e4, 29)) {
    const double ref = kTauY / double(g) + kK * std::pow(double(g), kN - 1.0);
    EXPECT_LT(rel(apparent_viscosity(g, p), ref), 4 * kEps) << g;
    EXPECT_LT(rel(stress(g, p), kTauY + kK * std::pow(double(g), double(kN))), 8 * kEps) << g;
  }
}

// Every law is finite (and positive) at rate 0, at the floor 1e-12, and for a small negative
// rate from round-off, for flow indices from strongly thinning to thickening.
TEST(RheologyLaws, FiniteAtRest) {
  for (real n : {0.05f, 0.2f, kN, 1.0f, 1.6f}) {
    for (real g : {0.0f, 1e-12f, 1e-30f, -1e-9f}) {
      const real v[] = {
          apparent_viscosity(g, Newtonian::Params{kK}),
          apparent_viscosity(g, PowerLaw::Params{kK, n}),
          apparent_viscosity(g, Bingham::Params{kTauY, kK}),
          apparent_viscosity(g, HerschelBulkley::Params{kTauY, kK, n}),
          apparent_viscosity(g, HerschelBulkleyPapanastasiou::Params{kTauY, kK, n, 1000.0f}),
          apparent_viscosity(g, BiViscosity::Params{kTauY, kK, n, 0.005f}),
          apparent_viscosity(g, BiViscosity::Params{0.0f, kK, n, 0.005f}),
          apparent_viscosity(g, ClampedParams<HerschelBulkley>{{kTauY, kK, n}, 1e4f}),
      };
      for (std::size_t k = 0; k < std::size(v); ++k) {
        EXPECT_TRUE(std::isfinite(v[k])) << "law " << k << " n " << n << " rate " << g;
        EXPECT_GT(v[k], 0.0f) << "law " << k << " n " << n << " rate " << g;
      }
    }
  }
  // At rate 0 the laws evaluate at the documented floor.
  EXPECT_EQ(apparent_viscosity(0.0f, HerschelBulkley::Params{kTauY, kK, kN}),
            apparent_viscosity(kShearRateFloor, HerschelBulkley::Params{kTauY, kK, kN}));
  EXPECT_FLOAT_EQ(apparent_viscosity(0.0f, Bingham::Params{kTauY, kK}), kTauY * 1e12f + kK);
}

TEST(RheologyLaws, NanRatePropagates) {
  const real nan = std::numeric_limits<real>::quiet_NaN();
  EXPECT_TRUE(std::isnan(apparent_viscosity(nan, HerschelBulkley::Params{kTauY, kK, kN})));
  EXPECT_TRUE(std::isnan(apparent_viscosity(nan, ClampedParams<HerschelBulkley>{{kTauY, kK, kN}, 100.0f})));
}

// HBP: value at rest tau_y m + K floor^(n-1); tends to HB for rate >> 1/m with relative
// difference <= exp(-m rate) (tolerance: that bound plus 8 float ulps).
TEST(RheologyLaws, PapanastasiouAtRestAndLargeM) {
  EXPECT_FLOAT_EQ(apparent_viscosity(0.0f, HerschelBulkleyPapanastasiou::Params{kTauY, kK, 1.0f, 100.0f}),
                  kTauY * 100.0f + kK);
  EXPECT_FLOAT_EQ(apparent_viscosity(0.0f, HerschelBulkleyPapanastasiou::Params{kTauY, kK, kN, 100.0f}),
                  kTauY * 100.0f + kK * std::pow(1e-12f, kN - 1.0f));
  const HerschelBulkley::Params hb{kTauY, kK, kN};
  for (real m : {10.0f, 100.0f, 1000.0f}) {
    const HerschelBulkleyPapanastasiou::Params hbp{kTauY, kK, kN, m};
    for (real g : log_grid(10.0 / m, 1e4, 40)) {
      const double bound = std::exp(-double(m) * g) + 8 * kEps;
      EXPECT_LE(rel(apparent_viscosity(g, hbp), apparent_viscosity(g, hb)), bound) << "m " << m << " rate " << g;
      EXPECT_LE(apparent_viscosity(g, hbp), apparent_viscosity(g, hb) * (1 + 4 * kEps));  // approaches from below
    }
  }
}

// The series for (1 - exp(-x))/x below x = 1e-3 against a double reference, and continuity
// across the switch.
TEST(RheologyLaws, PapanastasiouSeriesIsAccurateAndContinuous) {
  for (real x : log_grid(1e-9, 1e2, 200)) {
    const double ref = -std::expm1(-double(x)) / double(x);
    EXPECT_LT(rel(one_minus_exp_over_x(x), ref), 4 * kEps) << x;
  }
  const real s = kPapanastasiouSeriesSwitch;
  const real below = std::nextafter(s, 0.0f), above = s;
  EXPECT_LT(rel(one_minus_exp_over_x(below), one_minus_exp_over_x(above)), 4 * kEps);
  const HerschelBulkleyPapanastasiou::Params p{kTauY, kK, kN, 50.0f};
  const real g_switch = s / p.m;
  EXPECT_LT(rel(apparent_viscosity(g_switch * (1 - 4 * kEps), p), apparent_viscosity(g_switch * (1 + 4 * kEps), p)), 1e-5);
}

// Bi-viscosity, implemented exactly as eq. 10 / DualSPHysics (|D| = rate/2).
TEST(RheologyLaws, BiViscosityBranches) {
  const BiViscosity::Params p{kTauY, kK, kN, 0.005f};  // as the paper entered it
  // The switch of PHYSICS.md 0: |D| = 372 1/s, i.e. rate 744 1/s; the low branch K (B + 1).
  EXPECT_NEAR(BiViscosity::switch_strain_rate(p), 372.1, 0.1);
  for (real g : {0.0f, 1.0f, 10.0f, 50.0f, 700.0f}) EXPECT_FLOAT_EQ(apparent_viscosity(g, p), 1.005f * kK) << g;
  // Upper branch: tau_c / (2|D|) + K |D|^(n-1).
  for (real g : {800.0f, 2000.0f, 1e4f}) {
    const double d = g / 2.0;
    EXPECT_LT(rel(apparent_viscosity(g, p), kTauY / (2 * d) + kK * std::pow(d, kN - 1.0)), 4 * kEps) << g;
  }
  // For n < 1 the law jumps down at the switch by (B + |D_s|^(n-1)) / (B + 1): 0.037 here.
  const real gs = 2 * BiViscosity::switch_strain_rate(p);
  const double ratio = apparent_viscosity(gs * (1 + 1e-5f), p) / apparent_viscosity(gs * (1 - 1e-5f), p);
  EXPECT_NEAR(ratio, (0.005 + std::pow(372.1, kN - 1.0)) / 1.005, 1e-3);
  EXPECT_LT(ratio, 0.04);
}

TEST(RheologyLaws, BiViscosityIsContinuousForNEqualOne) {
  for (real B : {0.5f, 0.05f, 0.005f}) {
    const BiViscosity::Params p{kTauY, kK, 1.0f, B};
    const real gs = 2 * BiViscosity::switch_strain_rate(p);
    const real lo = apparent_viscosity(gs * (1 - 1e-6f), p), hi = apparent_viscosity(gs * (1 + 1e-6f), p);
    EXPECT_LT(rel(hi, lo), 1e-5) << "B " << B;
    EXPECT_FLOAT_EQ(lo, kK * (1 + B));
  }
}

// With the HB-matched consistency (K_bi = K 2^(n-1)) the upper branch IS Herschel-Bulkley,
// whatever B; as B -> 0 the low branch shrinks to rates below tau_c/(K_bi B) -> infinity
// (so "outside the low branch" is where the comparison holds), and its viscosity K_bi (B + 1)
// tends to K_bi.
TEST(RheologyLaws, BiViscosityUpperBranchIsHerschelBulkley) {
  const HerschelBulkley::Params hb{kTauY, kK, kN};
  for (real B : {0.5f, 0.05f, 0.005f, 0.0005f}) {
    const BiViscosity::Params p = bi_viscosity_from_herschel_bulkley(hb, B);
    const double gs = 2.0 * BiViscosity::switch_strain_rate(p);
    EXPECT_NEAR(gs, kTauY / (p.K * B), gs * 1e-6);
    int checked = 0;
    for (real g : log_grid(1e-2, 1e7, 200)) {
      if (g <= gs * 1.0001) continue;
      EXPECT_LT(rel(apparent_viscosity(g, p), apparent_viscosity(g, hb)), 8 * kEps) << "B " << B << " rate " << g;
      ++checked;
    }
    EXPECT_GT(checked, 10);
    EXPECT_FLOAT_EQ(apparent_viscosity(1.0f, p), p.K * (1 + B));
    const HerschelBulkley::Params back = herschel_bulkley_of_upper_branch(p);
    EXPECT_FLOAT_EQ(back.K, kK);
    EXPECT_FLOAT_EQ(back.tau_y, kTauY);
  }
  // The paper-literal entry has 2^(1-n) times the HB power part above the switch.
  const BiViscosity::Params lit = bi_viscosity_paper_literal(hb, 0.005f);
  const real g = 5000.0f;
  EXPECT_NEAR((apparent_viscosity(g, lit) - kTauY / g) / (apparent_viscosity(g, hb) - kTauY / g), std::pow(2.0, 1 - kN),
              1e-4);
}

// Stress non-decreasing over 1e-6..1e4 1/s (within 4 float ulps of round-off), for every law
// whose stress is monotonic; the bi-viscosity law is monotonic only for n = 1.
TEST(RheologyLaws, StressIsMonotonicInRate) {
  const std::vector<real> grid = log_grid(1e-6, 1e4, 500);
  auto check = [&](auto law, const auto& p, const char* what) {
    using L = decltype(law);
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const real a = L::stress(grid[i - 1], p), b = L::stress(grid[i], p);
      ASSERT_GE(b, a * (1 - 4 * kEps)) << what << " between " << grid[i - 1] << " and " << grid[i];
    }
  };
  for (real n : {0.2f, kN, 1.0f, 1.5f}) {
    check(PowerLaw{}, PowerLaw::Params{kK, n}, "power law");
    check(HerschelBulkley{}, HerschelBulkley::Params{kTauY, kK, n}, "HB");
    for (real m : {1.0f, 10.0f, 100.0f, 1000.0f})
      check(HerschelBulkleyPapanastasiou{}, HerschelBulkleyPapanastasiou::Params{kTauY, kK, n, m}, "HBP");
    check(Clamped<HerschelBulkley>{}, ClampedParams<HerschelBulkley>{{kTauY, kK, n}, 1000.0f}, "clamped HB");
  }
  check(Newtonian{}, Newtonian::Params{kK}, "Newtonian");
  check(Bingham{}, Bingham::Params{kTauY, kK}, "Bingham");
  for (real B : {0.5f, 0.05f, 0.005f}) check(BiViscosity{}, BiViscosity::Params{kTauY, kK, 1.0f, B}, "bi-viscosity n=1");
  // n < 1: the stress drops at the switch (documented in bi_viscosity.h).
  const BiViscosity::Params p{kTauY, kK, kN, 0.005f};
  const real gs = 2 * BiViscosity::switch_strain_rate(p);
  EXPECT_LT(stress(gs * 1.001f, p), 0.5f * stress(gs * 0.999f, p));
}

TEST(RheologyLaws, ClampedCapsAndOtherwiseIsTheLaw) {
  const HerschelBulkley::Params hb{kTauY, kK, kN};
  const ClampedParams<HerschelBulkley> c{hb, 100.0f};
  for (real g : log_grid(1e-8, 1e4, 200)) {
    const real eta = apparent_viscosity(g, c);
    EXPECT_LE(eta, 100.0f);
    EXPECT_EQ(eta, std::min(apparent_viscosity(g, hb), 100.0f));
  }
  EXPECT_EQ(apparent_viscosity(0.0f, c), 100.0f);
  EXPECT_EQ(stress(0.0f, c), 0.0f);
  // A cap above the law's maximum changes nothing.
  const ClampedParams<BiViscosity> cb{{kTauY, kK, kN, 0.005f}, 1e6f};
  for (real g : log_grid(1e-3, 1e4, 50)) EXPECT_EQ(apparent_viscosity(g, cb), apparent_viscosity(g, cb.law));
}

}  // namespace
}  // namespace breach::rheology
