// The SGSoft network as LibTorch modules, for training (pcl_sgsoft_train); inference runs the
// same network in Eigen (eigen_network.h). Private: torch stays out of public headers.
#pragma once

#include "network_tensors.h"

#include <pcl_sgsoft/model/model_config.h>

#include <torch/torch.h>

namespace pcl {
namespace sgsoft {

/** Tensors of one shape's inputs (see ShapeInputs), on the CPU. */
struct InputTensors
{
  torch::Tensor features;         // N x C float
  torch::Tensor centres;          // G long
  torch::Tensor groups;           // G x M long
  torch::Tensor group_distances;  // G x M float
  torch::Tensor ungroup_centres;  // N x k long
  torch::Tensor ungroup_weights;  // N x k float
  torch::Tensor centre_distances; // G x G float
  torch::Tensor centre_directions; // G x G x 2 float (cosine, sine); undefined unless the inputs have them
  torch::Tensor direction_means;   // G x 2S float (CentreDirections::means); likewise
  torch::Tensor seen_means;        // G x 2S float (CentreDirections::seen_means); likewise
};

InputTensors
toTensors (const ShapeInputs& inputs);

/** Network outputs for one shape. */
struct NetworkOutput
{
  torch::Tensor descriptors; // N x D, unit rows
  torch::Tensor part_logits; // N x P
};

/** Pre-norm transformer layer whose attention scores get a learned per-head geodesic bias. */
struct GeodesicTransformerLayerImpl : torch::nn::Module
{
  GeodesicTransformerLayerImpl (int width, int heads, int ffn);
  torch::Tensor
  forward (const torch::Tensor& x, const torch::Tensor& bias); // x: G x W, bias: H x G x G
  int heads, width;
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};
  torch::nn::Linear qkv{nullptr}, out{nullptr}, ffn1{nullptr}, ffn2{nullptr};
};
TORCH_MODULE (GeodesicTransformerLayer);

struct SGSoftNetworkImpl : torch::nn::Module
{
  explicit SGSoftNetworkImpl (const ModelConfig& config);
  NetworkOutput
  forward (const InputTensors& in);

  ModelConfig config;
  torch::Tensor input_mean, input_std;    // buffers: per-channel input standardisation
  torch::nn::Sequential vertex_mlp{nullptr}, patch_mlp{nullptr}, geodesic_mlp{nullptr};
  torch::Tensor distance_slope;           // H: attention bias = -softplus(slope) * distance
  std::vector<GeodesicTransformerLayer> layers;
  std::vector<torch::nn::LayerNorm> layer_norms;
  torch::Tensor aggregation_logits;       // L: hierarchical aggregation weights (softmax)
  torch::nn::Linear head1{nullptr}, head2{nullptr}, part_head{nullptr};
  // Centre directions (inputs.centre_directions): a per-head attention bias from each pair's
  // (cosine, sine, distance), and a token term from their distance-weighted means (CentreDirections::means).
  // Their last layers start at zero, so that a model that gains them computes what it did.
  torch::nn::Sequential direction_bias_mlp{nullptr}, direction_token_mlp{nullptr};
  // The same from the other side (inputs.seen_directions): a bias from the transposed pair's
  // (cosine, sine, distance), a token term from CentreDirections::seen_means; also zero at first.
  torch::nn::Sequential seen_bias_mlp{nullptr}, seen_token_mlp{nullptr};
};
TORCH_MODULE (SGSoftNetwork);

} // namespace sgsoft
} // namespace pcl
