#pragma once
// Colours for votes in [-1, 1] and for series (behaviors). No OGRE types, so it is unit-tested.
#include <cstddef>

namespace damn_rviz {

struct Color {
  float r = 0.f, g = 0.f, b = 0.f, a = 1.f;
};

enum class Palette {
  kRedGreen,   // -1 red, 0 grey, +1 green (diverging; the default)
  kGrayscale,  // -1 black .. +1 white
  kJet         // -1 blue .. +1 red
};

// Colour of a vote; values outside [-1, 1] are clamped, NaN gives magenta.
Color voteColor(Palette palette, double vote, float alpha = 1.f);
// A distinct colour for series i (a 10-colour qualitative palette, repeating).
Color seriesColor(std::size_t i, float alpha = 1.f);

}  // namespace damn_rviz
