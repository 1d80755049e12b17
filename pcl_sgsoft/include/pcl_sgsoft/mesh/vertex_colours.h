/**
 * \file vertex_colours.h
 * \brief Per-vertex RGB colours for showing maps and values (written into PLY files, drawn by
 * pcl_sgsoft_vis), without any rendering library.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief One RGB colour per vertex. */
using VertexColours = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** \brief Colours that vary smoothly over a shape: its centred coordinates, each axis stretched
 * over its range, as RGB. Transferring them through a map shows where each point went. */
VertexColours
coordinateColours (const Surface& surface);

/** \brief Heat-map colours (blue = 0 .. red = \a max_value) for per-vertex values. */
VertexColours
heatColours (const std::vector<double>& values, double max_value);

} // namespace sgsoft
} // namespace pcl
