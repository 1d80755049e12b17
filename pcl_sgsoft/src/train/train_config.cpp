#include <pcl_sgsoft/train/train_config.h>
#include <pcl_sgsoft/synth/body_sampler.h>

#include "../json_fits.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>
#include <sstream>

namespace pcl {
namespace sgsoft {

std::vector<std::string>
expandShapeNames (const std::vector<std::string>& names)
{
  static const std::regex range ("(.*?)(\\d+)\\.\\.(.*?)(\\d+)");
  std::vector<std::string> out;
  for (const auto& n : names)
  {
    std::smatch m;
    if (!std::regex_match (n, m, range) || m[1] != m[3])
    {
      out.push_back (n);
      continue;
    }
    const int from = std::stoi (m[2]), to = std::stoi (m[4]);
    const std::size_t width = m[2].length ();
    for (int i = from; i <= to; ++i)
    {
      std::string digits = std::to_string (i);
      if (digits.size () < width)
        digits.insert (0, width - digits.size (), '0');
      out.push_back (m[1].str () + digits);
    }
  }
  return out;
}

namespace {

nlohmann::json
readJson (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open training configuration");
  try
  {
    return nlohmann::json::parse (in);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": not valid JSON (" + e.what () + ")");
  }
}

/** Reads optional keys into fields and remembers the last key read, for error messages. */
struct Reader
{
  std::string field_name;

  template <typename T> void
  get (const nlohmann::json& o, const char* key, T& value)
  {
    field_name = key;
    if (o.contains (key))
      value = fittingValue<T> (o.at (key), key);
  }

  /** [min, max] with 0 < min <= max <= upper, when the key is there. */
  void
  range (const nlohmann::json& o, const char* key, double& low, double& high, double upper)
  {
    if (!o.contains (key))
      return;
    std::vector<double> r;
    get (o, key, r);
    if (r.size () != 2 || !(r[0] > 0) || r[1] < r[0] || r[1] > upper)
      throw std::runtime_error (std::string (key) + " must be [min, max] with 0 < min <= max <= " + std::to_string (upper));
    low = r[0];
    high = r[1];
  }
};

void
readRunSettings (Reader& r, const nlohmann::json& j, TrainConfig& c)
{
  r.get (j, "seed", c.seed);
  r.get (j, "threads", c.threads);
  r.get (j, "output", c.output);
  r.get (j, "checkpoint_dir", c.checkpoint_dir);
  r.get (j, "cache_dir", c.data.cache_dir);
  r.get (j, "steps", c.steps);
  r.get (j, "validate_every", c.validate_every);
  r.get (j, "checkpoint_every", c.checkpoint_every);
  r.get (j, "snapshot_every", c.snapshot_every);
  r.get (j, "init_model", c.init_model);
  r.get (j, "log_every", c.log_every);
}

void
readOptimisation (Reader& r, const nlohmann::json& j, TrainConfig& c)
{
  r.get (j, "lr", c.lr);
  r.get (j, "weight_decay", c.weight_decay);
  r.get (j, "final_lr_fraction", c.final_lr_fraction);
  r.get (j, "warmup_steps", c.warmup_steps);
  r.get (j, "part_only_steps", c.part_only_steps);
  r.get (j, "blend_steps", c.blend_steps);
  r.get (j, "sample_vertices", c.sample_vertices);
  r.get (j, "temperature", c.temperature);
  r.get (j, "label_smoothing", c.label_smoothing);
  r.get (j, "symmetry_loss", c.symmetry_loss);
  r.get (j, "handedness_dropout", c.handedness_dropout);
  r.get (j, "direction_dropout", c.direction_dropout);
  std::string schedule = "cosine";
  r.get (j, "lr_schedule", schedule);
  if (schedule != "cosine" && schedule != "constant")
    throw std::runtime_error ("lr_schedule must be cosine or constant");
  c.constant_lr = schedule == "constant";
  if (j.contains ("weights"))
  {
    r.get (j["weights"], "soft", c.weight_soft);
    r.get (j["weights"], "part", c.weight_part);
    r.get (j["weights"], "sym", c.weight_sym);
  }
  std::string loss = "soft";
  r.get (j, "loss", loss);
  if (loss == "soft")
    c.loss = CorrespondenceLoss::Soft;
  else if (loss == "hard")
    c.loss = CorrespondenceLoss::Hard;
  else if (loss == "mse")
    c.loss = CorrespondenceLoss::Mse;
  else
    throw std::runtime_error ("loss must be soft, hard or mse");
}

/** The same keys describe the zero-shot set (in data) and a mapped set (in data.makehuman_onto_template). */
void
readSyntheticSet (Reader& r, const nlohmann::json& o, SyntheticSetOptions& set)
{
  r.get (o, "makehuman", set.makehuman_dir);
  r.get (o, "set_dir", set.directory);
  r.get (o, "bodies", set.bodies);
  r.get (o, "variants", set.variants);
  r.get (o, "validation_bodies", set.validation_bodies);
  r.get (o, "template_vertices", set.template_vertices);
  r.get (o, "set_seed", set.seed);
  r.get (o, "body_variety", set.body_variety);
  r.get (o, "scan_variants", set.scan_variants);
  r.get (o, "scan_all_round", set.scans.all_round);
  if (set.scan_variants < 0 || !(set.scans.all_round >= 0.0 && set.scans.all_round <= 1.0))
    throw std::runtime_error ("scan_variants must be 0 or more and scan_all_round a probability in [0, 1]");
  bodyVarietyFromName (set.body_variety); // refuses an unknown name while the configuration is read
}

void
readMappedSet (Reader& r, const nlohmann::json& m, MappedSetOptions& ms)
{
  readSyntheticSet (r, m, ms.set);
  r.get (m, "cache_dir", ms.cache_dir);
  r.get (m, "template_map", ms.template_map);
  r.get (m, "fraction", ms.fraction);
  r.get (m, "inverse_map", ms.inverse_map);
  r.get (m, "cycle_radius", ms.cycle_radius);
  r.field_name = "makehuman_onto_template";
  if (ms.set.makehuman_dir.empty () || ms.set.directory.empty () || ms.template_map.empty () || ms.cache_dir.empty () ||
      ms.set.bodies < 1 || ms.set.variants < 1 || !(ms.fraction > 0 && ms.fraction < 1))
    throw std::runtime_error ("needs makehuman, set_dir, cache_dir, template_map, bodies >= 1, variants >= 1 and 0 < fraction < 1");
}

void
readData (Reader& r, const nlohmann::json& d, TrainConfig& c)
{
  std::string source = "registered";
  r.get (d, "source", source);
  if (source != "registered" && source != "makehuman")
    throw std::runtime_error ("data.source must be \"registered\" or \"makehuman\"");
  c.synthetic = source == "makehuman";
  readSyntheticSet (r, d, c.synthetic_set);
  r.get (d, "dataset", c.data.dataset);
  r.get (d, "template", c.data.template_shape);
  r.get (d, "parts", c.data.parts);
  r.get (d, "midline_radius", c.data.midline_radius);
  r.get (d, "remeshed_variants", c.data.remeshed_variants);
  r.get (d, "scan_variants", c.data.scan_variants);
  r.get (d, "scan_all_round", c.data.scans.all_round);
  r.range (d, "remesh_edge", c.data.remesh_edge_min, c.data.remesh_edge_max, 1.0);
  r.range (d, "decimate_keep", c.data.decimate_keep_min, c.data.decimate_keep_max, 1.0);
  if (d.contains ("makehuman_onto_template"))
    readMappedSet (r, d["makehuman_onto_template"], c.mapped_set);
  std::vector<std::string> train, validation;
  r.get (d, "train", train);
  r.get (d, "validation", validation);
  c.data.shapes = expandShapeNames (train);
  c.validation_shapes = expandShapeNames (validation);
}

void
readField (Reader& r, const nlohmann::json& f, CorrespondenceFieldOptions& field)
{
  r.get (f, "k_base", field.k_base);
  r.get (f, "k_min", field.k_min);
  r.get (f, "k_max", field.k_max);
  r.get (f, "alpha", field.alpha);
  r.get (f, "sigma", field.sigma);
  r.get (f, "adaptive_k", field.adaptive_k);
  r.get (f, "saliency", field.saliency);
  r.get (f, "same_part_mask", field.same_part_mask);
}

/** What the keys cannot say one at a time: required keys, probabilities, conflicts. */
void
checkConfig (const std::string& path, const TrainConfig& c)
{
  if (c.synthetic && !c.mapped_set.template_map.empty ())
    throw std::runtime_error (path + ": data.makehuman_onto_template is for registered-set runs (data.source \"registered\")");
  if (c.synthetic)
  {
    if (c.synthetic_set.makehuman_dir.empty () || c.synthetic_set.directory.empty () || c.synthetic_set.bodies < 1 ||
        c.synthetic_set.variants < 1)
      throw std::runtime_error (path + ": data.makehuman, data.set_dir, data.bodies >= 1 and data.variants >= 1 are required");
  }
  else if (c.data.dataset.empty () || c.data.template_shape.empty () || c.data.shapes.empty ())
    throw std::runtime_error (path + ": data.dataset, data.template and data.train are required");
  if (c.output.empty () || c.checkpoint_dir.empty ())
    throw std::runtime_error (path + ": output and checkpoint_dir are required");
  if (!(c.handedness_dropout >= 0.0 && c.handedness_dropout <= 1.0))
    throw std::runtime_error (path + ": handedness_dropout must be a probability in [0, 1]");
  if (c.handedness_dropout > 0.0 && !c.model.inputs.centre_directions)
    throw std::runtime_error (path + ": handedness_dropout needs the centre directions (inputs.centre_directions true), "
                                     "or a step would leave the shape no left-right cue at all");
  if (!(c.direction_dropout >= 0.0 && c.direction_dropout <= 1.0 - c.handedness_dropout))
    throw std::runtime_error (path + ": direction_dropout must be a probability, at most 1 - handedness_dropout "
                                     "(a step drops one cue or none)");
  if (c.direction_dropout > 0.0 && !c.model.inputs.centre_directions)
    throw std::runtime_error (path + ": direction_dropout needs the centre directions (inputs.centre_directions true)");
  if (c.snapshot_every < 0)
    throw std::runtime_error (path + ": snapshot_every must be 0 (off) or a number of steps");
  if (!c.init_model.empty () && c.init_model == c.output)
    throw std::runtime_error (path + ": init_model and output name the same file (it would be overwritten)");
  for (const auto& v : c.validation_shapes)
    for (const auto& t : c.data.shapes)
      if (v == t)
        throw std::runtime_error (path + ": " + v + " is both a training and a validation shape");
}

} // namespace

namespace {

/** One configuration (no stages) from its JSON; \a path names it in messages. */
TrainConfig
trainConfigFromJson (const nlohmann::json& j, const std::string& path)
{
  TrainConfig c;
  Reader r;
  try
  {
    readRunSettings (r, j, c);
    readOptimisation (r, j, c);
    if (j.contains ("data"))
      readData (r, j["data"], c);
    if (j.contains ("field"))
      readField (r, j["field"], c.data.field);
    if (j.contains ("model"))
      c.model = modelConfigFromJson (j["model"].dump ());
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": field '" + r.field_name + "': " + e.what ());
  }
  c.model.parts = c.data.parts;
  checkConfig (path, c);
  return c;
}

} // namespace

TrainConfig
loadTrainConfig (const std::string& path)
{
  const nlohmann::json j = readJson (path);
  if (j.contains ("stages"))
    throw std::runtime_error (path + ": a configuration with stages is read with loadTrainStages()");
  return trainConfigFromJson (j, path);
}

std::vector<TrainStage>
loadTrainStages (const std::string& path)
{
  const nlohmann::json j = readJson (path);
  if (!j.contains ("stages"))
    return {TrainStage{"", trainConfigFromJson (j, path)}};
  const nlohmann::json& list = j["stages"];
  if (!list.is_array () || list.empty ())
    throw std::runtime_error (path + ": 'stages' must be a non-empty list of objects");
  nlohmann::json base = j;
  base.erase ("stages");
  std::vector<TrainStage> stages;
  for (std::size_t k = 0; k < list.size (); ++k)
  {
    const std::string where = path + ": stage " + std::to_string (k + 1);
    if (!list[k].is_object ())
      throw std::runtime_error (where + " is not an object");
    nlohmann::json patch = list[k];
    TrainStage stage;
    stage.name = patch.value ("name", "stage " + std::to_string (k + 1));
    patch.erase ("name");
    for (const char* key : {"output", "checkpoint_dir"})
      if (patch.contains (key))
        throw std::runtime_error (where + ": '" + key + "' belongs to the whole configuration, not to a stage");
    nlohmann::json merged = base;
    merged.merge_patch (patch);
    stage.config = trainConfigFromJson (merged, where);
    stage.init_model_given = patch.contains ("init_model");
    stages.push_back (std::move (stage));
  }
  return stages;
}

void
chainStages (std::vector<TrainStage>& stages)
{
  if (stages.size () < 2)
    return;
  const std::string base_dir = stages.back ().config.checkpoint_dir, final_output = stages.back ().config.output;
  for (std::size_t k = 0; k < stages.size (); ++k)
  {
    TrainConfig& c = stages[k].config;
    const std::string stem = base_dir + "/stage" + std::to_string (k + 1);
    c.checkpoint_dir = stem;
    c.output = k + 1 == stages.size () ? final_output : stem + ".sgsoft";
    if (k > 0 && !stages[k].init_model_given)
      c.init_model = stages[k - 1].config.output;
  }
}

} // namespace sgsoft
} // namespace pcl
