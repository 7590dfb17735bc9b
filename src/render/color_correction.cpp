// Tint/gamma and HSV hue/saturation adjustment of Gaussian colours (see color_correction.h).
#include "render/color_correction.h"

#include <algorithm>
#include <cmath>

namespace gsph::render {
namespace {

struct Hsv {
  float hue_deg, saturation, value;
};

// The standard hexcone model (Smith 1978); colour channels in [0, 1].
Hsv to_hsv(const Eigen::Vector3f& c) {
  const float max = c.maxCoeff(), min = c.minCoeff(), chroma = max - min;
  float hue = 0;
  if (chroma > 0) {
    if (max == c.x())
      hue = 60.0f * std::fmod((c.y() - c.z()) / chroma + 6.0f, 6.0f);
    else if (max == c.y())
      hue = 60.0f * ((c.z() - c.x()) / chroma + 2.0f);
    else
      hue = 60.0f * ((c.x() - c.y()) / chroma + 4.0f);
  }
  return {hue, max > 0 ? chroma / max : 0.0f, max};
}

Eigen::Vector3f from_hsv(const Hsv& hsv) {
  const float chroma = hsv.value * hsv.saturation;
  const float sector = std::fmod(hsv.hue_deg / 60.0f, 6.0f);
  const float x = chroma * (1.0f - std::abs(std::fmod(sector, 2.0f) - 1.0f));
  Eigen::Vector3f rgb;
  switch (static_cast<int>(sector)) {
    case 0: rgb = {chroma, x, 0}; break;
    case 1: rgb = {x, chroma, 0}; break;
    case 2: rgb = {0, chroma, x}; break;
    case 3: rgb = {0, x, chroma}; break;
    case 4: rgb = {x, 0, chroma}; break;
    default: rgb = {chroma, 0, x}; break;
  }
  return rgb.array() + (hsv.value - chroma);
}

}  // namespace

ColorCorrectionSettings paper_water_color_correction() {
  ColorCorrectionSettings settings;
  settings.mode = ColorCorrectionMode::tint_gamma;
  settings.tint = Vec3(0.1, 0.3, 1.0);
  settings.gamma = 1.8;
  return settings;
}

Eigen::Vector3f correct_color(const Eigen::Vector3f& color, const ColorCorrectionSettings& settings) {
  if (settings.mode == ColorCorrectionMode::raw) return color;
  const Eigen::Vector3f tinted = (color.array() * settings.tint.cast<float>().array()).min(1.0f).max(0.0f);
  const float exponent = float(1.0 / settings.gamma);
  Eigen::Vector3f corrected(std::pow(tinted.x(), exponent), std::pow(tinted.y(), exponent),
                            std::pow(tinted.z(), exponent));
  if (settings.hue_shift_deg == 0 && settings.saturation == 1) return corrected;
  Hsv hsv = to_hsv(corrected);
  hsv.hue_deg = std::fmod(hsv.hue_deg + float(settings.hue_shift_deg) + 720.0f, 360.0f);
  hsv.saturation = std::clamp(hsv.saturation * float(settings.saturation), 0.0f, 1.0f);
  return from_hsv(hsv);
}

}  // namespace gsph::render
