/**
 * \file model_config.h
 * \brief The network's architecture and input settings; saved inside every model file.
 */
#pragma once

#include <pcl_sgsoft/model/shape_inputs.h>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Architecture of the SGSoft network (see DESIGN.md, "Data flow at inference"). */
struct ModelConfig
{
  ShapeInputOptions inputs;
  int vertex_width = 64;     ///< per-vertex feature width
  int token_width = 128;     ///< patch token width
  int layers = 4;            ///< transformer layers
  int heads = 4;
  int ffn_width = 256;
  int descriptor_dim = 64;   ///< dimension of the unit descriptor z(x)
  int parts = 16;            ///< part-logit classes (the template's part count)
  int distance_quantiles = 16; ///< geodesic encoding: quantiles of each centre's distances to the others
  bool use_grouping = true;  ///< ablation: false = tokens from centre vertices only, nearest-centre ungrouping
  bool use_geodesic_encoding = true; ///< ablation: false = no distance quantiles, no attention distance bias
};

/** \brief JSON text of a configuration (every field written). */
std::string
modelConfigToJson (const ModelConfig& config);

/** \brief Parses JSON written by modelConfigToJson(); missing fields keep their defaults.
 * \throws std::runtime_error on malformed JSON or out-of-range values. */
ModelConfig
modelConfigFromJson (const std::string& json);

} // namespace sgsoft
} // namespace pcl
