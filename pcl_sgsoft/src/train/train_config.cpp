#include <pcl_sgsoft/train/train_config.h>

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

TrainConfig
loadTrainConfig (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open training configuration");
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse (in);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": not valid JSON (" + e.what () + ")");
  }
  TrainConfig c;
  std::string field_name;
  auto get = [&] (const nlohmann::json& o, const char* key, auto& value) {
    field_name = key;
    if (o.contains (key))
      value = o.at (key).get<std::decay_t<decltype (value)>> ();
  };
  try
  {
    get (j, "seed", c.seed);
    get (j, "threads", c.threads);
    get (j, "output", c.output);
    get (j, "checkpoint_dir", c.checkpoint_dir);
    get (j, "cache_dir", c.data.cache_dir);
    get (j, "steps", c.steps);
    get (j, "lr", c.lr);
    get (j, "weight_decay", c.weight_decay);
    get (j, "final_lr_fraction", c.final_lr_fraction);
    get (j, "warmup_steps", c.warmup_steps);
    get (j, "part_only_steps", c.part_only_steps);
    get (j, "blend_steps", c.blend_steps);
    get (j, "sample_vertices", c.sample_vertices);
    get (j, "temperature", c.temperature);
    get (j, "label_smoothing", c.label_smoothing);
    get (j, "symmetry_loss", c.symmetry_loss);
    get (j, "validate_every", c.validate_every);
    get (j, "checkpoint_every", c.checkpoint_every);
    get (j, "snapshot_every", c.snapshot_every);
    get (j, "handedness_dropout", c.handedness_dropout);
    get (j, "direction_dropout", c.direction_dropout);
    get (j, "init_model", c.init_model);
    std::string schedule = "cosine";
    get (j, "lr_schedule", schedule);
    if (schedule != "cosine" && schedule != "constant")
      throw std::runtime_error ("lr_schedule must be cosine or constant");
    c.constant_lr = schedule == "constant";
    get (j, "log_every", c.log_every);
    if (j.contains ("weights"))
    {
      get (j["weights"], "soft", c.weight_soft);
      get (j["weights"], "part", c.weight_part);
      get (j["weights"], "sym", c.weight_sym);
    }
    std::string loss = "soft";
    get (j, "loss", loss);
    if (loss == "soft")
      c.loss = CorrespondenceLoss::Soft;
    else if (loss == "hard")
      c.loss = CorrespondenceLoss::Hard;
    else if (loss == "mse")
      c.loss = CorrespondenceLoss::Mse;
    else
      throw std::runtime_error ("loss must be soft, hard or mse");
    if (j.contains ("data"))
    {
      const auto& d = j["data"];
      std::string source = "registered";
      get (d, "source", source);
      if (source != "registered" && source != "makehuman")
        throw std::runtime_error ("data.source must be \"registered\" or \"makehuman\"");
      c.synthetic = source == "makehuman";
      // The same keys describe the zero-shot set (in data) and a mapped set (in data.makehuman_onto_template).
      auto syntheticSet = [&] (const nlohmann::json& o, SyntheticSetOptions& set) {
        get (o, "makehuman", set.makehuman_dir);
        get (o, "set_dir", set.directory);
        get (o, "bodies", set.bodies);
        get (o, "variants", set.variants);
        get (o, "validation_bodies", set.validation_bodies);
        get (o, "template_vertices", set.template_vertices);
        get (o, "set_seed", set.seed);
      };
      syntheticSet (d, c.synthetic_set);
      get (d, "dataset", c.data.dataset);
      get (d, "template", c.data.template_shape);
      get (d, "parts", c.data.parts);
      get (d, "midline_radius", c.data.midline_radius);
      get (d, "remeshed_variants", c.data.remeshed_variants);
      // [min, max] ranges, with an upper limit where one applies.
      auto range = [&] (const char* key, double& low, double& high, double upper) {
        if (!d.contains (key))
          return;
        std::vector<double> r;
        get (d, key, r);
        if (r.size () != 2 || !(r[0] > 0) || r[1] < r[0] || r[1] > upper)
          throw std::runtime_error (std::string (key) + " must be [min, max] with 0 < min <= max <= " + std::to_string (upper));
        low = r[0];
        high = r[1];
      };
      range ("remesh_edge", c.data.remesh_edge_min, c.data.remesh_edge_max, 1.0);
      range ("decimate_keep", c.data.decimate_keep_min, c.data.decimate_keep_max, 1.0);
      if (d.contains ("makehuman_onto_template"))
      {
        const auto& m = d["makehuman_onto_template"];
        auto& ms = c.mapped_set;
        syntheticSet (m, ms.set);
        get (m, "cache_dir", ms.cache_dir);
        get (m, "template_map", ms.template_map);
        get (m, "fraction", ms.fraction);
        get (m, "inverse_map", ms.inverse_map);
        get (m, "cycle_radius", ms.cycle_radius);
        field_name = "makehuman_onto_template";
        if (ms.set.makehuman_dir.empty () || ms.set.directory.empty () || ms.template_map.empty () || ms.cache_dir.empty () ||
            ms.set.bodies < 1 || ms.set.variants < 1 || !(ms.fraction > 0 && ms.fraction < 1))
          throw std::runtime_error ("needs makehuman, set_dir, cache_dir, template_map, bodies >= 1, variants >= 1 and 0 < fraction < 1");
      }
      std::vector<std::string> train, validation;
      get (d, "train", train);
      get (d, "validation", validation);
      c.data.shapes = expandShapeNames (train);
      c.validation_shapes = expandShapeNames (validation);
    }
    if (j.contains ("field"))
    {
      const auto& f = j["field"];
      get (f, "k_base", c.data.field.k_base);
      get (f, "k_min", c.data.field.k_min);
      get (f, "k_max", c.data.field.k_max);
      get (f, "alpha", c.data.field.alpha);
      get (f, "sigma", c.data.field.sigma);
      get (f, "adaptive_k", c.data.field.adaptive_k);
      get (f, "saliency", c.data.field.saliency);
      get (f, "same_part_mask", c.data.field.same_part_mask);
    }
    if (j.contains ("model"))
      c.model = modelConfigFromJson (j["model"].dump ());
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": field '" + field_name + "': " + e.what ());
  }
  c.model.parts = c.data.parts;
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
  return c;
}

} // namespace sgsoft
} // namespace pcl
