// A minimal SVG line plot with shaded ±σ bands (the paper's Figure 4 style), written
// directly so the showcases need no plotting library.
#pragma once

#include <string>
#include <vector>

namespace robodyn {

struct PlotBand {
  std::string label;
  std::vector<double> mean;   ///< one value per time
  std::vector<double> sigma;  ///< band half-width; empty for a plain line
  std::string color;          ///< CSS colour
  bool dashed = false;        ///< dashed band edges instead of a filled band
};

/// Writes an SVG of every band over `t` (same length as each band's mean); robodyn::Error if
/// the file cannot be written or the sizes differ.
void write_band_plot_svg(const std::string& path, const std::string& title, const std::string& y_label,
                         const std::vector<double>& t, const std::vector<PlotBand>& bands);

}  // namespace robodyn
