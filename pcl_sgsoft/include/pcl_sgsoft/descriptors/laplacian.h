/**
 * \file laplacian.h
 * \brief The cotangent Laplacian, lumped mass matrix and their smallest eigenpairs.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pcl {
namespace sgsoft {

/** \brief Stiffness and mass of the linear finite-element Laplacian on a triangle mesh. */
struct Laplacian
{
  Eigen::SparseMatrix<double> stiffness; ///< cotangent weights, positive semi-definite (L 1 = 0)
  Eigen::VectorXd mass;                  ///< lumped (barycentric) vertex areas
};

/** \brief Builds the cotangent Laplacian of \a surface (faces only; isolated vertices get a tiny mass). */
Laplacian
cotangentLaplacian (const Surface& surface);

/** \brief The Laplacian of a bare point cloud: cotangent weights and areas of its local
 * umbrella triangulation (see localTriangulation()), divided by the triangles' multiplicity. */
Laplacian
pointCloudLaplacian (const Surface& cloud);

/** \brief cotangentLaplacian() for a mesh, pointCloudLaplacian() for a cloud. */
Laplacian
surfaceLaplacian (const Surface& surface);

/** \brief The \a count smallest eigenpairs of L phi = lambda M phi, M-orthonormal. */
struct Eigenpairs
{
  Eigen::VectorXd values;  ///< ascending, the first is ~0
  Eigen::MatrixXd vectors; ///< N x count, column k belongs to values[k]
  Eigen::VectorXd mass;    ///< the lumped mass the vectors are orthonormal under
};

/** \brief Solves the generalised eigenproblem by shift-invert Lanczos (Spectra): up to 64
 * eigenpairs in one solve, more in bands of 64 above them (each band shifted into its part of the
 * spectrum, deflated against the eigenpairs found, and checked by the factorisation's inertia to
 * follow on without a gap; one solve for all of them if a band would not). The result is the
 * same, to the solver's tolerance, as one solve, at two thirds of its cost for 128.
 * \throws std::runtime_error when it does not converge. */
Eigenpairs
smallestEigenpairs (const Laplacian& laplacian, int count);

/** \brief The first \a count eigenpairs of \a eig (all of them when it has fewer). */
Eigenpairs
leadingEigenpairs (const Eigenpairs& eig, int count);

} // namespace sgsoft
} // namespace pcl
