/**
 * \file virtual_scanner.h
 * \brief A depth sensor's view of a mesh: what one viewpoint sees, as points (or a range-image
 * mesh) that remember the mesh vertex each came from.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief How the virtual scanner looks at a mesh. */
struct VirtualScanOptions
{
  /** Direction the sensor looks along (from the sensor towards the mesh); the rays are parallel
   * (an orthographic sensor) and cover the mesh's silhouette seen from there. */
  Eigen::Vector3d direction{0.0, 0.0, -1.0};
  int rows = 160, cols = 160; ///< rays across the silhouette's bounding rectangle
  double noise = 0.002;       ///< depth noise (standard deviation along the ray), in units of sqrt(area)
  double dropout = 0.0;       ///< fraction of returns lost at random, in [0, 1)
  /** Also triangulate the range image: neighbouring returns whose depths differ by less than
   * this many ray spacings are joined (0: a bare point cloud). */
  double triangulate_depth_jump = 0.0;
  std::uint64_t seed = 1;     ///< noise and dropout are reproducible
};

/** \brief What the scanner saw. */
struct VirtualScan
{
  Surface surface;                ///< the returns (a cloud, or a mesh when triangulated)
  std::vector<int> source_vertex; ///< per return, the scanned mesh's vertex nearest the hit point on its triangle
};

/** \brief Scans \a mesh from one viewpoint: each ray's first hit, moved along the ray by the
 * sensor noise. Ground truth follows the scan: a return's source vertex is the corner of the hit
 * triangle with the largest barycentric weight.
 * \throws std::invalid_argument for a point cloud, a zero direction or an empty image */
VirtualScan
virtualScan (const Surface& mesh, const VirtualScanOptions& options = VirtualScanOptions ());

/** \brief \a count directions spread around a body standing along +y (MakeHuman and FAUST's up
 * axis), looking at it horizontally: 1 is from the front (-z), 2 front and back, 4 adds the sides. */
std::vector<Eigen::Vector3d>
aroundTheBody (int count);

/** \brief Scans \a mesh from each of \a directions (the other settings of \a options, seeds
 * \a options.seed, +1, ...) and merges the returns into one cloud, each remembering its source vertex.
 * \throws std::invalid_argument without directions, or as virtualScan() */
VirtualScan
virtualScanFrom (const Surface& mesh, const std::vector<Eigen::Vector3d>& directions,
                 const VirtualScanOptions& options = VirtualScanOptions ());

/** \brief Scans \a mesh from each of aroundTheBody (\a views) directions (the other settings of
 * \a options, seeds \a options.seed, +1, ...) and merges the returns into one cloud, each
 * remembering its source vertex. */
VirtualScan
virtualScanAroundTheBody (const Surface& mesh, int views, const VirtualScanOptions& options = VirtualScanOptions ());

/** \brief How often randomTrainingScan() uses more than one sensor. */
struct TrainingScanOptions
{
  double second_sensor = 0.25; ///< probability of a second sensor roughly opposite the first
  /** Probability of 3 or 4 sensors spread around the body instead (as sgsoft_eval
   * --partial-views 4 merges them); 0 leaves the draws exactly as they were without it. */
  double all_round = 0.0;
};

/** \brief A scan of a body standing along +y as training material: one sensor from a random
 * heading and elevation (-0.3 to 0.6 rad), more as \a options says, 80-140 rays a side (fewer
 * with several sensors: about 2,500-8,000 returns in all), depth noise up to 0.004 sqrt(area)
 * and dropout up to 20%. */
VirtualScan
randomTrainingScan (const Surface& mesh, std::mt19937_64& rng, const TrainingScanOptions& options = TrainingScanOptions ());

} // namespace sgsoft
} // namespace pcl
