/**
 * \file line_plot.h
 * \brief Line plots (VTK's Charts module) written as PNG, and the harness's error curves.
 */
#pragma once

#include <pcl_sgsoft/eval/evaluation.h>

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

/** \brief Draws the series with axes and a legend into a PNG, rendered offscreen by VTK's
 * Charts module, y from 0 to 1 when \a fixed_y_range (fractions), else fitted. Needs an X
 * display (under xvfb-run where there is none).
 * \throws std::invalid_argument when a series' x and y differ in length */
void
drawLinePlot (const std::string& path, const std::vector<PlotSeries>& series, const std::string& x_label,
              const std::string& y_label, int width = 900, int height = 600, bool fixed_y_range = false);

/** \brief The cumulative error curves of \a results (fraction of correspondences under each
 * threshold), one line per result. */
void
writeCurvePlot (const std::string& path, const std::vector<DatasetResult>& results);

} // namespace sgsoft
} // namespace pcl
