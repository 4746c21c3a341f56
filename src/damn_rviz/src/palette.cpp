#include "damn_rviz/palette.h"

#include <algorithm>
#include <cmath>

namespace damn_rviz {

namespace {
Color lerp(const Color& a, const Color& b, double t, float alpha) {
  const float u = static_cast<float>(t);
  return Color{a.r + (b.r - a.r) * u, a.g + (b.g - a.g) * u, a.b + (b.b - a.b) * u, alpha};
}
}  // namespace

Color voteColor(Palette palette, double vote, float alpha) {
  if (std::isnan(vote)) return Color{1.f, 0.f, 1.f, alpha};
  const double v = std::min(1.0, std::max(-1.0, vote));
  switch (palette) {
    case Palette::kGrayscale: {
      const float g = static_cast<float>(0.1 + 0.9 * (v + 1.0) / 2.0);
      return Color{g, g, g, alpha};
    }
    case Palette::kJet: {
      const double t = (v + 1.0) / 2.0;  // 0 .. 1
      auto ramp = [](double x) { return static_cast<float>(std::min(1.0, std::max(0.0, 1.5 - std::fabs(x)))); };
      return Color{ramp(4.0 * t - 3.0), ramp(4.0 * t - 2.0), ramp(4.0 * t - 1.0), alpha};
    }
    case Palette::kRedGreen:
    default: {
      const Color red{0.85f, 0.1f, 0.1f, 1.f}, grey{0.45f, 0.45f, 0.45f, 1.f}, green{0.1f, 0.85f, 0.2f, 1.f};
      return v < 0 ? lerp(grey, red, -v, alpha) : lerp(grey, green, v, alpha);
    }
  }
}

Color seriesColor(std::size_t i, float alpha) {
  // Matplotlib's tab10, without the orange and blue used for combined and smoothed.
  static const float k[10][3] = {{0.17f, 0.63f, 0.17f}, {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f},
                                 {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f},
                                 {0.74f, 0.74f, 0.13f}, {0.09f, 0.75f, 0.81f}, {0.12f, 0.47f, 0.71f},
                                 {1.00f, 0.50f, 0.05f}};
  const float* c = k[i % 10];
  return Color{c[0], c[1], c[2], alpha};
}

}  // namespace damn_rviz
