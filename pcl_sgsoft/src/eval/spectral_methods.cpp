#include <pcl_sgsoft/eval/spectral_methods.h>

namespace pcl {
namespace sgsoft {

DescriptorMatrix
SpectralMethod::compute (const Surface& surface) const
{
  const Eigenpairs eig = unitAreaEigenpairs (surface, options_.eigenpairs);
  DescriptorMatrix d = kind_ == Kind::Hks ? heatKernelSignature (eig, options_) : waveKernelSignature (eig, options_);
  // Log scale: signature values span orders of magnitude across scales, and L2 on logs weighs them evenly.
  return d.array ().max (1e-12f).log ().matrix ();
}

} // namespace sgsoft
} // namespace pcl
