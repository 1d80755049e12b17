#include "eigen_network.h"

#include "../blas_product.h"

#include <pcl_sgsoft/geodesics/centre_directions.h>

#include <unsupported/Eigen/SpecialFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

using Matrix = EigenNetwork::Matrix;

/** GELU as LibTorch computes it by default (with erf, not the tanh approximation). Eigen's
 * vectorised erf (a rational fit, a few ulp on [-4, 4]) is several times faster than std::erf,
 * which took a third of the forward pass. */
void
gelu (Matrix& x)
{
  x.array () = 0.5f * x.array () * (1.0f + (x.array () * 0.70710678118654752f).erf ());
}

float
softplus (float x)
{
  return x > 20.0f ? x : std::log1p (std::exp (x)); // LibTorch's threshold 20
}

void
softmaxRows (Matrix& x)
{
  for (Eigen::Index r = 0; r < x.rows (); ++r)
  {
    auto row = x.row (r);
    row = (row.array () - row.maxCoeff ()).exp ();
    row /= row.sum ();
  }
}

Eigen::RowVectorXf
vectorOf (const NamedTensor& t, long expected)
{
  if (t.shape.size () != 1 || t.shape[0] != expected)
    throw std::invalid_argument (t.name + ": expected " + std::to_string (expected) + " values");
  return Eigen::Map<const Eigen::RowVectorXf> (t.values.data (), expected);
}

/** \a a and \a b side by side (the same rows). */
Matrix
concatColumns (const Matrix& a, const Matrix& b)
{
  Matrix out (a.rows (), a.cols () + b.cols ());
  out << a, b;
  return out;
}

} // namespace

Matrix
EigenNetwork::Linear::operator() (const Matrix& x) const
{
  // Through the system's BLAS (OpenBLAS's AVX kernels): Eigen's own float product, built for
  // any x86-64, was three fifths of the forward pass. Row-major x times row-major W^T.
  Matrix y (x.rows (), weight.rows ());
  if (y.size () > 0)
    productWithTransposed (x.data (), static_cast<int> (x.rows ()), weight.data (), static_cast<int> (weight.rows ()),
                           static_cast<int> (x.cols ()), y.data ());
  y.rowwise () += bias;
  return y;
}

Matrix
EigenNetwork::LayerNorm::operator() (const Matrix& x) const
{
  Matrix y (x.rows (), x.cols ());
  for (Eigen::Index r = 0; r < x.rows (); ++r)
  {
    const float mean = x.row (r).mean ();
    const float variance = (x.row (r).array () - mean).square ().mean (); // biased, as LibTorch
    y.row (r) = ((x.row (r).array () - mean) / std::sqrt (variance + 1e-5f)).matrix ().cwiseProduct (weight) + bias;
  }
  return y;
}

Matrix
EigenNetwork::Mlp::operator() (const Matrix& x) const
{
  Matrix h = first (x);
  gelu (h);
  return second (h);
}

EigenNetwork::Linear
EigenNetwork::linear (const Tensors& tensors, const std::string& name)
{
  const auto& w = tensorNamed (tensors, name + ".weight");
  const auto& b = tensorNamed (tensors, name + ".bias");
  if (w.shape.size () != 2)
    throw std::invalid_argument (w.name + ": not a matrix");
  Linear l;
  l.weight = Eigen::Map<const Matrix> (w.values.data (), w.shape[0], w.shape[1]);
  l.bias = vectorOf (b, w.shape[0]);
  return l;
}

EigenNetwork::LayerNorm
EigenNetwork::layerNorm (const Tensors& tensors, const std::string& name)
{
  const auto& w = tensorNamed (tensors, name + ".weight");
  LayerNorm n;
  n.weight = vectorOf (w, w.size ());
  n.bias = vectorOf (tensorNamed (tensors, name + ".bias"), w.size ());
  return n;
}

EigenNetwork::Mlp
EigenNetwork::mlp (const Tensors& tensors, const std::string& name)
{
  return Mlp{linear (tensors, name + ".0"), linear (tensors, name + ".2")};
}

EigenNetwork::EigenNetwork (const ModelConfig& config, const std::vector<NamedTensor>& tensors)
    : config_ (config)
{
  const long in = inputChannels (config.inputs);
  input_mean_ = vectorOf (tensorNamed (tensors, "input_mean"), in);
  input_std_ = vectorOf (tensorNamed (tensors, "input_std"), in);
  distance_slope_ = vectorOf (tensorNamed (tensors, "distance_slope"), config.heads);
  aggregation_logits_ = vectorOf (tensorNamed (tensors, "aggregation_logits"), config.layers);
  vertex_in_ = linear (tensors, "vertex_mlp.0");
  vertex_norm_ = layerNorm (tensors, "vertex_mlp.1");
  vertex_out_ = linear (tensors, "vertex_mlp.3");
  patch_ = mlp (tensors, "patch_mlp");
  geodesic_ = mlp (tensors, "geodesic_mlp");
  for (int l = 0; l < config.layers; ++l)
  {
    const std::string name = "layer" + std::to_string (l);
    layers_.push_back ({layerNorm (tensors, name + ".norm1"), layerNorm (tensors, name + ".norm2"),
                        linear (tensors, name + ".qkv"), linear (tensors, name + ".out"),
                        linear (tensors, name + ".ffn1"), linear (tensors, name + ".ffn2")});
    layer_norms_.push_back (layerNorm (tensors, "layer_norm" + std::to_string (l)));
  }
  head1_ = linear (tensors, "head1");
  head2_ = linear (tensors, "head2");
  if (config.inputs.centre_directions)
  {
    direction_bias_ = mlp (tensors, "direction_bias_mlp");
    direction_token_ = mlp (tensors, "direction_token_mlp");
  }
  if (config.inputs.seen_directions)
  {
    seen_bias_ = mlp (tensors, "seen_bias_mlp");
    seen_token_ = mlp (tensors, "seen_token_mlp");
  }
  if (vertex_in_.weight.cols () != in || head2_.weight.rows () != config.descriptor_dim)
    throw std::invalid_argument ("the network's tensors do not fit its configuration");
  openBlas (); // every forward pass multiplies through it; opened here, while the model loads
}

Matrix
EigenNetwork::patchTokens (const ShapeInputs& in, const Matrix& h) const
{
  const long g = static_cast<long> (in.centres.size ());
  if (!config_.use_grouping)
  {
    Matrix centre (g, h.cols () + 1);
    for (long c = 0; c < g; ++c)
    {
      centre.row (c).head (h.cols ()) = h.row (in.centres[static_cast<std::size_t> (c)]);
      centre (c, h.cols ()) = 0.0f;
    }
    return patch_ (centre);
  }
  // A small point network over each patch's members (their features and their distance to the
  // centre in patch-radius units), max-pooled.
  const long m = in.groups.cols ();
  Matrix members (g * m, h.cols () + 1);
  for (long c = 0; c < g; ++c)
  {
    const float radius = std::max (in.group_distances (c, m - 1), 1e-6f);
    for (long j = 0; j < m; ++j)
    {
      members.row (c * m + j).head (h.cols ()) = h.row (in.groups (c, j));
      members (c * m + j, h.cols ()) = in.group_distances (c, j) / radius;
    }
  }
  const Matrix per_member = patch_ (members);
  Matrix tokens (g, per_member.cols ());
  for (long c = 0; c < g; ++c)
    tokens.row (c) = per_member.middleRows (c * m, m).colwise ().maxCoeff ();
  return tokens;
}

Matrix
EigenNetwork::encodeCentres (const ShapeInputs& in, Matrix& tokens) const
{
  const long g = static_cast<long> (in.centres.size ()), heads = config_.heads;
  Matrix bias;
  if (config_.use_geodesic_encoding)
  {
    // Order-free geodesic encoding: quantiles of each centre's distances to the others, picked as
    // LibTorch's linspace(0, g - 1, Q).round () picks them (float steps, halves to even).
    const int q = config_.distance_quantiles;
    std::vector<long> pick (static_cast<std::size_t> (q));
    const float step = q > 1 ? static_cast<float> (g - 1) / static_cast<float> (q - 1) : 0.0f;
    for (int i = 0; i < q; ++i)
    {
      const float at = i < q / 2 ? step * static_cast<float> (i) : static_cast<float> (g - 1) - step * static_cast<float> (q - i - 1);
      pick[static_cast<std::size_t> (i)] = std::clamp (static_cast<long> (std::nearbyint (at)), 0L, g - 1);
    }
    Matrix quantiles (g, q);
    std::vector<float> row (static_cast<std::size_t> (g));
    for (long c = 0; c < g; ++c)
    {
      for (long o = 0; o < g; ++o)
        row[static_cast<std::size_t> (o)] = in.centre_distances (c, o);
      std::sort (row.begin (), row.end ());
      for (int i = 0; i < q; ++i)
        quantiles (c, i) = row[static_cast<std::size_t> (pick[static_cast<std::size_t> (i)])];
    }
    tokens += geodesic_ (quantiles);
    bias.resize (heads * g, g);
    for (long hd = 0; hd < heads; ++hd)
      bias.middleRows (hd * g, g) = (-softplus (distance_slope_ (hd)) * 10.0f) * in.centre_distances;
  }
  // Centre directions, as each centre sees the others and (seen) as the others see it: a per-head
  // bias from each pair's (cosine, sine, distance), and a token term from their means.
  auto addDirectionBias = [&] (const Mlp& mlp, bool transposed) {
    Matrix pairs (g * g, 3);
    for (long a = 0; a < g; ++a)
      for (long b = 0; b < g; ++b)
      {
        const long from = transposed ? b : a, to = transposed ? a : b;
        pairs.row (a * g + b) << in.centre_directions.cosine (from, to), in.centre_directions.sine (from, to),
            in.centre_distances (a, b);
      }
    const Matrix per_pair = mlp (pairs); // (G x G) x H
    if (bias.size () == 0)
      bias = Matrix::Zero (heads * g, g);
    for (long hd = 0; hd < heads; ++hd)
      for (long a = 0; a < g; ++a)
        for (long b = 0; b < g; ++b)
          bias (hd * g + a, b) += per_pair (a * g + b, hd);
  };
  if (config_.inputs.centre_directions)
  {
    if (in.centre_directions.cosine.rows () != g)
      throw std::invalid_argument ("the model needs centre directions and the inputs have none");
    addDirectionBias (direction_bias_, false);
    tokens += direction_token_ (in.centre_directions.means);
  }
  if (config_.inputs.seen_directions)
  {
    addDirectionBias (seen_bias_, true);
    tokens += seen_token_ (in.centre_directions.seen_means);
  }
  return bias;
}

Matrix
EigenNetwork::layerForward (const Layer& layer, const Matrix& x, const Matrix& bias) const
{
  const long g = x.rows (), width = x.cols (), heads = config_.heads, d = width / heads;
  const Matrix qkv = layer.qkv (layer.norm1 (x)); // G x 3W: [q | k | v], each head's d columns in turn
  Matrix attended (g, width);
  const float scale = 1.0f / std::sqrt (static_cast<float> (d));
  for (long hd = 0; hd < heads; ++hd)
  {
    const auto q = qkv.middleCols (hd * d, d), k = qkv.middleCols (width + hd * d, d),
               v = qkv.middleCols (2 * width + hd * d, d);
    Matrix scores = (q * k.transpose ()) * scale;
    if (bias.size () > 0)
      scores += bias.middleRows (hd * g, g);
    softmaxRows (scores);
    attended.middleCols (hd * d, d) = scores * v;
  }
  const Matrix y = x + layer.out (attended);
  Matrix hidden = layer.ffn1 (layer.norm2 (y));
  gelu (hidden);
  return y + layer.ffn2 (hidden);
}

Matrix
EigenNetwork::describe (const ShapeInputs& in) const
{
  Matrix x = in.features;
  x = (x.rowwise () - input_mean_).array ().rowwise () / input_std_.array ();
  Matrix h = vertex_norm_ (vertex_in_ (x));
  gelu (h);
  h = vertex_out_ (h);
  gelu (h);

  Matrix tokens = patchTokens (in, h);
  const Matrix bias = encodeCentres (in, tokens);

  // Transformer fusion with the softmax-weighted sum of every layer's normalised output.
  Eigen::RowVectorXf alpha = (aggregation_logits_.array () - aggregation_logits_.maxCoeff ()).exp ();
  alpha /= alpha.sum ();
  Matrix fused = Matrix::Zero (tokens.rows (), tokens.cols ());
  Matrix t = tokens;
  for (std::size_t l = 0; l < layers_.size (); ++l)
  {
    t = layerForward (layers_[l], t, bias);
    fused += alpha (static_cast<Eigen::Index> (l)) * layer_norms_[l](t);
  }

  // Ungrouping: each vertex blends its nearest centres' tokens.
  const long n = in.ungroup.centres.rows ();
  Matrix per_vertex (n, fused.cols ());
  if (config_.use_grouping)
  {
    per_vertex.setZero ();
    for (long v = 0; v < n; ++v)
      for (long k = 0; k < in.ungroup.centres.cols (); ++k)
        per_vertex.row (v) += in.ungroup.weights (v, k) * fused.row (in.ungroup.centres (v, k));
  }
  else
    for (long v = 0; v < n; ++v)
      per_vertex.row (v) = fused.row (in.ungroup.centres (v, 0));

  Matrix hidden = head1_ (concatColumns (per_vertex, h));
  gelu (hidden);
  Matrix out = head2_ (hidden);
  for (long v = 0; v < out.rows (); ++v)
    out.row (v) /= std::max (out.row (v).norm (), 1e-12f);
  return out;
}

} // namespace sgsoft
} // namespace pcl
