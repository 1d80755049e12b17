/**
 * \file centre_directions.h
 * \brief Oriented geodesic directions between patch centres: the network's left-right cue of
 * whole-body extent.
 *
 * Distances between centres cannot tell a body from its mirror image, and the local-frame
 * moments can only at the scale of one patch, where real scans and the synthetic bodies differ
 * (the zero-shot model matches the arms of some real bodies to the other arms). The direction
 * in which another centre lies, measured at a centre against an intrinsic reference direction
 * in the tangent plane, carries the orientation of the whole arrangement: its sine changes sign
 * under a reflection. It is built from geodesic distances alone (the gradient of the distance to
 * centre b, fitted over the neighbouring centres), which depend little on the triangulation.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief For every ordered pair of centres (a, b): the cosine and sine of the angle at a from
 * the reference direction to the direction towards b, each times the reference's reliability at
 * a (in [0, 1); 0 on the diagonal).
 *
 * The reference direction is the gradient of the centres' mean geodesic distance (it points
 * away from the middle of the body); it is unreliable where that gradient is small next to its
 * median over the centres, and the factor says so. Gradients are least-squares fits over the
 * nearest centres, in the tangent plane of the vertex normal (mesh) or of pointCloudNormals()
 * (cloud). Invariant to rotation, translation and uniform scale; a reflection negates the sine. */
struct CentreDirections
{
  DistanceMatrix cosine; ///< G x G
  DistanceMatrix sine;   ///< G x G
  /** G x 2S: at each centre, the means of (cosine, sine) over the other centres weighted by
   * exp(-distance / scale), for each of kCentreDirectionScales, each column scaled to unit root
   * mean square over the centres: pseudo-scalars of the whole neighbourhood, which say on which
   * side of the reference direction the body lies. */
  DistanceMatrix means;
  /** G x 2S: the same means of the transposed pairs: at each centre a, of the (cosine, sine) at
   * the other centres b of the direction towards a. How the rest of the body sees a centre: on a
   * limb, where the directions towards the others nearly all follow the limb and their sines say
   * little, the torso sees it on one side or the other. */
  DistanceMatrix seen_means;

  /** \brief Negates what a reflection negates: the sines and the means of the sines. */
  void
  mirror ();
};

/** \brief Scales (units of sqrt(area)) of CentreDirections::means. */
constexpr double kCentreDirectionScales[3] = {0.1, 0.2, 0.4};

/** \brief Centre directions of \a surface.
 * \param centres G centre vertices of \a surface
 * \param centre_distances G x G geodesic distances between them
 * \throws std::invalid_argument when the sizes disagree or a centre is out of range */
CentreDirections
centreDirections (const Surface& surface, const std::vector<int>& centres, const DistanceMatrix& centre_distances);

} // namespace sgsoft
} // namespace pcl
