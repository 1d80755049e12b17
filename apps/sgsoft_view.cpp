// sgsoft_view SRC TGT [--model FILE | --map FILE] [--gt SRC.vts TGT.vts] [--lines N]
//             [--screenshot OUT.png] [--size W H]
// Shows the source (coloured by position) next to the target coloured through the
// correspondence, lines for N sampled correspondences, and with --gt a third copy of the
// source coloured by geodesic error (blue 0 .. red >= 0.2 sqrt(area)). Without
// --screenshot it opens a window; with it, it renders headless (under xvfb-run when there
// is no display: the program re-runs itself under xvfb-run -a).
#include "app_support.h"
#include "cli.h"

#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/vis/shape_scene.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <iostream>

using namespace pcl::sgsoft;

namespace {

/** Largest extent of a shape along x, for placing shapes side by side. */
double
width (const Surface& s)
{
  return s.numVertices () ? s.vertices.col (0).maxCoeff () - s.vertices.col (0).minCoeff () : 0.0;
}

/** Centres and scales a shape to unit height (so shapes of different units sit together). */
void
normalise (Surface& s)
{
  const Eigen::RowVector3d lo = s.vertices.colwise ().minCoeff (), hi = s.vertices.colwise ().maxCoeff ();
  s.vertices.rowwise () -= 0.5 * (lo + hi);
  s.vertices /= std::max (1e-12, (hi - lo).maxCoeff ());
}

/** The two shapes and a map read from a file, with the target -> source direction the colours
 * need: the nearest source vertex mapped onto each target vertex's position. */
sgsoft_apps::MatchedShapes
shapesWithMapFile (const std::string& source_path, const std::string& target_path, const std::string& map_path)
{
  sgsoft_apps::MatchedShapes m;
  m.source = loadSurface (source_path);
  m.target = loadSurface (target_path);
  m.source_to_target = readMap (map_path);
  if (static_cast<int> (m.source_to_target.size ()) != m.source.numVertices ())
    throw std::runtime_error (map_path + ": " + std::to_string (m.source_to_target.size ()) + " lines for a source with " +
                              std::to_string (m.source.numVertices ()) + " vertices");
  for (int t : m.source_to_target)
    if (t < 0 || t >= m.target.numVertices ())
      throw std::runtime_error (map_path + ": target vertex " + std::to_string (t) + " out of range");
  DescriptorMatrix target_points = m.target.vertices.cast<float> ();
  DescriptorMatrix mapped (m.source.numVertices (), 3);
  for (int i = 0; i < m.source.numVertices (); ++i)
    mapped.row (i) = m.target.vertices.row (m.source_to_target[static_cast<std::size_t> (i)]).cast<float> ();
  m.target_to_source = exactNearestNeighbours (target_points, mapped, DescriptorMetric::Euclidean).index;
  return m;
}

/** The source (as shown) coloured by the geodesic error of its matches under the ground truth
 * \a gt; vertices outside the ground truth show the error of their nearest ground-truth vertex. */
SceneShape
errorHeatMap (const sgsoft_apps::MatchedShapes& m, const Surface& shown_source, const std::vector<std::string>& gt)
{
  const auto errors = sgsoft_apps::groundTruthErrors (m, gt[0], gt[1]);
  std::cout << "mean geodesic error x100: " << 100.0 * mean (errors) << "\n";
  const auto source_gt = readVts (gt[0]);
  DescriptorMatrix gt_points (static_cast<Eigen::Index> (source_gt.size ()), 3);
  for (std::size_t k = 0; k < source_gt.size (); ++k)
    gt_points.row (static_cast<Eigen::Index> (k)) = m.source.vertices.row (source_gt[k]).cast<float> ();
  const auto nearest = exactNearestNeighbours (m.source.vertices.cast<float> (), gt_points, DescriptorMetric::Euclidean);
  std::vector<double> per_vertex (static_cast<std::size_t> (m.source.numVertices ()));
  for (std::size_t v = 0; v < per_vertex.size (); ++v)
    per_vertex[v] = errors[static_cast<std::size_t> (nearest.index[v])];
  SceneShape heat;
  heat.surface = shown_source;
  heat.colours = heatColours (per_vertex, 0.2);
  return heat;
}

/** Lines from \a wanted source vertices, spread deterministically, to their matches. */
std::vector<SceneLine>
sampleLines (const sgsoft_apps::MatchedShapes& m, const SceneShape& src, const SceneShape& tgt, int wanted)
{
  std::vector<SceneLine> lines;
  for (int k = 0; k < wanted && m.source.numVertices () > 0; ++k)
  {
    const int s = static_cast<int> ((static_cast<long> (k) * 7919) % m.source.numVertices ());
    const int t = m.source_to_target[static_cast<std::size_t> (s)];
    SceneLine l;
    l.from = src.surface.vertices.row (s) + src.offset;
    l.to = tgt.surface.vertices.row (t) + tgt.offset;
    l.colour = src.colours.row (s);
    lines.push_back (l);
  }
  return lines;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Shows two shapes side by side, the target coloured through the correspondence, with lines for a "
               "sample of matches (and an error heat map with --gt); a window, or a PNG with --screenshot.",
               "sgsoft_view"};
  std::string source_path, target_path, model_path, map_path, screenshot;
  std::vector<std::string> gt;
  std::vector<int> size;
  int lines_wanted = 40;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  auto* model = app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--map", map_path, "Show this map file instead of matching")->excludes (model);
  app.add_option ("--gt", gt, "Ground truth SRC.vts TGT.vts: add the source coloured by error")->expected (2);
  app.add_option ("--lines", lines_wanted, "Lines drawn for a sample of matches")->capture_default_str ();
  app.add_option ("--screenshot", screenshot, "Render to this PNG instead of opening a window (headless: under xvfb-run)");
  app.add_option ("--size", size, "Image or window size W H")->expected (2);
  sgsoft_apps::addMapOptions (app, map_flags);
  sgsoft_apps::addSecondModelOption (app, map_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (!sgsoft_apps::ensureDisplay (argc, argv))
      throw std::runtime_error ("no X display and no xvfb-run: install xvfb (scripts/install-deps.sh) or set DISPLAY");

    sgsoft_apps::MatchedShapes m;
    if (!map_path.empty ())
      m = shapesWithMapFile (source_path, target_path, map_path);
    else
      m = sgsoft_apps::matchFilesAsAsked (source_path, target_path, sgsoft_apps::LazyModel (model_path), map_flags,
                                          sgsoft_apps::Directions::Both);

    std::vector<SceneShape> shapes (2);
    shapes[0].surface = m.source;
    shapes[1].surface = m.target;
    normalise (shapes[0].surface);
    normalise (shapes[1].surface);
    shapes[0].colours = coordinateColours (shapes[0].surface);
    shapes[1].colours.resize (m.target.numVertices (), 3);
    for (int t = 0; t < m.target.numVertices (); ++t)
      shapes[1].colours.row (t) = shapes[0].colours.row (m.target_to_source[static_cast<std::size_t> (t)]);
    const double gap = 0.25;
    shapes[1].offset.x () = 0.5 * width (shapes[0].surface) + 0.5 * width (shapes[1].surface) + gap;
    if (!gt.empty ())
    {
      SceneShape heat = errorHeatMap (m, shapes[0].surface, gt);
      heat.offset.x () = -(width (shapes[0].surface) + gap);
      shapes.insert (shapes.begin (), heat);
    }
    const std::vector<SceneLine> lines = sampleLines (m, shapes[shapes.size () - 2], shapes.back (), lines_wanted);
    SceneOptions o;
    o.title = "sgsoft_view: " + source_path + " -> " + target_path;
    if (size.size () == 2)
    {
      o.width = size[0];
      o.height = size[1];
    }
    else
      o.width = shapes.size () == 3 ? 1500 : 1000;
    if (!screenshot.empty ())
    {
      renderScenePng (shapes, lines, o, screenshot);
      std::cout << "screenshot: " << screenshot << "\n";
    }
    else
      showScene (shapes, lines, o);
  });
}
