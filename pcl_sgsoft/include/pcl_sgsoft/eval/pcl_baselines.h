/**
 * \file pcl_baselines.h
 * \brief PCL's hand-crafted descriptors (FPFH, SHOT) as benchmark baselines.
 */
#pragma once

#include <pcl_sgsoft/eval/descriptor_method.h>

namespace pcl {
namespace sgsoft {

/** \brief Support radii in units of sqrt(surface area), chosen on FAUST_r training
 * shapes 000-079 only (scripts/tune_baselines.sh; see docs/BENCHMARKS.md). */
constexpr double kFpfhDefaultRadius = 0.10;
constexpr double kShotDefaultRadius = 0.10;

/** \brief Fast Point Feature Histograms (pcl::FPFHEstimationOMP), 33 values per vertex.
 * Normals come from the mesh (area-weighted) or, for clouds, from PCL's normal estimation. */
class FpfhMethod : public DescriptorMethod
{
public:
  explicit FpfhMethod (const MethodOptions& options = MethodOptions ());
  std::string
  name () const override
  {
    return "fpfh";
  }
  DescriptorMatrix
  compute (const Surface& surface) const override;

private:
  double radius_;
  int threads_;
};

/** \brief Signature of Histograms of OrienTations (pcl::SHOTEstimationOMP), 352 values per vertex. */
class ShotMethod : public DescriptorMethod
{
public:
  explicit ShotMethod (const MethodOptions& options = MethodOptions ());
  std::string
  name () const override
  {
    return "shot";
  }
  DescriptorMatrix
  compute (const Surface& surface) const override;

private:
  double radius_;
  int threads_;
};

/** \brief Makes "fpfh" and "shot" known to makeDescriptorMethod(). These baselines live in
 * the library pcl_sgsoft_baselines (it links PCL's features library, which the core library
 * does not load); a program that names them by string calls this once first. */
void
registerPclBaselines ();

} // namespace sgsoft
} // namespace pcl
