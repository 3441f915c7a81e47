#include <gtest/gtest.h>

#include "validation/probes.h"

namespace breach::validation {
namespace {

TEST(Probes, FirstCrossingInterpolates) {
  // Samples at 0, 0.25, 0.5, 0.75, 1: sum falls from 1 to 0 between 0.5 and 0.75.
  EXPECT_NEAR(first_crossing({1, 1, 0.8, 0.0, 0.0}, 0.4), 0.5 + 0.25 * 0.5, 1e-12);
  EXPECT_EQ(first_crossing({0.1, 1, 1}, 0.4), 0.0);   // dry at the start
  EXPECT_EQ(first_crossing({1, 1, 1}, 0.4), 1.0);     // wet to the end
  // The first crossing wins over a later wet patch (a detached splash ahead of the front).
  EXPECT_NEAR(first_crossing({1, 0.0, 1, 1, 0}, 0.5), 0.125, 1e-12);
}

}  // namespace
}  // namespace breach::validation
