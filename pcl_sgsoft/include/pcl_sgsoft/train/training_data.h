/**
 * \file training_data.h
 * \brief Supervision for training: a template (parts, symmetry, field S~) and shapes anchored to it.
 */
#pragma once

#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/field/template_parts.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The canonical template and everything computed on it once. */
struct TrainingTemplate
{
  std::string name;
  Surface surface;
  std::shared_ptr<const DistanceMatrix> geodesics; ///< all pairs
  double sqrt_area = 1.0;
  std::vector<int> symmetry;
  TemplateParts parts;
  CorrespondenceField field;
  ShapeInputs inputs;
};

/** \brief A training shape whose vertices are anchored to template vertices (-1 = no anchor). */
struct AnchoredShape
{
  std::string name;
  ShapeInputs inputs;
  std::vector<int> anchor;
};

/** \brief Where training material comes from. */
struct RegisteredSetOptions
{
  std::string dataset;                 ///< benchmark-layout folder with .vts ground truth
  std::string template_shape;          ///< shape name used as the template
  std::vector<std::string> shapes;     ///< training shapes (never test shapes)
  std::string cache_dir;               ///< per-shape inputs and template geodesics are cached here
  int parts = 16;
  double midline_radius = 0.05;        ///< in units of sqrt(area): a centre this close to its mirror is midline
  CorrespondenceFieldOptions field;
  /** \brief Extra copies of each training shape with another triangulation (anchors traced),
   * cycling through CGAL isotropic remeshing, edge-collapse decimation and anisotropic
   * remeshing (remeshAnisotropic()). 0 = none. */
  int remeshed_variants = 0;
  double remesh_edge_min = 0.011, remesh_edge_max = 0.02; ///< isotropic edge length, units of sqrt(area)
  double decimate_keep_min = 0.6, decimate_keep_max = 0.95; ///< fraction of vertices decimation keeps
  /** \brief Virtual scans of each training and validation shape (randomTrainingScan(): one or two
   * sensors from random headings, noise, dropout), as point clouds anchored through the points'
   * source vertices. 0 = none. */
  int scan_variants = 0;
  TrainingScanOptions scans; ///< how many sensors those scans use
};

/** \brief Builds the template (symmetry from its own .vts/.sym.vts, mirror-consistent geodesic parts,
 * the field S~) and anchors each training shape through the common ground-truth index set.
 * Shapes named in \a validation_names are anchored the same way into \a validation (the
 * template is built once for both). Progress goes to stderr; expensive per-shape work is cached. */
void
loadRegisteredSet (const RegisteredSetOptions& options, const ShapeInputOptions& input_options,
                   TrainingTemplate& tmpl, std::vector<AnchoredShape>& shapes,
                   const std::vector<std::string>& validation_names = {},
                   std::vector<AnchoredShape>* validation = nullptr);

} // namespace sgsoft
} // namespace pcl
