/**
 * \file spectral_descriptors.h
 * \brief Heat and wave kernel signatures (HKS, WKS): intrinsic, isometry-invariant per-vertex descriptors.
 */
#pragma once

#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

namespace pcl {
namespace sgsoft {

/** \brief How many eigenpairs and which scales the signatures use. */
struct SpectralOptions
{
  int eigenpairs = 64;
  int hks_scales = 16; ///< diffusion times, log-spaced over [t_min, t_max]
  int wks_energies = 16; ///< log-eigenvalue centres, evenly spaced over the used spectrum
  /** Diffusion times for a surface of unit area (the signatures normalise the surface first):
   * about [4 ln 10 / lambda_64, 4 ln 10 / lambda_1] (Sun et al.) for human bodies, where
   * lambda_1 ~ 4 and lambda_64 ~ 770 (measured on FAUST_r and TOSCA meshes). */
  double hks_t_min = 1e-2, hks_t_max = 1.0;
  /** WKS energy range, as log eigenvalues of a unit-area surface (log 4 to log 770 as above). */
  double wks_log_lambda_min = 1.5, wks_log_lambda_max = 6.6;
};

/** \brief Eigenpairs of \a surface after scaling it to unit area (so scales are comparable across shapes). */
Eigenpairs
unitAreaEigenpairs (const Surface& surface, int count);

/** \brief HKS(x, t) = sum_k exp(-lambda_k t) phi_k(x)^2, each scale divided by its area-weighted mean
 * (the heat trace), which removes the dependence on the number of eigenpairs' truncation tail. */
DescriptorMatrix
heatKernelSignature (const Eigenpairs& eig, const SpectralOptions& options);

/** \brief WKS(x, e) = sum_k phi_k(x)^2 g_e(log lambda_k) / sum_k g_e(log lambda_k), g_e a Gaussian of width 7 steps. */
DescriptorMatrix
waveKernelSignature (const Eigenpairs& eig, const SpectralOptions& options);

} // namespace sgsoft
} // namespace pcl
