#include "torch_bridge.h"
#include <pcl_sgsoft/atomic_file.h>
#include "../model/threading.h"

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/train/mapped_set.h>
#include <pcl_sgsoft/train/trainer.h>

#include <nlohmann/json.hpp>

#include <malloc.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <iostream>
#include <random>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

using Clock = std::chrono::steady_clock;

struct LossTerms
{
  torch::Tensor total, soft, part, sym;
};

/** The template-side tensors every step needs. */
struct TemplateTensors
{
  torch::Tensor part_labels;      // N_T long
  torch::Tensor mirror_part;      // P long
  torch::Tensor lateral_part;     // P bool: the part has a distinct mirror
  const CorrespondenceField* field = nullptr;
};

double
learningRate (const TrainConfig& c, int step)
{
  if (step < c.warmup_steps)
    return c.lr * (step + 1) / c.warmup_steps;
  if (c.constant_lr)
    return c.lr;
  const double p = std::min (1.0, static_cast<double> (step - c.warmup_steps) / std::max (1, c.steps - c.warmup_steps));
  return c.lr * (c.final_lr_fraction + (1.0 - c.final_lr_fraction) * 0.5 * (1.0 + std::cos (M_PI * p)));
}

/** Curriculum weight of the correspondence and symmetry terms: 0, then a cosine ramp to 1. */
double
blendWeight (const TrainConfig& c, int step)
{
  if (step < c.part_only_steps)
    return 0.0;
  if (c.blend_steps <= 0)
    return 1.0;
  const double p = std::min (1.0, static_cast<double> (step - c.part_only_steps) / c.blend_steps);
  return 0.5 * (1.0 - std::cos (M_PI * p));
}

/** The field's rows for anchors \a h as padded (column, weight) pairs: S x K_max each. */
std::pair<torch::Tensor, torch::Tensor>
fieldSupport (const CorrespondenceField& field, const std::vector<int>& h)
{
  long k_max = 1;
  for (int a : h)
    k_max = std::max<long> (k_max, field.weights.outerIndexPtr ()[a + 1] - field.weights.outerIndexPtr ()[a]);
  auto cols = torch::zeros ({static_cast<long> (h.size ()), k_max}, torch::kLong);
  auto weights = torch::zeros ({static_cast<long> (h.size ()), k_max});
  auto c = cols.accessor<int64_t, 2> ();
  auto w = weights.accessor<float, 2> ();
  for (std::size_t r = 0; r < h.size (); ++r)
  {
    long k = 0;
    for (Eigen::SparseMatrix<float, Eigen::RowMajor>::InnerIterator it (field.weights, h[r]); it; ++it, ++k)
    {
      c[static_cast<long> (r)][k] = it.col ();
      w[static_cast<long> (r)][k] = it.value ();
    }
  }
  return {cols, weights};
}

LossTerms
losses (const TrainConfig& c, const NetworkOutput& shape, const NetworkOutput& tmpl, const TemplateTensors& t,
        const std::vector<int>& sample, const std::vector<int>& anchors, double blend)
{
  const auto idx = torch::tensor (std::vector<int64_t> (sample.begin (), sample.end ()), torch::kLong);
  const auto h = torch::tensor (std::vector<int64_t> (anchors.begin (), anchors.end ()), torch::kLong);
  const auto z = shape.descriptors.index_select (0, idx);
  const auto a = torch::matmul (z, tmpl.descriptors.t ()) / c.temperature; // S x N_T, cosine / tau

  LossTerms l;
  const auto ce = torch::nn::functional::CrossEntropyFuncOptions ().label_smoothing (c.label_smoothing);
  const auto anchor_part = t.part_labels.index_select (0, h);
  l.part = 0.5 * (torch::nn::functional::cross_entropy (shape.part_logits.index_select (0, idx), anchor_part, ce) +
                  torch::nn::functional::cross_entropy (tmpl.part_logits, t.part_labels, ce));

  // log p(i, v) = a(i, v) - logsumexp_u a(i, u); S~ rows are sparse, so only their support is gathered.
  const auto lse = torch::logsumexp (a, 1, true);
  if (c.loss == CorrespondenceLoss::Hard)
    l.soft = -(a.gather (1, h.unsqueeze (1)) - lse).mean ();
  else
  {
    const auto [cols, weights] = fieldSupport (*t.field, anchors);
    const auto logp = a.gather (1, cols) - lse;
    if (c.loss == CorrespondenceLoss::Soft)
      l.soft = -(weights * logp).sum (1).mean ();
    else
    {
      // Squared error between softmax rows and S~: sum_v p^2 - 2 sum_v p S~ + sum_v S~^2.
      const auto p = torch::softmax (a, 1);
      l.soft = (p.pow (2).sum (1) - 2.0 * (weights * logp.exp ()).sum (1) + weights.pow (2).sum (1)).mean ();
    }
  }

  // Symmetry: the mean cosine similarity to the mirror part of the anchor's part is penalised
  // (lateral parts only). By linearity it is the similarity to that part's mean template descriptor.
  l.sym = torch::zeros ({});
  if (c.symmetry_loss)
  {
    const auto lateral = t.lateral_part.index_select (0, anchor_part);
    if (lateral.any ().item<bool> ())
    {
      const auto onehot = torch::one_hot (t.part_labels, t.mirror_part.size (0)).to (torch::kFloat); // N_T x P
      const auto part_mean = torch::matmul (onehot.t (), tmpl.descriptors) / onehot.sum (0).clamp_min (1.0).unsqueeze (1);
      const auto mirror = t.mirror_part.index_select (0, anchor_part);
      const auto sim = (z * part_mean.index_select (0, mirror)).sum (1);
      l.sym = sim.masked_select (lateral).mean ();
    }
  }
  l.total = c.weight_part * l.part + blend * (c.weight_soft * l.soft + c.weight_sym * l.sym);
  return l;
}

/** Mean geodesic error (x1) of each validation shape mapped onto the template, over anchored vertices. */
double
validate (SGSoftNetwork& net, const std::vector<InputTensors>& shapes, const std::vector<AnchoredShape>& info,
          const InputTensors& tmpl_in, const TrainingTemplate& tmpl,
          std::vector<std::pair<std::string, double>>* per_shape = nullptr)
{
  if (shapes.empty ())
    return -1;
  torch::NoGradGuard no_grad;
  net->eval ();
  const auto t = net->forward (tmpl_in).descriptors.contiguous ();
  DescriptorMatrix td (t.size (0), t.size (1));
  std::memcpy (td.data (), t.data_ptr<float> (), sizeof (float) * static_cast<std::size_t> (t.numel ()));
  double sum = 0;
  long count = 0;
  for (std::size_t s = 0; s < shapes.size (); ++s)
  {
    const auto d = net->forward (shapes[s]).descriptors.contiguous ();
    DescriptorMatrix sd (d.size (0), d.size (1));
    std::memcpy (sd.data (), d.data_ptr<float> (), sizeof (float) * static_cast<std::size_t> (d.numel ()));
    const auto nn = exactNearestNeighbours (sd, td, DescriptorMetric::Cosine);
    double shape_sum = 0;
    long shape_count = 0;
    for (std::size_t v = 0; v < info[s].anchor.size (); ++v)
      if (info[s].anchor[v] >= 0)
      {
        shape_sum += (*tmpl.geodesics) (info[s].anchor[v], nn.index[v]) / tmpl.sqrt_area;
        ++shape_count;
      }
    sum += shape_sum;
    count += shape_count;
    if (per_shape)
      per_shape->emplace_back (info[s].name, shape_count ? shape_sum / shape_count : -1.0);
  }
  net->train ();
  return count ? sum / count : -1;
}

/** The template, training and validation shapes of a run (synthetic sets: the training shapes
 * only \a with_training_shapes; registered sets are small and always read whole). */
void
loadRunData (const TrainConfig& c, TrainingTemplate& tmpl, std::vector<AnchoredShape>& train, std::vector<AnchoredShape>& val,
             bool with_training_shapes = true)
{
  if (c.synthetic)
    loadSyntheticSet (c.synthetic_set, c.model.inputs, c.data, tmpl, train, &val, with_training_shapes);
  else
    loadRegisteredSet (c.data, c.model.inputs, tmpl, train, c.validation_shapes, &val);
}

std::string
formatDuration (double seconds)
{
  const long s = std::lround (std::max (0.0, seconds));
  std::ostringstream o;
  o << s / 3600 << "h" << std::setw (2) << std::setfill ('0') << (s / 60) % 60 << "m" << std::setw (2) << s % 60 << "s";
  return o.str ();
}

} // namespace

namespace {

/** The training shapes (registered ones first, then from mapped_begin the synthetic ones carried
 * onto the registered template), the validation shapes and the template. */
struct RunData
{
  TrainingTemplate tmpl;
  std::vector<AnchoredShape> train, val;
  std::size_t mapped_begin = 0;
};

RunData
loadAllRunData (const TrainConfig& c)
{
  RunData d;
  loadRunData (c, d.tmpl, d.train, d.val);
  d.mapped_begin = d.train.size ();
  if (!c.mapped_set.template_map.empty ())
  {
    auto mapped = loadMappedSet (c.mapped_set, c.model.inputs, d.tmpl);
    std::move (mapped.begin (), mapped.end (), std::back_inserter (d.train));
  }
  std::cerr << "template " << d.tmpl.name << ": " << d.tmpl.surface.numVertices () << " vertices, "
            << d.tmpl.parts.count () << " parts, field " << d.tmpl.field.weights.nonZeros () << " non-zeros; "
            << d.train.size () << " training and " << d.val.size () << " validation shapes\n";
  return d;
}

TemplateTensors
templateTensors (const TrainingTemplate& tmpl)
{
  TemplateTensors tt;
  tt.part_labels = torch::tensor (std::vector<int64_t> (tmpl.parts.labels.begin (), tmpl.parts.labels.end ()), torch::kLong);
  tt.mirror_part = torch::tensor (std::vector<int64_t> (tmpl.parts.mirror.begin (), tmpl.parts.mirror.end ()), torch::kLong);
  tt.lateral_part = tt.mirror_part != torch::arange (tmpl.parts.count (), torch::kLong);
  tt.field = &tmpl.field;
  return tt;
}

/** Input standardisation from the training shapes, accumulated shape by shape in double
 * (concatenating every vertex of a 2500-shape set first would take 4 GB). */
void
standardiseInputs (SGSoftNetwork& net, const std::vector<InputTensors>& train)
{
  torch::NoGradGuard no_grad;
  torch::Tensor sum, sum_sq;
  double count = 0;
  for (const auto& t : train)
  {
    const auto f = t.features.to (torch::kDouble);
    sum = sum.defined () ? sum + f.sum (0) : f.sum (0);
    sum_sq = sum_sq.defined () ? sum_sq + f.square ().sum (0) : f.square ().sum (0);
    count += static_cast<double> (f.size (0));
  }
  const auto mean = sum / count;
  const auto variance = ((sum_sq - count * mean.square ()) / std::max (1.0, count - 1.0)).clamp_min (0.0);
  net->input_mean.copy_ (mean.to (torch::kFloat));
  net->input_std.copy_ (variance.sqrt ().to (torch::kFloat).clamp_min (1e-6));
}

/** A continuation keeps the standardisation its model was trained with. */
void
startFrom (const std::string& init_model, SGSoftModel& model)
{
  const auto init = SGSoftModel::load (init_model); // its errors name the file
  try
  {
    model.copyParametersFrom (*init);
  }
  catch (const ModelError& e)
  {
    throw ModelError (init_model + " (init_model): " + e.what ());
  }
  std::cerr << "starting from " << init_model << "\n";
}

/** The step a checkpoint was written at, with the network and optimiser restored from it. */
int
resumeFrom (const fs::path& checkpoint, SGSoftNetwork& net, torch::optim::AdamW& optimizer)
{
  torch::serialize::InputArchive archive;
  archive.load_from (checkpoint.string ());
  torch::serialize::InputArchive net_archive, opt_archive;
  archive.read ("network", net_archive);
  archive.read ("optimizer", opt_archive);
  net->load (net_archive);
  optimizer.load (opt_archive);
  c10::IValue s;
  archive.read ("step", s);
  std::cerr << "resuming from " << checkpoint << " at step " << s.toInt () << "\n";
  return static_cast<int> (s.toInt ());
}

/** Written to a temporary name and renamed, so a kill never leaves half a checkpoint. */
void
saveCheckpoint (const fs::path& checkpoint, int step, SGSoftNetwork& net, torch::optim::AdamW& optimizer,
                SGSoftModel& model)
{
  torch::serialize::OutputArchive archive, net_archive, opt_archive;
  net->save (net_archive);
  optimizer.save (opt_archive);
  archive.write ("network", net_archive);
  archive.write ("optimizer", opt_archive);
  archive.write ("step", c10::IValue (static_cast<int64_t> (step)));
  replaceFileAtomically (checkpoint.string (), [&] (const std::string& temporary) { archive.save_to (temporary); });
  copyTorchNetwork (net, model);
  model.save ((checkpoint.parent_path () / "latest.sgsoft").string ());
}

void
saveSnapshot (const TrainConfig& c, int step, SGSoftNetwork& net, SGSoftModel& model)
{
  copyTorchNetwork (net, model);
  const fs::path dir = fs::path (c.checkpoint_dir) / "snapshots";
  fs::create_directories (dir);
  char name[32];
  std::snprintf (name, sizeof name, "step_%06d.sgsoft", step);
  model.save ((dir / name).string ());
}

/** The shape a step trains on: synthetic ones (from mapped_begin) with probability
 * mapped_set.fraction, whatever the sizes of the two pools. */
std::size_t
drawShape (const TrainConfig& c, const RunData& d, std::mt19937_64& rng)
{
  if (d.mapped_begin < d.train.size () && d.mapped_begin > 0)
    return std::uniform_real_distribution<double> (0.0, 1.0) (rng) < c.mapped_set.fraction
               ? d.mapped_begin + rng () % (d.train.size () - d.mapped_begin)
               : rng () % d.mapped_begin;
  return rng () % d.train.size ();
}

/** Up to sample_vertices anchored vertices of \a shape, and their template vertices. */
void
sampleAnchored (const TrainConfig& c, const AnchoredShape& shape, std::mt19937_64& rng, std::vector<int>& anchored,
                std::vector<int>& template_vertices)
{
  anchored.clear ();
  for (std::size_t v = 0; v < shape.anchor.size (); ++v)
    if (shape.anchor[v] >= 0)
      anchored.push_back (static_cast<int> (v));
  std::shuffle (anchored.begin (), anchored.end (), rng);
  anchored.resize (std::min<std::size_t> (anchored.size (), static_cast<std::size_t> (c.sample_vertices)));
  template_vertices.clear ();
  for (int v : anchored)
    template_vertices.push_back (shape.anchor[static_cast<std::size_t> (v)]);
}

/** One draw picks which left-right cue this step drops, if any, so a step keeps at least one:
 * the handedness channels (held at their mean) or the centre directions (zeroed). */
void
dropCues (const TrainConfig& c, const SGSoftNetwork& net, const torch::Tensor& handedness_columns,
          std::mt19937_64& rng, InputTensors& in)
{
  const double cue_draw = c.handedness_dropout > 0.0 || c.direction_dropout > 0.0
                              ? std::uniform_real_distribution<double> (0.0, 1.0) (rng)
                              : 1.0;
  if (cue_draw < c.handedness_dropout)
  {
    in.features = in.features.clone ();
    in.features.index_copy_ (1, handedness_columns,
                             net->input_mean.index_select (0, handedness_columns)
                                 .expand ({in.features.size (0), handedness_columns.size (0)}));
  }
  else if (cue_draw < c.handedness_dropout + c.direction_dropout)
  {
    in.centre_directions = torch::zeros_like (in.centre_directions);
    in.direction_means = torch::zeros_like (in.direction_means);
    in.seen_means = torch::zeros_like (in.seen_means);
  }
}

/** The loss terms averaged over the steps since the last progress line. */
struct LossWindow
{
  double total = 0, soft = 0, part = 0, sym = 0;
  int steps = 0;

  void
  add (const LossTerms& l)
  {
    total += l.total.item<double> ();
    soft += l.soft.item<double> ();
    part += l.part.item<double> ();
    sym += l.sym.item<double> ();
    ++steps;
  }

  void
  print (const TrainConfig& c, int step, double per_step) const
  {
    std::cerr << "\rstep " << step << "/" << c.steps << std::fixed << std::setprecision (3) << "  loss " << total / steps
              << "  soft " << soft / steps << "  part " << part / steps << "  sym " << sym / steps << "  lr "
              << std::scientific << std::setprecision (2) << learningRate (c, step) << std::fixed << "  "
              << std::setprecision (2) << per_step << " s/step  ETA " << formatDuration (per_step * (c.steps - step))
              << std::defaultfloat << "   " << std::flush;
  }
};

/** One optimisation step on a shape drawn for \a step (each step draws from its own seeded
 * generator, so a resumed run repeats the same steps). */
LossTerms
trainingStep (const TrainConfig& c, const RunData& data, const std::vector<InputTensors>& train_t,
              const InputTensors& tmpl_t, const TemplateTensors& tt, const torch::Tensor& handedness_columns, int step,
              SGSoftNetwork& net, torch::optim::AdamW& optimizer)
{
  std::mt19937_64 rng (c.seed * 1000003ull + static_cast<std::uint64_t> (step));
  const std::size_t s = drawShape (c, data, rng);
  std::vector<int> anchored, h;
  sampleAnchored (c, data.train[s], rng, anchored, h);
  for (auto& g : optimizer.param_groups ())
    static_cast<torch::optim::AdamWOptions&> (g.options ()).lr (learningRate (c, step));
  optimizer.zero_grad ();
  InputTensors shape_in = train_t[s];
  dropCues (c, net, handedness_columns, rng, shape_in);
  const auto out_s = net->forward (shape_in);
  const auto out_t = net->forward (tmpl_t);
  const auto l = losses (c, out_s, out_t, tt, anchored, h, blendWeight (c, step));
  l.total.backward ();
  optimizer.step ();
  return l;
}

double
validateAndReport (SGSoftNetwork& net, const std::vector<InputTensors>& val_t, const RunData& data,
                   const InputTensors& tmpl_t)
{
  const double error = validate (net, val_t, data.val, tmpl_t, data.tmpl);
  std::cerr << "\n  validation (" << data.val.size () << " held-back training shapes onto " << data.tmpl.name
            << "): mean geodesic error x100 = " << std::fixed << std::setprecision (2) << 100.0 * error
            << std::defaultfloat << "\n";
  return error;
}

std::string
runMetadata (const TrainConfig& c, const TrainingTemplate& tmpl, int step, const TrainResult& result)
{
  nlohmann::json meta{{"template", tmpl.name},
                      {"dataset", c.data.dataset},
                      {"training_shapes", c.data.shapes.size ()},
                      {"validation_shapes", c.validation_shapes},
                      {"steps", step},
                      {"seed", c.seed},
                      {"validation_error_x100", result.validation_error >= 0 ? 100.0 * result.validation_error : -1.0},
                      {"seconds_this_run", result.seconds}};
  if (!c.init_model.empty ())
    meta["init_model"] = c.init_model; // steps counts this run only: the model continues that one
  return meta.dump ();
}

} // namespace

TrainResult
trainModel (const TrainConfig& c, bool restart)
{
  const auto start = Clock::now ();
  configureThreads (c.threads);
  // Keep freed tensor memory in the process: otherwise every large temporary is a fresh mmap
  // whose page faults cost more than the arithmetic (measured: a third of each step).
  mallopt (M_MMAP_THRESHOLD, 1 << 30);
  mallopt (M_TRIM_THRESHOLD, 1 << 30);
  fs::create_directories (c.checkpoint_dir);
  if (fs::path (c.output).has_parent_path ())
    fs::create_directories (fs::path (c.output).parent_path ());

  RunData data = loadAllRunData (c);
  std::vector<InputTensors> train_t, val_t;
  for (auto& s : data.train)
  {
    train_t.push_back (toTensors (s.inputs));
    s.inputs = ShapeInputs (); // the tensors hold them from here on: half the memory of a large set
  }
  for (const auto& s : data.val)
    val_t.push_back (toTensors (s.inputs));
  const InputTensors tmpl_t = toTensors (data.tmpl.inputs);
  const TemplateTensors tt = templateTensors (data.tmpl);

  // The network starts from LibTorch's own draw for the seed, as it always has; the model
  // (what is saved and what inference runs) takes its tensors at every save.
  torch::manual_seed (c.seed);
  SGSoftNetwork net (c.model);
  SGSoftModel model (c.model);
  if (!c.init_model.empty ())
  {
    startFrom (c.init_model, model);
    net = toTorchNetwork (model);
  }
  else
    standardiseInputs (net, train_t);
  torch::optim::AdamW optimizer (net->parameters (), torch::optim::AdamWOptions (c.lr).weight_decay (c.weight_decay));
  const fs::path checkpoint = fs::path (c.checkpoint_dir) / "checkpoint.pt";
  int step = !restart && fs::exists (checkpoint) ? resumeFrom (checkpoint, net, optimizer) : 0;

  // The input columns handedness_dropout holds at their mean: every left-right channel but the
  // centre directions.
  const auto handedness_columns = [&] {
    const auto columns = handednessColumns (c.model.inputs);
    return torch::tensor (std::vector<int64_t> (columns.begin (), columns.end ()), torch::kLong);
  }();

  TrainResult result;
  LossWindow window;
  bool first_window = true;
  const int first_step = step;
  const auto loop_start = Clock::now ();
  net->train ();
  const int last_step = c.stop_after > 0 ? std::min (c.steps, step + c.stop_after) : c.steps;
  while (step < last_step)
  {
    const LossTerms l = trainingStep (c, data, train_t, tmpl_t, tt, handedness_columns, step, net, optimizer);
    ++step;

    window.add (l);
    if (step % c.log_every == 0 || step == last_step)
    {
      if (first_window)
        result.first_loss = window.total / window.steps;
      first_window = false;
      result.last_loss = window.total / window.steps;
      window.print (c, step, std::chrono::duration<double> (Clock::now () - loop_start).count () / (step - first_step));
      window = LossWindow ();
    }
    if (step % c.checkpoint_every == 0 || step == last_step)
      saveCheckpoint (checkpoint, step, net, optimizer, model);
    if (c.snapshot_every > 0 && step % c.snapshot_every == 0)
      saveSnapshot (c, step, net, model);
    if (!data.val.empty () && (step % c.validate_every == 0 || step == last_step))
      result.validation_error = validateAndReport (net, val_t, data, tmpl_t);
  }
  std::cerr << "\n";
  result.steps = step;
  result.seconds = std::chrono::duration<double> (Clock::now () - start).count ();
  model.metadata = runMetadata (c, data.tmpl, step, result);
  copyTorchNetwork (net, model);
  model.save (c.output);
  result.model_path = c.output;
  return result;
}

double
validateModel (const TrainConfig& c, SGSoftModel& model, std::vector<std::pair<std::string, double>>* per_shape)
{
  if (modelConfigToJson (model.config ()) != modelConfigToJson (c.model))
    throw ModelError ("validateModel: the model's configuration is not the run's");
  TrainingTemplate tmpl;
  std::vector<AnchoredShape> train, val;
  loadRunData (c, tmpl, train, val, false);
  train.clear ();
  if (val.empty ())
    throw std::runtime_error ("validateModel: the configuration names no validation shapes");
  std::vector<InputTensors> val_t;
  for (const auto& s : val)
    val_t.push_back (toTensors (s.inputs));
  configureThreads (c.threads);
  SGSoftNetwork net = toTorchNetwork (model);
  return validate (net, val_t, val, toTensors (tmpl.inputs), tmpl, per_shape);
}

} // namespace sgsoft
} // namespace pcl
