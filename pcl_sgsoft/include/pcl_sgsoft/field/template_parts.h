/**
 * \file template_parts.h
 * \brief A template's left-right symmetry map and its mirror-consistent part labels.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Each vertex's mirror vertex from a shape's own ground truth: vertex gt[k] mirrors to sym_gt[k]
 * (the FAUST/TOSCA .vts / .sym.vts convention). Vertices the ground truth skips take the
 * mirror of their geodesically nearest covered vertex. */
std::vector<int>
symmetryFromGroundTruth (const DistanceMatrix& all_pairs, const std::vector<int>& gt, const std::vector<int>& sym_gt);

/** \brief Part labels and which part mirrors which. */
struct TemplateParts
{
  std::vector<int> labels; ///< part of each vertex
  std::vector<int> mirror; ///< mirror[p] = the part that mirrors part p (p itself on the midline)
  int count () const { return static_cast<int> (mirror.size ()); }
};

/** \brief Mirror-consistent geodesic parts: centres are picked by farthest-point sampling in
 * mirror pairs (c, symmetry[c]), a centre whose mirror is within \a midline_radius of it
 * makes one midline part, and every vertex joins its geodesically nearest centre.
 * This stands in for skinning-weight parts where a template has no skeleton. */
TemplateParts
symmetricGeodesicParts (const DistanceMatrix& all_pairs, const std::vector<int>& symmetry, int count,
                        double midline_radius);

/** \brief Fraction of vertices v with symmetry[symmetry[v]] == v. */
double
involutionRate (const std::vector<int>& symmetry);

} // namespace sgsoft
} // namespace pcl
