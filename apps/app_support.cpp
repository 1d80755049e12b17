#include "app_support.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <unistd.h>

namespace sgsoft_apps {

using namespace pcl::sgsoft;

SGSoftModel::ConstPtr
loadModelOrDefault (const std::string& path)
{
  return SGSoftModel::load (modelPathOrDefault (path));
}

std::string
modelPathOrDefault (const std::string& path)
{
  return path.empty () ? defaultModelPath () : path;
}

namespace {
double
since (std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - t).count ();
}
} // namespace

namespace {

/** A loaded shape's network inputs kept, so that its mirror image costs one more forward pass only. */
struct Described
{
  ShapeInputs inputs;
  DescribedShape shape;
};

Described
describeShape (const Surface& surface, const SGSoftModel& model)
{
  Described d;
  try
  {
    d.inputs = computeShapeInputs (surface, model.config ().inputs);
    d.shape.surface = &surface;
    d.shape.descriptors = model.describe (d.inputs);
  }
  catch (const std::exception& e)
  {
    // Errors from deep inside (solvers, the network) name the file they were describing.
    const std::string what = e.what ();
    if (what.find (surface.origin) != std::string::npos)
      throw;
    throw std::runtime_error (surface.origin + ": cannot be described (" + what + ")");
  }
  d.shape.basis = std::move (d.inputs.eigenpairs);
  return d;
}

MirroredDescriptors
mirroredDescriptors (const Described& d, const SGSoftModel& model)
{
  return [&d, &model] {
    ShapeInputs mirrored = d.inputs;
    mirrorShapeInputs (model.config ().inputs, mirrored);
    return model.describe (mirrored);
  };
}

} // namespace

MatchedShapes
matchFiles (const std::string& source_path, const std::string& target_path, const SGSoftModel& model,
            const DenseMapOptions& options, Directions directions, const ValidationOptions& load_options)
{
  MatchedShapes m;
  auto t = std::chrono::steady_clock::now ();
  ValidationReport source_report, target_report;
  m.source = loadSurface (source_path, load_options, &source_report);
  m.target = loadSurface (target_path, load_options, &target_report);
  m.source_file_vertices = source_report.input_vertices;
  for (const auto& note : source_report.notes)
    m.notes.push_back (source_path + ": " + note);
  for (const auto& note : target_report.notes)
    m.notes.push_back (target_path + ": " + note);
  m.seconds_load = since (t);
  t = std::chrono::steady_clock::now ();
  const Described source = describeShape (m.source, model), target = describeShape (m.target, model);
  m.seconds_describe = since (t);
  // One direction's map, its times added to the split.
  auto mapOf = [&] (const Described& from, const Described& to) {
    DenseMap map = denseMap (from.shape, to.shape, options, mirroredDescriptors (from, model));
    m.seconds_match += map.seconds_search;
    m.seconds_refine += map.seconds_refine;
    m.seconds_decision += map.seconds_decision;
    return map;
  };
  if (directions != Directions::Backward)
  {
    const DenseMap forward = mapOf (source, target);
    m.source_to_target = forward.source_to_target;
    m.choice = forward.choice;
    m.tried_alternative = forward.tried_alternative;
    m.orientation = forward.orientation;
    m.similarity.resize (m.source_to_target.size ());
    for (std::size_t i = 0; i < m.source_to_target.size (); ++i)
      m.similarity[i] = source.shape.descriptors.row (static_cast<Eigen::Index> (i))
                            .dot (target.shape.descriptors.row (m.source_to_target[i]));
  }
  if (directions != Directions::Forward)
    m.target_to_source = mapOf (target, source).source_to_target;
  return m;
}

std::vector<double>
groundTruthErrors (const MatchedShapes& m, const std::string& source_vts, const std::string& target_vts)
{
  // Ground truth indexes the file's vertices; the loaded surfaces keep them all unless a
  // repair rule removed some, so translate through original_index.
  auto toLoaded = [] (const Surface& s, std::vector<int> gt, const std::string& path) {
    std::vector<int> loaded_of_file;
    for (std::size_t i = 0; i < s.original_index.size (); ++i)
    {
      const int f = s.original_index[i];
      if (f >= static_cast<int> (loaded_of_file.size ()))
        loaded_of_file.resize (static_cast<std::size_t> (f) + 1, -1);
      loaded_of_file[static_cast<std::size_t> (f)] = static_cast<int> (i);
    }
    for (int& v : gt)
    {
      if (v < 0 || v >= static_cast<int> (loaded_of_file.size ()) || loaded_of_file[static_cast<std::size_t> (v)] < 0)
        throw std::runtime_error (path + ": names vertex " + std::to_string (v + 1) + ", which the shape does not have");
      v = loaded_of_file[static_cast<std::size_t> (v)];
    }
    return gt;
  };
  const auto sg = toLoaded (m.source, readVts (source_vts), source_vts);
  const auto tg = toLoaded (m.target, readVts (target_vts), target_vts);
  return geodesicErrorsOnSurface (m.target, m.source_to_target, sg, tg);
}

bool
ensureDisplay (int argc, char** argv)
{
  const char* display = std::getenv ("DISPLAY");
  if (display && *display)
    return true;
  if (std::getenv ("SGSOFT_NO_XVFB_REEXEC")) // already tried once
    return false;
  setenv ("SGSOFT_NO_XVFB_REEXEC", "1", 1);
  std::vector<char*> args;
  static char xvfb[] = "xvfb-run", auto_flag[] = "-a";
  args.push_back (xvfb);
  args.push_back (auto_flag);
  // This very executable, whatever argv[0] says (it may have come through PATH).
  static char self[4096];
  const ssize_t n = readlink ("/proc/self/exe", self, sizeof self - 1);
  self[n > 0 ? n : 0] = '\0';
  args.push_back (n > 0 ? self : argv[0]);
  for (int i = 1; i < argc; ++i)
    args.push_back (argv[i]);
  args.push_back (nullptr);
  execvp ("xvfb-run", args.data ());
  return false; // exec failed: xvfb-run is not installed
}

} // namespace sgsoft_apps
