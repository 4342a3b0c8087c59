#include "robodyn/scalars/band_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn {

void write_band_plot_svg(const std::string& path, const std::string& title, const std::string& y_label,
                         const std::vector<double>& t, const std::vector<PlotBand>& bands) {
  if (t.size() < 2) throw Error("write_band_plot_svg: expected at least two times");
  double y_min = 1e300, y_max = -1e300;
  for (const PlotBand& b : bands) {
    if (b.mean.size() != t.size() || (!b.sigma.empty() && b.sigma.size() != t.size()))
      throw Error("write_band_plot_svg: band '" + b.label + "' does not have one value per time");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double s = b.sigma.empty() ? 0.0 : b.sigma[i];
      y_min = std::min(y_min, b.mean[i] - s);
      y_max = std::max(y_max, b.mean[i] + s);
    }
  }
  const double pad = 0.05 * (y_max - y_min + 1e-12);
  y_min -= pad;
  y_max += pad;
  const double W = 900, H = 450, left = 70, right = 20, top = 40, bottom = 50;
  auto X = [&](double x) { return left + (x - t.front()) / (t.back() - t.front()) * (W - left - right); };
  auto Y = [&](double y) { return top + (y_max - y) / (y_max - y_min) * (H - top - bottom); };
  std::ostringstream svg;
  char buf[160];
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title << "</text>\n";
  // Axes with five ticks each.
  svg << "<g stroke=\"#888\" stroke-width=\"1\">";
  std::snprintf(buf, sizeof buf, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\"/>", left, H - bottom, W - right, H - bottom);
  svg << buf;
  std::snprintf(buf, sizeof buf, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\"/>", left, top, left, H - bottom);
  svg << buf << "</g>\n";
  for (int k = 0; k <= 5; ++k) {
    const double tx = t.front() + k * (t.back() - t.front()) / 5, yy = y_min + k * (y_max - y_min) / 5;
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.3g</text>\n", X(tx),
                  H - bottom + 18, tx);
    svg << buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n", left - 6, Y(yy) + 4, yy);
    svg << buf;
  }
  svg << "<text x=\"" << W / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">t [s]</text>\n";
  svg << "<text transform=\"translate(18," << H / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << y_label << "</text>\n";
  auto polyline = [&](const PlotBand& b, double k, const char* extra) {
    svg << "<polyline fill=\"none\" stroke=\"" << b.color << "\" " << extra << " points=\"";
    for (std::size_t i = 0; i < t.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(t[i]), Y(b.mean[i] + k * (b.sigma.empty() ? 0 : b.sigma[i])));
      svg << buf;
    }
    svg << "\"/>\n";
  };
  for (std::size_t n = 0; n < bands.size(); ++n) {
    const PlotBand& b = bands[n];
    if (!b.sigma.empty() && !b.dashed) {  // filled band: upper edge forward, lower edge back
      svg << "<polygon fill=\"" << b.color << "\" fill-opacity=\"0.25\" stroke=\"none\" points=\"";
      for (std::size_t i = 0; i < t.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(t[i]), Y(b.mean[i] + b.sigma[i]));
        svg << buf;
      }
      for (std::size_t i = t.size(); i-- > 0;) {
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(t[i]), Y(b.mean[i] - b.sigma[i]));
        svg << buf;
      }
      svg << "\"/>\n";
    }
    polyline(b, 0.0, b.dashed ? "stroke-width=\"1\" stroke-dasharray=\"2,2\"" : "stroke-width=\"1.5\"");
    if (!b.sigma.empty() && b.dashed) {
      polyline(b, 1.0, "stroke-width=\"1\" stroke-dasharray=\"5,3\"");
      polyline(b, -1.0, "stroke-width=\"1\" stroke-dasharray=\"5,3\"");
    }
    std::snprintf(buf, sizeof buf, "<rect x=\"%g\" y=\"%zu\" width=\"14\" height=\"10\" fill=\"%s\"/>", W - right - 300,
                  static_cast<std::size_t>(top + 4 + 18 * n), b.color.c_str());
    svg << buf << "<text x=\"" << W - right - 280 << "\" y=\"" << top + 13 + 18 * n << "\">" << b.label << "</text>\n";
  }
  svg << "</svg>\n";
  std::ofstream out(path);
  if (!out || !(out << svg.str())) throw Error("cannot write '" + path + "'");
}

}  // namespace robodyn
