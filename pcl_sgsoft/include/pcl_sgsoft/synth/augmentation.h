/**
 * \file augmentation.h
 * \brief Topological and geometric augmentations that keep each vertex's template anchor.
 *
 * Every operation returns a new surface whose vertex i carries anchors[i], the template
 * vertex it stands for. Operations that create vertices (remeshing, decimation,
 * subdivision, resampling) trace each new vertex to the closest point of the surface
 * they started from and inherit the anchor of that point's nearest face corner.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <random>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A surface whose vertices each know their template vertex. */
struct AnchoredSurface
{
  Surface surface;
  std::vector<int> anchors; ///< one per vertex: the template vertex it corresponds to
};

/** \brief The identity anchoring (vertex i is template vertex i). */
AnchoredSurface
anchorToItself (const Surface& surface);

/** \brief CGAL isotropic remeshing to \a edge_length (in units of sqrt(area)). */
AnchoredSurface
remeshIsotropic (const AnchoredSurface& in, double edge_length, int iterations = 3);

/** \brief Anisotropic remeshing with uneven density, as in the FAUST_a / SCAPE_a benchmarks.
 *
 * The surface is warped by an invertible map (a stretch by \a stretch along a random direction,
 * after a monotone sinusoidal warp along another one whose slope varies in
 * [1 - density_variation, 1 + density_variation]), remeshed isotropically there to
 * \a edge_length (units of sqrt(area) of the warped surface), and mapped back: triangles come
 * out about \a stretch times longer across the stretch direction than along it, and the
 * vertex density varies along the warp direction. Anchors are traced in the warped space. */
AnchoredSurface
remeshAnisotropic (const AnchoredSurface& in, double edge_length, double stretch, double density_variation,
                   std::mt19937_64& rng);
/** \brief Remeshing whose density grows steadily along a random direction, with triangles that
 * stay about equilateral (the kind of triangulation the FAUST_a meshes have: one side of the body
 * several times denser than the other).
 *
 * The surface is inverted in a sphere whose centre lies outside it along a random direction,
 * remeshed isotropically there to \a edge_length (units of sqrt(area) of the inverted surface),
 * and inverted back. Inversion is conformal, so triangles keep their shape, and it scales lengths
 * by 1 / |x - c|^2, so the triangles come out smaller the nearer they are to the centre. The
 * centre is placed so that vertex areas at the near and far ends of the surface differ by about
 * \a area_ratio (> 1). Anchors are traced in the inverted space. */
AnchoredSurface
remeshGraded (const AnchoredSurface& in, double edge_length, double area_ratio, std::mt19937_64& rng);

/** \brief CGAL edge-collapse decimation down to about \a target_vertices vertices. */
AnchoredSurface
decimate (const AnchoredSurface& in, int target_vertices);

/** \brief One step of Loop subdivision (about 4x the faces). */
AnchoredSurface
subdivideLoop (const AnchoredSurface& in);

/** \brief Moves each vertex along its normal by a Gaussian of \a sigma (units of sqrt(area)). */
AnchoredSurface
jitterVertices (const AnchoredSurface& in, double sigma, std::mt19937_64& rng);

/** \brief Random rotation (uniform on SO(3)) followed by per-axis scales in [1 - s, 1 + s]. */
AnchoredSurface
rotateAndScale (const AnchoredSurface& in, double anisotropy, std::mt19937_64& rng);

/** \brief Removes the part of the surface on one side of a random plane through a random vertex,
 * keeping about \a keep_fraction of the area (the largest remaining piece is kept). */
AnchoredSurface
cutByPlane (const AnchoredSurface& in, double keep_fraction, std::mt19937_64& rng);

/** \brief Removes a geodesic ball of \a radius (units of sqrt(area)) around a random vertex. */
AnchoredSurface
cutGeodesicBall (const AnchoredSurface& in, double radius, std::mt19937_64& rng);

/** \brief Area-uniform random points on the surface, without faces (a point cloud). */
AnchoredSurface
resampleToPointCloud (const AnchoredSurface& in, int points, std::mt19937_64& rng);

/** \brief The anchor each of \a points inherits from \a source: that of the nearest corner of
 * the face its closest surface point lies on. */
std::vector<int>
traceAnchors (const AnchoredSurface& source, const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& points);

/** \brief For each vertex of \a out, the distance from it to the position of its anchor on
 * \a reference (whose vertex i is template vertex reference.anchors[i]), in units of
 * sqrt(area of reference). Used to check that tracing stays local. */
std::vector<double>
anchorDisplacements (const AnchoredSurface& reference, const AnchoredSurface& out);

} // namespace sgsoft
} // namespace pcl
