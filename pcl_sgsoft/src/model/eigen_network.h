// The SGSoft network's forward pass in Eigen: the inference path, so that describing a shape
// needs no LibTorch (whose start-up alone costs about 0.65 s on a 2-core machine). It computes
// what SGSoftNetworkImpl::forward (sgsoft_network.cpp, the trainer's LibTorch modules) computes,
// to within float rounding; a test holds the two together.
#pragma once

#include "network_tensors.h"

#include <pcl_sgsoft/model/shape_inputs.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace sgsoft {

class EigenNetwork
{
public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /** \throws std::out_of_range or std::invalid_argument when \a tensors do not fit \a config. */
  EigenNetwork (const ModelConfig& config, const std::vector<NamedTensor>& tensors);

  /** Unit descriptors, one row per vertex. */
  Matrix
  describe (const ShapeInputs& inputs) const;

private:
  struct Linear
  {
    Matrix weight; // out x in
    Eigen::RowVectorXf bias;
    Matrix
    operator() (const Matrix& x) const;
  };
  struct LayerNorm
  {
    Eigen::RowVectorXf weight, bias;
    Matrix
    operator() (const Matrix& x) const;
  };
  /** Linear, GELU, Linear. */
  struct Mlp
  {
    Linear first, second;
    Matrix
    operator() (const Matrix& x) const;
  };
  struct Layer
  {
    LayerNorm norm1, norm2;
    Linear qkv, out, ffn1, ffn2;
  };

  using Tensors = std::vector<NamedTensor>;
  static Linear linear (const Tensors& tensors, const std::string& name);
  static LayerNorm layerNorm (const Tensors& tensors, const std::string& name);
  static Mlp mlp (const Tensors& tensors, const std::string& name);

  Matrix patchTokens (const ShapeInputs& in, const Matrix& h) const;
  /** Adds the geodesic encoding and the centre-direction terms to \a tokens, and returns the
   * attention bias they give: per head a G x G block (row h * G + i); empty when none. */
  Matrix encodeCentres (const ShapeInputs& in, Matrix& tokens) const;
  Matrix layerForward (const Layer& layer, const Matrix& x, const Matrix& bias) const;

  ModelConfig config_;
  Eigen::RowVectorXf input_mean_, input_std_, distance_slope_, aggregation_logits_;
  Linear vertex_in_, vertex_out_;
  LayerNorm vertex_norm_;
  Mlp patch_, geodesic_, direction_bias_, direction_token_, seen_bias_, seen_token_;
  std::vector<Layer> layers_;
  std::vector<LayerNorm> layer_norms_;
  Linear head1_, head2_;
};

} // namespace sgsoft
} // namespace pcl
