#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <cmath>

namespace pcl {
namespace sgsoft {

Eigenpairs
unitAreaEigenpairs (const Surface& surface, int count)
{
  Surface unit = surface;
  normalizeToUnitArea (unit);
  return smallestEigenpairs (surfaceLaplacian (unit), count);
}

DescriptorMatrix
heatKernelSignature (const Eigenpairs& eig, const SpectralOptions& o)
{
  const Eigen::Index n = eig.vectors.rows ();
  const Eigen::MatrixXd phi2 = eig.vectors.array ().square ();
  DescriptorMatrix out (n, o.hks_scales);
  for (int s = 0; s < o.hks_scales; ++s)
  {
    const double frac = o.hks_scales > 1 ? static_cast<double> (s) / (o.hks_scales - 1) : 0.0;
    const double t = o.hks_t_min * std::pow (o.hks_t_max / o.hks_t_min, frac);
    const Eigen::VectorXd decay = (-t * eig.values.array ().max (0.0)).exp ();
    const Eigen::VectorXd h = phi2 * decay;
    const double trace = h.dot (eig.mass) / eig.mass.sum ();
    out.col (s) = (h / trace).cast<float> ();
  }
  return out;
}

DescriptorMatrix
waveKernelSignature (const Eigenpairs& eig, const SpectralOptions& o)
{
  const Eigen::Index n = eig.vectors.rows ();
  const Eigen::MatrixXd phi2 = eig.vectors.array ().square ();
  // The zero eigenvalue has no log energy; skip it (its eigenfunction is constant anyway).
  Eigen::VectorXd log_lambda = eig.values.array ().max (1e-12).log ();
  const double step = o.wks_energies > 1 ? (o.wks_log_lambda_max - o.wks_log_lambda_min) / (o.wks_energies - 1) : 1.0;
  const double sigma = 7.0 * step;
  DescriptorMatrix out (n, o.wks_energies);
  for (int e = 0; e < o.wks_energies; ++e)
  {
    const double centre = o.wks_log_lambda_min + step * e;
    Eigen::VectorXd g = (-(log_lambda.array () - centre).square () / (2.0 * sigma * sigma)).exp ();
    g[0] = 0.0;
    const double norm = std::max (g.sum (), 1e-300);
    out.col (e) = (phi2 * g / norm).cast<float> ();
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl
