#include <pcl_sgsoft/model/model_config.h>

#include "../json_fits.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace pcl {
namespace sgsoft {

std::string
modelConfigToJson (const ModelConfig& c)
{
  const auto& in = c.inputs;
  nlohmann::json j{
      {"inputs",
       {{"centres", in.centres},
        {"group_size", in.group_size},
        {"ungroup_k", in.ungroup_k},
        {"ungroup_power", in.ungroup_power},
        {"ungroup_eps", in.ungroup_eps},
        {"eigenpairs", in.spectral.eigenpairs},
        {"hks_scales", in.spectral.hks_scales},
        {"wks_energies", in.spectral.wks_energies},
        {"hks_t_min", in.spectral.hks_t_min},
        {"hks_t_max", in.spectral.hks_t_max},
        {"wks_log_lambda_min", in.spectral.wks_log_lambda_min},
        {"wks_log_lambda_max", in.spectral.wks_log_lambda_max},
        {"local_radii", in.local.radii},
        {"local_area_weighted", in.local.area_weighted},
        {"local_odd_moments", in.local.odd_moments},
        {"orientation_pairs", in.orientation.pairs},
        {"centre_directions", in.centre_directions},
        {"seen_directions", in.seen_directions}}},
      {"vertex_width", c.vertex_width},
      {"token_width", c.token_width},
      {"layers", c.layers},
      {"heads", c.heads},
      {"ffn_width", c.ffn_width},
      {"descriptor_dim", c.descriptor_dim},
      {"parts", c.parts},
      {"distance_quantiles", c.distance_quantiles},
      {"use_grouping", c.use_grouping},
      {"use_geodesic_encoding", c.use_geodesic_encoding}};
  return j.dump (2);
}

ModelConfig
modelConfigFromJson (const std::string& text)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse (text);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (std::string ("model configuration is not valid JSON: ") + e.what ());
  }
  ModelConfig c;
  auto get = [] (const nlohmann::json& o, const char* key, auto& field) {
    if (o.contains (key))
      field = fittingValue<std::decay_t<decltype (field)>> (o.at (key), key);
  };
  try
  {
    if (j.contains ("inputs"))
    {
      const auto& in = j["inputs"];
      get (in, "centres", c.inputs.centres);
      get (in, "group_size", c.inputs.group_size);
      get (in, "ungroup_k", c.inputs.ungroup_k);
      get (in, "ungroup_power", c.inputs.ungroup_power);
      get (in, "ungroup_eps", c.inputs.ungroup_eps);
      get (in, "eigenpairs", c.inputs.spectral.eigenpairs);
      get (in, "hks_scales", c.inputs.spectral.hks_scales);
      get (in, "wks_energies", c.inputs.spectral.wks_energies);
      get (in, "hks_t_min", c.inputs.spectral.hks_t_min);
      get (in, "hks_t_max", c.inputs.spectral.hks_t_max);
      get (in, "wks_log_lambda_min", c.inputs.spectral.wks_log_lambda_min);
      get (in, "wks_log_lambda_max", c.inputs.spectral.wks_log_lambda_max);
      get (in, "local_radii", c.inputs.local.radii);
      get (in, "local_area_weighted", c.inputs.local.area_weighted);
      get (in, "local_odd_moments", c.inputs.local.odd_moments);
      get (in, "centre_directions", c.inputs.centre_directions);
      get (in, "seen_directions", c.inputs.seen_directions);
      if (c.inputs.seen_directions && !c.inputs.centre_directions)
        throw std::runtime_error ("inputs.seen_directions needs inputs.centre_directions");
      // A list of [f, g] spectral-channel pairs, or "default" (defaultOrientationPairs); absent:
      // none, as in models saved before these channels existed.
      if (in.contains ("orientation_pairs") && in["orientation_pairs"].is_string ())
      {
        if (in["orientation_pairs"].get<std::string> () != "default")
          throw std::runtime_error ("orientation_pairs must be a list of [f, g] pairs or \"default\"");
        c.inputs.orientation = defaultOrientationPairs (c.inputs.spectral.hks_scales, c.inputs.spectral.wks_energies);
      }
      else
        get (in, "orientation_pairs", c.inputs.orientation.pairs);
    }
    get (j, "vertex_width", c.vertex_width);
    get (j, "token_width", c.token_width);
    get (j, "layers", c.layers);
    get (j, "heads", c.heads);
    get (j, "ffn_width", c.ffn_width);
    get (j, "descriptor_dim", c.descriptor_dim);
    get (j, "parts", c.parts);
    get (j, "distance_quantiles", c.distance_quantiles);
    get (j, "use_grouping", c.use_grouping);
    get (j, "use_geodesic_encoding", c.use_geodesic_encoding);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (std::string ("model configuration has a field of the wrong type: ") + e.what ());
  }
  const int spectral = c.inputs.spectral.hks_scales + c.inputs.spectral.wks_energies;
  for (const auto& [f, g] : c.inputs.orientation.pairs)
    if (f < 0 || g < 0 || f >= spectral || g >= spectral)
      throw std::runtime_error ("model configuration: orientation pair [" + std::to_string (f) + ", " + std::to_string (g) +
                                "] names a channel outside the " + std::to_string (spectral) + " spectral ones");
  if (!c.inputs.local.odd_moments && c.inputs.orientation.pairs.empty ())
    throw std::runtime_error ("model configuration: local_odd_moments false with no orientation_pairs leaves the "
                              "inputs blind to left and right");
  if (c.token_width % c.heads != 0 || c.layers < 1 || c.descriptor_dim < 1 || c.parts < 1 || c.inputs.centres < 1)
    throw std::runtime_error ("model configuration out of range (token_width must divide by heads; sizes >= 1)");
  return c;
}

} // namespace sgsoft
} // namespace pcl
