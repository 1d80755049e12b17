#include "app_support.h"
#include "described_files.h"
#include "cli.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/registration/lifted_map.h>

#include <chrono>
#include <memory>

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


MatchedShapes
matchFiles (const std::string& source_path, const std::string& target_path, const LazyModel& model,
            const DenseMapOptions& options, Directions directions, const ShapeLoadOptions& load_options,
            bool accept_descriptor_files)
{
  const auto both = describeFiles ({source_path, target_path}, model, load_options, accept_descriptor_files);
  return matchDescribed (both[0], both[1], model, options, directions);
}

MatchedShapes
matchFilesWithTwoModels (const std::string& source_path, const std::string& target_path, const LazyModel& model,
                         const LazyModel& second, const DenseMapOptions& requested, Directions directions,
                         const ShapeLoadOptions& load_options)
{
  if (!requested.refine)
    throw std::runtime_error ("a second model needs refined maps (the anchor check weighs them): leave out --raw");
  const DenseMapOptions options = withAnchorCheck (requested);
  const auto both = describeFiles ({source_path, target_path}, model, load_options, false);
  MatchedShapes first = matchDescribed (both[0], both[1], model, options, directions);
  const DescribedFile source_again = describedByAnotherModel (both[0], model, second, load_options),
                      target_again = describedByAnotherModel (both[1], model, second, load_options);
  MatchedShapes other = matchDescribed (source_again, target_again, second, options, directions);
  const auto distortion = [&] (const MatchedShapes& m) {
    return directions == Directions::Backward ? m.backward_distortion : m.distortion;
  };
  const bool second_kept = distortion (other) < distortion (first);
  MatchedShapes& kept = second_kept ? other : first;
  kept.seconds_load = first.seconds_load + other.seconds_load;
  kept.seconds_describe = first.seconds_describe + other.seconds_describe;
  kept.seconds_match = first.seconds_match + other.seconds_match;
  kept.seconds_refine = first.seconds_refine + other.seconds_refine;
  kept.seconds_decision = first.seconds_decision + other.seconds_decision;
  kept.seconds_consistency = first.seconds_consistency + other.seconds_consistency;
  kept.notes.push_back ("map of " + (second_kept ? second.path () : model.path ()) + " kept: its anchors keep their distances better (distortion " +
                        std::to_string (distortion (kept)) + " against " +
                        std::to_string (distortion (second_kept ? first : other)) + ")");
  return std::move (kept);
}

MatchedShapes
matchFilesAsAsked (const std::string& source_path, const std::string& target_path, const LazyModel& model,
                   const MapFlags& flags, Directions directions, bool accept_descriptor_files)
{
  if (flags.second_model.empty ())
    return matchFiles (source_path, target_path, model, mapOptions (flags), directions, loadOptions (flags),
                       accept_descriptor_files);
  for (const std::string& path : {source_path, target_path})
    if (isDescriptorFile (path))
      throw std::runtime_error (path + ": --second-model needs the shape file, not a descriptor file");
  return matchFilesWithTwoModels (source_path, target_path, model, LazyModel (flags.second_model), mapOptions (flags),
                                  directions, loadOptions (flags));
}

namespace {

/** Both shapes are shape files and at least one went through a working proxy: the maps are made
 * between the proxies, then lifted to every vertex. */
bool
matchThroughProxies (const DescribedFile& a, const DescribedFile& b)
{
  return (a.proxy || b.proxy) && a.surface && b.surface;
}

/** The shape the dense map sees: the proxy when matching through proxies, else the shape. */
const DescribedShape&
matchingLevel (const DescribedFile& d, bool through_proxies)
{
  return through_proxies && d.proxy ? d.proxy_shape : d.shape;
}

/** The proxy of \a d, or \a d as its own proxy (built into \a own when needed). */
const WorkingProxy&
proxyOf (const DescribedFile& d, std::unique_ptr<WorkingProxy>& own)
{
  if (d.proxy)
    return *d.proxy;
  if (!own)
    own = std::make_unique<WorkingProxy> (identityProxy (*d.surface));
  return *own;
}

} // namespace

MatchedShapes
matchDescribed (const DescribedFile& source, const DescribedFile& target, const LazyModel& model,
                const DenseMapOptions& requested, Directions directions)
{
  checkSameModel (source, target, model);
  // Orientation needs the surfaces and the mirror image needs the inputs, which descriptor files
  // do not keep: the decision is left out, with a note.
  DenseMapOptions options = requested;
  const bool decision_skipped = options.left_right && (source.from_descriptor_file || target.from_descriptor_file);
  options.left_right = options.left_right && !decision_skipped;
  const bool through_proxies = matchThroughProxies (source, target);
  for (const DescribedFile* d : {&source, &target})
    if (options.refine && matchingLevel (*d, through_proxies).basis.values.size () == 0)
      throw std::runtime_error (d->path + (d->from_descriptor_file
                                               ? ": has no Laplacian basis (written with --no-basis, or of a shape above "
                                                 "the working resolution): match it with --raw"
                                               : ": has no Laplacian basis: match it with --raw"));
  MatchedShapes m;
  if (source.surface)
    m.source = *source.surface;
  if (target.surface)
    m.target = *target.surface;
  m.source_file_index = source.file_index;
  m.target_file_index = target.file_index;
  m.source_file_vertices = source.file_vertices;
  m.notes = source.notes;
  m.notes.insert (m.notes.end (), target.notes.begin (), target.notes.end ());
  if (decision_skipped)
    m.notes.push_back ("no left-right decision for descriptor files (it needs the shapes themselves)");
  for (const DescribedFile* d : {&source, &target})
  {
    const auto held = matchingLevel (*d, through_proxies).basis.values.size ();
    if (options.refine && held < static_cast<std::size_t> (options.zoomout.final_size))
      m.notes.push_back (d->path + ": holds " + std::to_string (held) + " Laplacian eigenpairs, so refinement stops at " +
                         std::to_string (held) + " of the " + std::to_string (options.zoomout.final_size) +
                         " asked for (sgsoft_describe --basis " + std::to_string (options.zoomout.final_size) + " keeps enough)");
  }
  m.seconds_load = source.seconds_load + target.seconds_load;
  m.seconds_describe = source.seconds_describe + target.seconds_describe;
  m.seconds_proxy = source.seconds_proxy + target.seconds_proxy;
  std::unique_ptr<WorkingProxy> own_source, own_target;
  // One direction's map, its times added to the split.
  auto mapOf = [&] (const DescribedFile& from, const DescribedFile& to, std::unique_ptr<WorkingProxy>& own_from,
                    std::unique_ptr<WorkingProxy>& own_to) {
    DenseMap map = denseMap (matchingLevel (from, through_proxies), matchingLevel (to, through_proxies), options,
                             mirroredDescriptors (from, model));
    m.seconds_match += map.seconds_search;
    m.seconds_refine += map.seconds_refine;
    m.seconds_decision += map.seconds_decision;
    m.seconds_consistency += map.seconds_consistency;
    if (through_proxies)
    {
      const auto t = std::chrono::steady_clock::now ();
      const LiftedShape a{&proxyOf (from, own_from), from.shape.descriptors, from.surface.get ()},
          b{&proxyOf (to, own_to), to.shape.descriptors, to.surface.get ()};
      map.source_to_target = liftedDenseMap (a, b, map.source_to_target, options);
      m.seconds_lift += std::chrono::duration<double> (std::chrono::steady_clock::now () - t).count ();
    }
    return map;
  };
  if (directions != Directions::Backward)
  {
    const DenseMap forward = mapOf (source, target, own_source, own_target);
    m.source_to_target = forward.source_to_target;
    m.choice = forward.choice;
    m.decision_made = options.left_right;
    m.tried_alternative = forward.tried_alternative;
    m.orientation = forward.orientation;
    m.consistency_checked = forward.consistency_checked;
    m.repaired = forward.repaired;
    m.distortion_before = forward.distortion_before;
    m.distortion = forward.distortion;
    m.similarity.resize (m.source_to_target.size ());
    for (std::size_t i = 0; i < m.source_to_target.size (); ++i)
      m.similarity[i] = source.shape.descriptors.row (static_cast<Eigen::Index> (i))
                            .dot (target.shape.descriptors.row (m.source_to_target[i]));
  }
  if (directions != Directions::Forward)
  {
    DenseMap backward = mapOf (target, source, own_target, own_source);
    m.target_to_source = std::move (backward.source_to_target);
    m.backward_distortion = backward.distortion;
  }
  return m;
}

std::vector<int>
readTargetToSourceMap (const std::string& path, int target_vertices, int source_vertices)
{
  const std::vector<int> map = readMap (path);
  if (static_cast<int> (map.size ()) != target_vertices)
    throw std::runtime_error (path + ": " + std::to_string (map.size ()) + " lines for a target of " +
                              std::to_string (target_vertices) + " vertices (write it with sgsoft_match TARGET SOURCE --map)");
  for (std::size_t t = 0; t < map.size (); ++t)
    if (map[t] < 0 || map[t] >= source_vertices)
      throw std::runtime_error (path + ": line " + std::to_string (t + 1) + " names source vertex " +
                                std::to_string (map[t]) + " of " + std::to_string (source_vertices));
  return map;
}

std::vector<int>
mapInFileNumbering (const MatchedShapes& m)
{
  // Lines follow the source file's vertices and name target file vertices; a vertex that a
  // removal rule (--largest-component) dropped gets -1.
  std::vector<int> map (static_cast<std::size_t> (std::max<int> (m.source_file_vertices, static_cast<int> (m.source_to_target.size ()))), -1);
  for (std::size_t i = 0; i < m.source_to_target.size (); ++i)
  {
    const auto file_vertex = static_cast<std::size_t> (m.source_file_index[i]);
    if (file_vertex >= map.size ())
      map.resize (file_vertex + 1, -1);
    map[file_vertex] = m.target_file_index[static_cast<std::size_t> (m.source_to_target[i])];
  }
  return map;
}

std::vector<double>
groundTruthErrors (const MatchedShapes& m, const std::string& source_vts, const std::string& target_vts, int sample)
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
  auto sg = toLoaded (m.source, readVts (source_vts), source_vts);
  auto tg = toLoaded (m.target, readVts (target_vts), target_vts);
  if (sample > 0 && sample < static_cast<int> (sg.size ()) && sg.size () == tg.size ())
  {
    std::vector<int> s, t;
    for (long k = 0; k < sample; ++k)
    {
      const auto line = static_cast<std::size_t> (k * static_cast<long> (sg.size ()) / sample);
      s.push_back (sg[line]);
      t.push_back (tg[line]);
    }
    sg.swap (s);
    tg.swap (t);
  }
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
