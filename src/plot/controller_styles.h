#pragma once
// One look per controller, the same in every comparison figure (compare, robustness), so that
// a reader learns it once: colour, dash pattern and width. The four shipped controllers have
// fixed looks that differ in all three (drawn together, thick solid under thin dashed, every
// line stays visible where two coincide):
//   fuzzy-adrc  blue        solid       width 3.5
//   adrc        vermillion  dashed      width 2
//   ladrc       green       dash-dot    width 1.5
//   ctc-pd      purple      dotted      width 1.5
// Any other name gets the next free colour of the palette, a solid line, width 1.5.

#include <string>
#include <vector>

namespace adrc {

struct ControllerStyle {
  std::string colour;  ///< "#rrggbb"
  std::string dash;    ///< gnuplot dash type: "solid" or "(a,b,…)"
  double width = 1.5;  ///< line width
  /// "lc rgb '#…' lw W dt D", the argument of `set linetype k`.
  std::string LineType() const;
};

/// The look of `name`; `index` (its position in the figure) chooses the colour of a name
/// that is not one of the four shipped controllers.
ControllerStyle StyleOfController(const std::string& name, std::size_t index);

/// LineType() of every controller of `names`, in order (FigureOptions::line_styles).
std::vector<std::string> ControllerLineStyles(const std::vector<std::string>& names);

/// The positions 0 … n−1 of `names` in drawing order: widest line first, so that the thinner
/// lines are drawn on top of the wider ones (ties keep the given order).
std::vector<std::size_t> WidestFirst(const std::vector<std::string>& names);

}  // namespace adrc
