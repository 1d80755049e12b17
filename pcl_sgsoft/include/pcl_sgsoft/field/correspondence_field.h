/**
 * \file correspondence_field.h
 * \brief The geodesic correspondence field S~ on a template (paper, supplementary A.1).
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Parameters of S~ and the supplementary's ablation switches. */
struct CorrespondenceFieldOptions
{
  int k_base = 32, k_min = 8, k_max = 50;
  /** Exponent of the density in K_i = clip(round(k_base * rho_i^alpha), k_min, k_max). */
  double alpha = 0.5;
  /** Gaussian width in units of sqrt(template area); 0.03 worked in the prototype (DESIGN.md). */
  double sigma = 0.03;
  double density_eps = 1e-12;
  bool adaptive_k = true;   ///< false: every row uses k_base neighbours (ablation "uniform K")
  bool saliency = true;     ///< false: no (1 + |kappa_v|) weight (ablation "no saliency")
  bool same_part_mask = true; ///< false: no part mask (ablation "no part mask")
};

/** \brief S~ as a sparse row-stochastic matrix: row i is the correspondence distribution of anchor i. */
struct CorrespondenceField
{
  Eigen::SparseMatrix<float, Eigen::RowMajor> weights; ///< N x N, each row sums to 1
  std::vector<int> neighbourhood_size;                 ///< K_i of each row
};

/** \brief Builds S~ on a template.
 * \param template_surface the template mesh (any scale; distances are divided by sqrt(area))
 * \param all_pairs its all-pairs geodesic distances (row i = distances from vertex i)
 * \param part_labels one label per vertex (used by the same-part mask) */
CorrespondenceField
buildCorrespondenceField (const Surface& template_surface, const DistanceMatrix& all_pairs,
                          const std::vector<int>& part_labels,
                          const CorrespondenceFieldOptions& options = CorrespondenceFieldOptions ());

/** \brief Writes the field as a compact binary file. */
void
saveCorrespondenceField (const std::string& path, const CorrespondenceField& field);

/** \brief Reads a field written by saveCorrespondenceField(). \throws std::runtime_error on a bad file. */
CorrespondenceField
loadCorrespondenceField (const std::string& path);

} // namespace sgsoft
} // namespace pcl
