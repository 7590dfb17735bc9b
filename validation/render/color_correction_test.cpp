// Pins render/color_correction.h: raw leaves colours alone; tint_gamma is
// clamp(colour * tint)^(1/gamma) (the paper's adjustment); hue and saturation act as in HSV.
#include "render/color_correction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gsph::render {
namespace {

// Float pow/HSV round trips: a few ulp of values <= 1; 1e-6.
constexpr float kTolerance = 1e-6f;

TEST(ColorCorrection, RawIsIdentity) {
  const Eigen::Vector3f color(0.3f, 1.7f, 0.0f);
  EXPECT_EQ(correct_color(color, ColorCorrectionSettings{}), color);
}

TEST(ColorCorrection, TintGammaIsThePapersFormula) {
  const ColorCorrectionSettings water = paper_water_color_correction();
  const Eigen::Vector3f color(0.8f, 0.5f, 0.9f);
  const Eigen::Vector3f corrected = correct_color(color, water);
  EXPECT_NEAR(corrected.x(), std::pow(0.8 * 0.1, 1 / 1.8), kTolerance);
  EXPECT_NEAR(corrected.y(), std::pow(0.5 * 0.3, 1 / 1.8), kTolerance);
  EXPECT_NEAR(corrected.z(), std::pow(0.9 * 1.0, 1 / 1.8), kTolerance);
  // The ficus setting's blue factor 1.5 pushes bright blue past 1: clamped before the power.
  ColorCorrectionSettings ficus = water;
  ficus.tint = Vec3(0.3, 0.4, 1.5);
  ficus.gamma = 1.5;
  EXPECT_NEAR(correct_color(color, ficus).z(), 1.0f, kTolerance);
}

TEST(ColorCorrection, HueShiftRotatesPrimariesAndSaturationZeroGivesGrey) {
  ColorCorrectionSettings settings;
  settings.mode = ColorCorrectionMode::tint_gamma;
  settings.hue_shift_deg = 120;
  EXPECT_LT((correct_color({1, 0, 0}, settings) - Eigen::Vector3f(0, 1, 0)).cwiseAbs().maxCoeff(), kTolerance);
  EXPECT_LT((correct_color({0, 0, 1}, settings) - Eigen::Vector3f(1, 0, 0)).cwiseAbs().maxCoeff(), kTolerance);
  settings.hue_shift_deg = 0;
  settings.saturation = 0;
  // HSV value = max channel: saturation 0 gives grey at that level.
  EXPECT_LT((correct_color({0.2f, 0.6f, 0.4f}, settings) - Eigen::Vector3f::Constant(0.6f)).cwiseAbs().maxCoeff(),
            kTolerance);
  settings.saturation = 1;
  settings.hue_shift_deg = 360;  // a full turn changes nothing
  EXPECT_LT((correct_color({0.2f, 0.6f, 0.4f}, settings) - Eigen::Vector3f(0.2f, 0.6f, 0.4f)).cwiseAbs().maxCoeff(),
            kTolerance);
}

}  // namespace
}  // namespace gsph::render
