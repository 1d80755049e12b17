#include "sgsoft_network.h"

#include <iterator>

namespace pcl {
namespace sgsoft {
namespace {

template <typename M> torch::Tensor
floatTensor (const M& m)
{
  return torch::from_blob (const_cast<float*> (m.data ()), {static_cast<long> (m.rows ()), static_cast<long> (m.cols ())},
                           torch::kFloat32)
      .clone ();
}

template <typename M> torch::Tensor
longTensor (const M& m)
{
  return torch::from_blob (const_cast<int*> (m.data ()), {static_cast<long> (m.rows ()), static_cast<long> (m.cols ())},
                           torch::kInt32)
      .to (torch::kLong);
}

torch::nn::Sequential
zeroOutputMlp (int in, int hidden, int out)
{
  torch::nn::Linear last (hidden, out);
  torch::NoGradGuard no_grad;
  last->weight.zero_ ();
  last->bias.zero_ ();
  return torch::nn::Sequential (torch::nn::Linear (in, hidden), torch::nn::GELU (), last);
}

} // namespace

InputTensors
toTensors (const ShapeInputs& in)
{
  InputTensors t;
  t.features = floatTensor (in.features);
  t.centres = torch::tensor (std::vector<int64_t> (in.centres.begin (), in.centres.end ()), torch::kLong);
  t.groups = longTensor (in.groups);
  t.group_distances = floatTensor (in.group_distances);
  t.ungroup_centres = longTensor (in.ungroup.centres);
  t.ungroup_weights = floatTensor (in.ungroup.weights);
  t.centre_distances = floatTensor (in.centre_distances);
  if (in.centre_directions.cosine.size () > 0)
  {
    t.centre_directions = torch::stack ({floatTensor (in.centre_directions.cosine), floatTensor (in.centre_directions.sine)}, 2);
    t.direction_means = floatTensor (in.centre_directions.means);
    t.seen_means = floatTensor (in.centre_directions.seen_means);
  }
  return t;
}

GeodesicTransformerLayerImpl::GeodesicTransformerLayerImpl (int w, int h, int ffn) : heads (h), width (w)
{
  norm1 = register_module ("norm1", torch::nn::LayerNorm (torch::nn::LayerNormOptions ({w})));
  norm2 = register_module ("norm2", torch::nn::LayerNorm (torch::nn::LayerNormOptions ({w})));
  qkv = register_module ("qkv", torch::nn::Linear (w, 3 * w));
  out = register_module ("out", torch::nn::Linear (w, w));
  ffn1 = register_module ("ffn1", torch::nn::Linear (w, ffn));
  ffn2 = register_module ("ffn2", torch::nn::Linear (ffn, w));
}

torch::Tensor
GeodesicTransformerLayerImpl::forward (const torch::Tensor& x, const torch::Tensor& bias)
{
  const long g = x.size (0), d = width / heads;
  auto q = qkv->forward (norm1->forward (x)).view ({g, 3, heads, d}).permute ({1, 2, 0, 3}); // 3 x H x G x d
  auto scores = torch::matmul (q[0], q[1].transpose (1, 2)) / std::sqrt (static_cast<double> (d));
  if (bias.defined ())
    scores = scores + bias;
  auto attended = torch::matmul (torch::softmax (scores, -1), q[2]); // H x G x d
  auto y = x + out->forward (attended.permute ({1, 0, 2}).reshape ({g, width}));
  return y + ffn2->forward (torch::gelu (ffn1->forward (norm2->forward (y))));
}

SGSoftNetworkImpl::SGSoftNetworkImpl (const ModelConfig& c) : config (c)
{
  const int in = inputChannels (c.inputs), vw = c.vertex_width, w = c.token_width;
  input_mean = register_buffer ("input_mean", torch::zeros ({in}));
  input_std = register_buffer ("input_std", torch::ones ({in}));
  vertex_mlp = register_module (
      "vertex_mlp", torch::nn::Sequential (torch::nn::Linear (in, vw), torch::nn::LayerNorm (torch::nn::LayerNormOptions ({vw})),
                                           torch::nn::GELU (), torch::nn::Linear (vw, vw), torch::nn::GELU ()));
  // Members see their own features and their distance to the centre (in patch-radius units).
  patch_mlp = register_module ("patch_mlp", torch::nn::Sequential (torch::nn::Linear (vw + 1, w), torch::nn::GELU (),
                                                                   torch::nn::Linear (w, w)));
  geodesic_mlp = register_module ("geodesic_mlp", torch::nn::Sequential (torch::nn::Linear (c.distance_quantiles, w),
                                                                         torch::nn::GELU (), torch::nn::Linear (w, w)));
  distance_slope = register_parameter ("distance_slope", torch::linspace (-1.0, 2.0, c.heads));
  for (int l = 0; l < c.layers; ++l)
  {
    layers.push_back (register_module ("layer" + std::to_string (l), GeodesicTransformerLayer (w, c.heads, c.ffn_width)));
    layer_norms.push_back (
        register_module ("layer_norm" + std::to_string (l), torch::nn::LayerNorm (torch::nn::LayerNormOptions ({w}))));
  }
  aggregation_logits = register_parameter ("aggregation_logits", torch::zeros ({c.layers}));
  head1 = register_module ("head1", torch::nn::Linear (w + vw, w));
  head2 = register_module ("head2", torch::nn::Linear (w, c.descriptor_dim));
  part_head = register_module ("part_head", torch::nn::Linear (w, c.parts));
  if (c.inputs.centre_directions)
  {
    direction_bias_mlp = register_module ("direction_bias_mlp", zeroOutputMlp (3, 16, c.heads));
    direction_token_mlp =
        register_module ("direction_token_mlp", zeroOutputMlp (2 * static_cast<int> (std::size (kCentreDirectionScales)), w, w));
  }
  if (c.inputs.seen_directions)
  {
    seen_bias_mlp = register_module ("seen_bias_mlp", zeroOutputMlp (3, 16, c.heads));
    seen_token_mlp =
        register_module ("seen_token_mlp", zeroOutputMlp (2 * static_cast<int> (std::size (kCentreDirectionScales)), w, w));
  }
}

NetworkOutput
SGSoftNetworkImpl::forward (const InputTensors& in)
{
  const auto x = (in.features - input_mean) / input_std;
  const auto h = vertex_mlp->forward (x); // N x Vw

  // Patch tokens: a small point network over each patch's members, max-pooled.
  torch::Tensor tokens;
  if (config.use_grouping)
  {
    const long g = in.groups.size (0), m = in.groups.size (1);
    auto members = h.index_select (0, in.groups.reshape ({-1})).view ({g, m, -1});
    const auto radius = in.group_distances.select (1, m - 1).clamp_min (1e-6).unsqueeze (1);
    auto dist = (in.group_distances / radius).unsqueeze (2);
    tokens = std::get<0> (patch_mlp->forward (torch::cat ({members, dist}, 2)).max (1));
  }
  else
  {
    auto centre = h.index_select (0, in.centres);
    tokens = patch_mlp->forward (torch::cat ({centre, torch::zeros ({centre.size (0), 1})}, 1));
  }

  // Order-free geodesic encoding: where each centre sits among the others.
  torch::Tensor bias;
  if (config.use_geodesic_encoding)
  {
    const auto sorted = std::get<0> (in.centre_distances.sort (1));
    const long g = sorted.size (1);
    const auto pick = torch::linspace (0, g - 1, config.distance_quantiles).round ().to (torch::kLong);
    tokens = tokens + geodesic_mlp->forward (sorted.index_select (1, pick));
    bias = -torch::nn::functional::softplus (distance_slope).view ({-1, 1, 1}) * in.centre_distances.unsqueeze (0) * 10.0;
  }

  // Centre directions: where the others lie, with its sense of rotation (left from right).
  if (config.inputs.centre_directions)
  {
    if (!in.centre_directions.defined ())
      throw std::invalid_argument ("the model needs centre directions and the inputs have none");
    const auto pair = torch::cat ({in.centre_directions, in.centre_distances.unsqueeze (2)}, 2); // G x G x 3
    const auto direction_bias = direction_bias_mlp->forward (pair).permute ({2, 0, 1});         // H x G x G
    bias = bias.defined () ? bias + direction_bias : direction_bias;
    tokens = tokens + direction_token_mlp->forward (in.direction_means);
  }
  // And as the others see each centre: on which side of them it lies.
  if (config.inputs.seen_directions)
  {
    const auto seen = torch::cat ({in.centre_directions.transpose (0, 1), in.centre_distances.unsqueeze (2)}, 2);
    bias = bias + seen_bias_mlp->forward (seen).permute ({2, 0, 1});
    tokens = tokens + seen_token_mlp->forward (in.seen_means);
  }

  // Transformer fusion with hierarchical aggregation of every layer's output.
  const auto alpha = torch::softmax (aggregation_logits, 0);
  torch::Tensor fused = torch::zeros_like (tokens);
  auto t = tokens;
  for (std::size_t l = 0; l < layers.size (); ++l)
  {
    t = layers[l]->forward (t, bias);
    fused = fused + alpha[static_cast<long> (l)] * layer_norms[l]->forward (t);
  }

  // Ungrouping: each vertex interpolates its nearest centres' tokens.
  torch::Tensor per_vertex;
  if (config.use_grouping)
  {
    const long n = in.ungroup_centres.size (0), k = in.ungroup_centres.size (1);
    per_vertex = (fused.index_select (0, in.ungroup_centres.reshape ({-1})).view ({n, k, -1}) *
                  in.ungroup_weights.unsqueeze (2))
                     .sum (1);
  }
  else
    per_vertex = fused.index_select (0, in.ungroup_centres.select (1, 0));

  const auto hidden = torch::gelu (head1->forward (torch::cat ({per_vertex, h}, 1)));
  NetworkOutput out;
  out.descriptors = torch::nn::functional::normalize (head2->forward (hidden),
                                                      torch::nn::functional::NormalizeFuncOptions ().dim (1));
  out.part_logits = part_head->forward (hidden);
  return out;
}

} // namespace sgsoft
} // namespace pcl
