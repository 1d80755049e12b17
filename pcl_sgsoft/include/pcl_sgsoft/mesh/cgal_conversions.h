/**
 * \file cgal_conversions.h
 * \brief Surface <-> CGAL::Surface_mesh. Includes CGAL: keep it out of other public headers.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

namespace pcl {
namespace sgsoft {

using CgalKernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

/** \brief A CGAL surface mesh whose vertex i is surface vertex i. */
CgalMesh
toCgalMesh (const Surface& surface);

/** \brief Vertices and triangles of a CGAL mesh (it must be triangulated). */
Surface
fromCgalMesh (const CgalMesh& mesh, const std::string& origin = "CGAL::Surface_mesh");

} // namespace sgsoft
} // namespace pcl
