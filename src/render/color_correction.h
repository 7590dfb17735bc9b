// The paper's colour adjustment for a legible fluid look, applied at render time to each Gaussian's
// evaluated SH colour: colour <- clamp(colour * tint, 0, 1)^(1/gamma), then an optional HSV hue
// shift and saturation factor. Raw SH colour (no change) is the default.
#pragma once
#include <Eigen/Dense>

#include "core/settings_fields.h"
#include "core/types.h"

namespace gsph::render {

enum class ColorCorrectionMode { raw, tint_gamma };

struct ColorCorrectionSettings {
  // Raw SH: gsph render's default (the paper, too, renders one scene, Hotdog, with raw SH).
  ColorCorrectionMode mode = ColorCorrectionMode::raw;
  // Per-channel factor. The paper's code: (0.1, 0.3, 1.0) for most scenes, (0.3, 0.4, 1.5) ficus.
  Vec3 tint = Vec3(1, 1, 1);
  // Display exponent: colour^(1/gamma). The paper's code: 1.8 for most scenes, 1.5 for ficus.
  double gamma = 1.0;
  double hue_shift_deg = 0;  // deg added to the HSV hue; 0 = unchanged
  double saturation = 1;     // factor on the HSV saturation (result clamped to [0, 1]); 1 = unchanged
};

template <class V>
void visit_fields(V& v, ColorCorrectionSettings& s) {
  v.choice("mode", s.mode,
           {{"raw", ColorCorrectionMode::raw}, {"tint_gamma", ColorCorrectionMode::tint_gamma}},
           "raw SH colour, or the paper's tint/gamma adjustment");
  v.vec3("tint", s.tint, Range::non_negative(), "per-channel factor");
  v.number("gamma", s.gamma, Range::positive(), "colour^(1/gamma)");
  v.number("hue_shift_deg", s.hue_shift_deg, Range::closed(-360, 360), "deg");
  v.number("saturation", s.saturation, Range::non_negative(), "factor");
}

// The paper code's water look for most scenes: tint (0.1, 0.3, 1.0), gamma 1.8.
ColorCorrectionSettings paper_water_color_correction();

// Applies `settings` to one colour (channels >= 0, as sh_to_color returns them).
Eigen::Vector3f correct_color(const Eigen::Vector3f& color, const ColorCorrectionSettings& settings);

}  // namespace gsph::render
