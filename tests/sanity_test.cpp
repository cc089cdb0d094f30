#include <gtest/gtest.h>

#include "scene/medium.h"

namespace haze {
TEST(Sanity, HomogeneousTransmittance) {
  HomogeneousMedium m(Color(0.5f), Color(0.5f));
  EXPECT_NEAR(m.transmittance(2.0f).r, std::exp(-2.0f), 1e-6);
}
}  // namespace haze
