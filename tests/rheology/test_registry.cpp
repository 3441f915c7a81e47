// Rheology registry: names, validation messages, dispatch equal to the laws.
#include <gtest/gtest.h>

#include <string>

#include "rheology/registry.h"

namespace breach::rheology {
namespace {

std::string error_of(const RheologySpec& s) {
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(RheologyRegistry, KnowsTheSixLaws) {
  const char* names[] = {"newtonian", "power-law", "bingham", "herschel-bulkley", "herschel-bulkley-papanastasiou",
                         "bi-viscosity"};
  ASSERT_EQ(all_laws().size(), 6u);
  for (const char* n : names) EXPECT_STREQ(law_info(law_id(n)).name, n);
  EXPECT_EQ(parameter_list(law_info(LawId::herschel_bulkley_papanastasiou)), "tau_y [Pa], K [Pa s^n], n [-], m [s]");
  EXPECT_EQ(parameter_list(law_info(LawId::bi_viscosity)), "tau_c [Pa], K [Pa s^n], n [-], B [-]");
}

TEST(RheologyRegistry, ValidationMessagesNameTheParameter) {
  EXPECT_EQ(error_of({"carbopol", {}, {}}),
            "unknown rheology \"carbopol\"; expected one of: newtonian, power-law, bingham, herschel-bulkley, "
            "herschel-bulkley-papanastasiou, bi-viscosity");
  EXPECT_EQ(error_of({"bingham", {{"tau_y", 1}}, {}}),
            "rheology \"bingham\": missing parameter 'mu_p' (plastic viscosity, Pa s); expected parameters: tau_y [Pa], "
            "mu_p [Pa s]");
  EXPECT_EQ(error_of({"bingham", {{"tau_y", 1}, {"mu_p", 1}, {"K", 2}}, {}}),
            "rheology \"bingham\": unknown parameter 'K'; expected parameters: tau_y [Pa], mu_p [Pa s]");
  EXPECT_EQ(error_of({"herschel-bulkley", {{"tau_y", 57.12}, {"K", 15.35}, {"n", -0.4}}, {}}),
            "rheology \"herschel-bulkley\": parameter 'n' = -0.4 is out of range; expected n > 0 (flow index, "
            "dimensionless)");
  EXPECT_EQ(error_of({"herschel-bulkley", {{"tau_y", -1}, {"K", 15.35}, {"n", 0.4}}, {}}),
            "rheology \"herschel-bulkley\": parameter 'tau_y' = -1 is out of range; expected tau_y >= 0 (yield stress, "
            "Pa)");
  EXPECT_NE(error_of({"power-law", {{"K", 0}, {"n", 1}}, {}}).find("'K' = 0 is out of range; expected K > 0"),
            std::string::npos);
  EXPECT_NE(error_of({"herschel-bulkley-papanastasiou", {{"tau_y", 1}, {"K", 1}, {"n", 1}, {"m", 0}}, {}})
                .find("'m' = 0 is out of range; expected m > 0 (Papanastasiou regularisation time, s)"),
            std::string::npos);
  EXPECT_NE(error_of({"bi-viscosity", {{"tau_c", 1}, {"K", 1}, {"n", 1}, {"B", 0}}, {}}).find("expected B > 0"),
            std::string::npos);
  EXPECT_NE(error_of({"newtonian", {{"mu", std::nan("")}}, {}}).find("'mu' = nan is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of({"newtonian", {{"mu", 1e40}}, {}}).find("too large for single precision"), std::string::npos);
  EXPECT_NE(error_of({"newtonian", {{"mu", 1}}, -5.0}).find("eta_max = -5 is out of range; expected a finite eta_max > 0"),
            std::string::npos);
  EXPECT_EQ(error_of({"newtonian", {{"mu", 1}}, 5.0}), "no error");
}

TEST(RheologyRegistry, DispatchEqualsTheLaw) {
  const RheologySpec hb{"herschel-bulkley", {{"tau_y", 57.12}, {"K", 15.35}, {"n", 0.42}}, {}};
  const HerschelBulkley::Params p = make_params<HerschelBulkley>(hb);
  for (double g : {0.0, 1e-3, 1.0, 100.0}) {
    EXPECT_EQ(apparent_viscosity(hb, g), double(apparent_viscosity(real(g), p)));
    EXPECT_EQ(stress(hb, g), double(stress(real(g), p)));
  }
  RheologySpec capped = hb;
  capped.eta_max = 50.0;
  EXPECT_EQ(apparent_viscosity(capped, 1e-3), 50.0);
  EXPECT_EQ(apparent_viscosity(capped, 100.0), apparent_viscosity(hb, 100.0));
  EXPECT_THROW(make_params<Bingham>(hb), std::invalid_argument);
  const RheologySpec bv{"bi-viscosity", {{"tau_c", 57.12}, {"K", 15.35}, {"n", 0.42}, {"B", 0.005}}, {}};
  EXPECT_FLOAT_EQ(float(apparent_viscosity(bv, 10.0)), 1.005f * 15.35f);
  const RheologySpec hbp{"herschel-bulkley-papanastasiou", {{"tau_y", 57.12}, {"K", 15.35}, {"n", 1}, {"m", 100}}, {}};
  EXPECT_FLOAT_EQ(float(apparent_viscosity(hbp, 0.0)), 5712.0f + 15.35f);
  EXPECT_EQ(apparent_viscosity(RheologySpec{"newtonian", {{"mu", 0.001}}, {}}, 3.0), double(real(0.001)));
  EXPECT_THROW(apparent_viscosity(RheologySpec{"power-law", {{"K", 1}}, {}}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace breach::rheology
