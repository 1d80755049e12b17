/**
 * \file shape_scene.h
 * \brief VTK rendering of coloured surfaces and correspondence lines: a window or a PNG.
 *
 * Lives in the separate pcl_sgsoft_vis library so that the core library does not
 * depend on VTK's rendering and windowing modules.
 */
#pragma once

#include <pcl_sgsoft/mesh/vertex_colours.h>

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {


/** \brief One shape of a scene: drawn as a shaded mesh, or as points when it has no faces. */
struct SceneShape
{
  Surface surface;
  VertexColours colours;                       ///< one per vertex; empty = light grey
  Eigen::RowVector3d offset = Eigen::RowVector3d::Zero (); ///< added to every vertex
};

/** \brief A line segment between two scene points (after offsets). */
struct SceneLine
{
  Eigen::RowVector3d from, to;
  Eigen::Matrix<unsigned char, 1, 3> colour{40, 40, 40};
};

struct SceneOptions
{
  int width = 1400, height = 800;
  std::string title = "pcl_sgsoft";
  double point_size = 3.0;
  /** Camera looks along -z (at the shapes' front for y-up shapes) unless this is set. */
  Eigen::RowVector3d view_direction = Eigen::RowVector3d (0, 0, -1);
  Eigen::RowVector3d view_up = Eigen::RowVector3d (0, 1, 0);
};

/** \brief Renders offscreen into \a png_path. Needs an X display (for example under xvfb-run).
 * \throws std::runtime_error when there is no display or the file cannot be written. */
void
renderScenePng (const std::vector<SceneShape>& shapes, const std::vector<SceneLine>& lines,
                const SceneOptions& options, const std::string& png_path);

/** \brief Opens an interactive window (rotate / zoom with the mouse, q to quit). */
void
showScene (const std::vector<SceneShape>& shapes, const std::vector<SceneLine>& lines, const SceneOptions& options);

/** \brief Centres each shape, scales it to unit height and places them on a grid of \a columns
 * (row-major, left to right, top to bottom) with a gap of \a gap heights between cells. */
void
layoutGrid (std::vector<SceneShape>& shapes, int columns, double gap = 0.15);

/** \brief True when an X display is available for rendering. */
bool
haveDisplay ();

} // namespace sgsoft
} // namespace pcl
