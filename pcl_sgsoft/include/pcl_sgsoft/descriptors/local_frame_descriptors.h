/**
 * \file local_frame_descriptors.h
 * \brief Local geometry at several radii, in right-handed local reference frames.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Radii (in units of sqrt(area)) of the neighbourhoods described. */
struct LocalFrameOptions
{
  std::vector<double> radii{0.03, 0.06, 0.12};
  /** Mesh neighbours weighted by vertex area (density-independent). false: plain vertex
   * averages, as the first shipped human model was trained with. */
  bool area_weighted = true;
  /** false: the moments odd in the frame's third axis (the ones a reflection negates, see
   * kLocalFrameOddMoments) are set to zero by the network's input pipeline, so that the
   * inputs tell left from right only through the orientation channels, which are smooth.
   * The shipped zero-shot model's left-right decision rests on these moments, and on some real
   * bodies it matches the arms and shoulders to the other side; a model trained without them
   * has to use the orientation channels (measured, with the trade-off: docs/BENCHMARKS.md). */
  bool odd_moments = true;
};

/** \brief Number of values per vertex for \a options (kLocalFrameValuesPerRadius per radius). */
int
localFrameDescriptorSize (const LocalFrameOptions& options = LocalFrameOptions ());

constexpr int kLocalFrameValuesPerRadius = 12;

/** \brief Positions, within each radius's kLocalFrameValuesPerRadius values, of the moments odd
 * in the frame's third axis: a reflection of the surface negates exactly these. */
constexpr int kLocalFrameOddMoments[4] = {6, 7, 8, 11};

/** \brief Consistently oriented normals of a bare point cloud: PCA normals of 16-point
 * neighbourhoods, orientation carried over a minimum spanning tree of the neighbour graph
 * (weights 1 - |n_i . n_j|); each connected piece then takes the sign for which the sum of
 * n . (p - centroid) is positive (outward on a closed surface, towards the sensor on a
 * one-sided scan of a body). */
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
pointCloudNormals (const Surface& cloud);

/** \brief Moments of each vertex's neighbourhood in its local frame (n, x, n x x).
 *
 * n is the vertex normal (mesh) or pointCloudNormals() (cloud). Neighbours are weighted
 * by their vertex area on a mesh (so the values do not depend on the sampling density); x is
 * the dominant tangent direction of the neighbourhood, its sign fixed by the
 * third moment along it; the third axis completes a right-handed frame. The
 * values are therefore invariant to rotation, translation and uniform scale,
 * while moments odd in the third axis change sign under a reflection: a
 * mirrored shape is a different input, so left and right stay distinguishable.
 */
DescriptorMatrix
localFrameDescriptors (const Surface& surface, const LocalFrameOptions& options = LocalFrameOptions ());

} // namespace sgsoft
} // namespace pcl
