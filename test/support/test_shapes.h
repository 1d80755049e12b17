// Small shapes generated for tests (the benchmark meshes are never used in tests).
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <string>

namespace sgsoft_test {

/** Unit-radius sphere: n Fibonacci points triangulated by their convex hull (a spherical Delaunay mesh). */
pcl::sgsoft::Surface
makeSphere (int n, double radius = 1.0);

/** Flat nx x ny grid in the z = 0 plane, spacing h, two triangles per cell. */
pcl::sgsoft::Surface
makeGrid (int nx, int ny, double h = 1.0);

/** A fresh empty directory under the test's temporary area. */
std::string
freshDirectory (const std::string& name);

/** Writes text to a file and returns its path. */
std::string
writeText (const std::string& path, const std::string& text);

} // namespace sgsoft_test

namespace sgsoft_test {

/** A bumpy ellipsoid with no symmetry (distinct eigenvalues, chiral local geometry). */
pcl::sgsoft::Surface
makeBumpyShape (int n);

/** \a s rotated by a fixed rotation, scaled by \a scale and moved. */
pcl::sgsoft::Surface
rigidlyMoved (const pcl::sgsoft::Surface& s, double scale = 1.0);

/** \a s reflected in the x = 0 plane (faces reoriented so normals stay outward). */
pcl::sgsoft::Surface
mirrored (const pcl::sgsoft::Surface& s);

/** |a - b| / |a| (Frobenius norms). */
double
relativeDifference (const pcl::sgsoft::DescriptorMatrix& a, const pcl::sgsoft::DescriptorMatrix& b);

} // namespace sgsoft_test

#include <pcl_sgsoft/model/model_config.h>

namespace sgsoft_test {

/** A network small enough for tests (tens of thousands of parameters), with the given descriptor size. */
pcl::sgsoft::ModelConfig
smallModelConfig (int descriptor_dim = 16, int layers = 2);

} // namespace sgsoft_test
