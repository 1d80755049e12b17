/**
 * \file curve_plot.h
 * \brief A small software line plot written as PNG (no display, no OpenGL).
 */
#pragma once

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief One curve of a plot. */
struct PlotSeries
{
  std::string label;
  std::vector<double> x, y;
};

/** \brief Draws the series with axes, ticks and a legend into a PNG.
 * Rasterised in memory and written with VTK's PNG writer; text via VTK's FreeType tools,
 * so it works on machines without a display. */
void
drawLinePlot (const std::string& path, const std::vector<PlotSeries>& series, const std::string& x_label,
              const std::string& y_label, int width = 900, int height = 600);

} // namespace sgsoft
} // namespace pcl
