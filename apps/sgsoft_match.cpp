// sgsoft_match SRC TGT [--model FILE] [--map OUT.map] [--scores OUT.txt] [--colors OUTDIR]
//              [--gt SRC.vts TGT.vts] [--raw] [--zoomout F L S] [--left-right]   (--help lists them)
// sgsoft_match --pairs PAIRS.tsv [--model FILE] [...]
// sgsoft_match SCAN TGT --second-model FILE [...]   (two model files, the less distorted map)
// Dense correspondence between two shapes (meshes or point clouds): one network pass per
// shape, then each source vertex goes to the target vertex with the most similar descriptor,
// and the map is refined with the shapes' Laplacian eigenbases (ZoomOut; --raw skips it).
// SRC and TGT may be descriptor files (sgsoft_describe): those are matched without the network.
//   --map     one line per source vertex: the 0-based index of its target vertex, nothing else
//   --scores  one line per source vertex: the cosine similarity of that match
//   --colors  OUTDIR/source.ply and OUTDIR/target.ply, the target coloured through the map
//   --gt      prints the mean geodesic error (x100, units of sqrt(target area)) under ground truth
//   --pairs   a file of "SRC TGT OUT.map" lines: every pair matched, every shape described once
#include "app_support.h"
#include "cli.h"
#include "parallel_items.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/vertex_colours.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

struct Outputs
{
  std::string map, scores, colors;
  std::vector<std::string> gt;
  int gt_sample = 0; ///< evaluate this many evenly spaced ground-truth lines (0: all)
};

void
printSummary (const sgsoft_apps::MatchedShapes& m, const std::string& source_path, const std::string& target_path,
              const sgsoft_apps::LazyModel& model, const std::string& second_model)
{
  const auto describeSide = [] (const std::string& path, const Surface& s, std::size_t rows) {
    std::ostringstream line;
    line << path << ": " << rows << " vertices";
    if (s.numVertices () == 0)
      line << " (descriptor file)";
    else if (s.isPointCloud ())
      line << " (point cloud)";
    return line.str ();
  };
  std::cout << "model " << model.path () << (second_model.empty () ? std::string () : ", second model " + second_model) << "\n"
            << "source " << describeSide (source_path, m.source, m.source_file_index.size ()) << "\n"
            << "target " << describeSide (target_path, m.target, m.target_file_index.size ()) << "\n"
            << "time: load " << m.seconds_load << " s, descriptors " << m.seconds_describe << " s";
  if (m.seconds_proxy > 0)
    std::cout << " (of which working proxies and lifting " << m.seconds_proxy << " s)";
  std::cout << ", matching " << m.seconds_match << " s, refinement " << m.seconds_refine << " s, left-right "
            << m.seconds_decision << " s";
  if (m.seconds_consistency > 0)
    std::cout << ", anchor check " << m.seconds_consistency << " s";
  if (m.seconds_lift > 0)
    std::cout << ", full-resolution map " << m.seconds_lift << " s";
  std::cout << "\n";
  for (const auto& note : m.notes)
    std::cout << "note: " << note << "\n";
  if (m.tried_alternative)
    std::cout << "left-right decision: "
              << (m.choice == MapChoice::Direct ? "direct map" : m.choice == MapChoice::Mirrored ? "mirrored map" : "combined map")
              << " (orientation score " << m.orientation << ")\n";
  else if (m.decision_made)
    std::cout << "left-right decision: direct map kept (orientation score " << m.orientation
              << ", at least --min-orientation: alternatives not needed)\n";
  if (m.consistency_checked)
    std::cout << "anchor check: " << (m.repaired ? "repaired map kept" : "map kept") << " (distortion "
              << m.distortion_before << (m.repaired ? " -> " + std::to_string (m.distortion) : std::string ()) << ")\n";
}

void
writeColours (const sgsoft_apps::MatchedShapes& m, const fs::path& dir)
{
  fs::create_directories (dir);
  const VertexColours source_colours = coordinateColours (m.source);
  VertexColours target_colours (m.target.numVertices (), 3);
  for (int t = 0; t < m.target.numVertices (); ++t)
    target_colours.row (t) = source_colours.row (m.target_to_source[static_cast<std::size_t> (t)]);
  savePly ((dir / "source.ply").string (), m.source, source_colours);
  savePly ((dir / "target.ply").string (), m.target, target_colours);
  std::cout << "colours: " << (dir / "source.ply").string () << ", " << (dir / "target.ply").string () << "\n";
}

void
writeOutputs (const sgsoft_apps::MatchedShapes& m, const Outputs& out)
{
  if (!out.map.empty ())
  {
    writeMap (out.map, sgsoft_apps::mapInFileNumbering (m));
    std::cout << "map: " << out.map << "\n";
  }
  if (!out.scores.empty ())
  {
    writeFileAtomically (out.scores, [&] (std::ostream& s) {
      for (float v : m.similarity)
        s << v << "\n";
    });
    std::cout << "scores: " << out.scores << "\n";
  }
  if (!out.colors.empty ())
    writeColours (m, out.colors);
  if (!out.gt.empty ())
  {
    const auto errors = sgsoft_apps::groundTruthErrors (m, out.gt[0], out.gt[1], out.gt_sample);
    std::cout << "mean geodesic error x100: " << 100.0 * mean (errors) << " (median " << 100.0 * median (errors)
              << ", " << errors.size () << " ground-truth points" << (out.gt_sample > 0 ? ", evenly spaced" : "") << ")\n";
  }
}

/** The --pairs file: "SRC TGT OUT.map" per line (blank lines and # comments skipped). */
std::vector<std::array<std::string, 3>>
readPairs (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open the pairs file");
  std::vector<std::array<std::string, 3>> pairs;
  std::string line;
  for (int number = 1; std::getline (in, line); ++number)
  {
    if (line.find_first_not_of (" \t\r") == std::string::npos || line[line.find_first_not_of (" \t")] == '#')
      continue;
    std::istringstream fields (line);
    std::array<std::string, 3> p;
    std::string extra;
    if (!(fields >> p[0] >> p[1] >> p[2]) || (fields >> extra))
      throw std::runtime_error (path + ":" + std::to_string (number) + ": expected 'SRC TGT OUT.map'");
    pairs.push_back (p);
  }
  if (pairs.empty ())
    throw std::runtime_error (path + ": no pairs");
  return pairs;
}

/** Every pair of the file, each shape described once (two at a time, before any pair is
 * matched; kept in memory for the run). */
void
matchPairs (const std::string& pairs_path, const sgsoft_apps::LazyModel& model, const sgsoft_apps::MapFlags& flags)
{
  const auto start = std::chrono::steady_clock::now ();
  const auto pairs = readPairs (pairs_path);
  std::vector<std::string> paths;
  for (const auto& p : pairs)
    for (const std::string& path : {p[0], p[1]})
      if (std::find (paths.begin (), paths.end (), path) == paths.end ())
        paths.push_back (path);
  auto files = sgsoft_apps::describeFiles (paths, model, sgsoft_apps::loadOptions (flags));
  std::map<std::string, sgsoft_apps::DescribedFile> described;
  for (std::size_t i = 0; i < paths.size (); ++i)
    described.emplace (paths[i], std::move (files[i]));
  const auto described_at = std::chrono::steady_clock::now ();
  const auto shape = [&] (const std::string& path) -> const sgsoft_apps::DescribedFile& { return described.at (path); };
  // Two pairs at a time: a pair's matching is parallel only in its searches, and two keep both
  // cores busy through the serial steps between them. Lines appear as pairs finish.
  std::mutex printing;
  sgsoft_apps::forEachItem (static_cast<long> (pairs.size ()), 2, [&] (long k) {
    const auto& [source, target, map_path] = pairs[static_cast<std::size_t> (k)];
    const auto m = sgsoft_apps::matchDescribed (shape (source), shape (target), model, sgsoft_apps::mapOptions (flags),
                                                sgsoft_apps::Directions::Forward);
    writeMap (map_path, sgsoft_apps::mapInFileNumbering (m));
    const std::lock_guard<std::mutex> lock (printing);
    std::cout << "pair " << k + 1 << "/" << pairs.size () << ": " << source << " -> " << target << ": " << map_path << "\n";
  });
  const auto end = std::chrono::steady_clock::now ();
  const double seconds = std::chrono::duration<double> (end - start).count ();
  std::cout << pairs.size () << " pairs, " << described.size () << " shapes described, " << seconds << " s ("
            << seconds / static_cast<double> (pairs.size ()) << " s per pair; describing "
            << std::chrono::duration<double> (described_at - start).count () << " s, matching "
            << std::chrono::duration<double> (end - described_at).count () << " s)\n";
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Dense correspondence between two shapes (meshes or point clouds): one network pass per shape, "
               "nearest descriptors, then spectral refinement.",
               "sgsoft_match"};
  std::string source_path, target_path, model_path, pairs_path;
  Outputs out;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC", source_path, "Source shape (OFF, OBJ, PLY, PCD) or descriptor file (.sgdesc)");
  app.add_option ("TGT", target_path, "Target shape or descriptor file");
  auto* pairs = app.add_option ("--pairs", pairs_path, "Match every 'SRC TGT OUT.map' line of this file, "
                                                       "describing each shape once");
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--map", out.map, "Write the map: one line per source vertex, its 0-based target vertex");
  app.add_option ("--scores", out.scores, "Write the cosine similarity of each source vertex's match");
  app.add_option ("--colors", out.colors, "Write OUTDIR/source.ply and OUTDIR/target.ply, coloured through the map");
  app.add_option ("--gt", out.gt, "Ground truth SRC.vts TGT.vts: print the mean geodesic error (x100)")->expected (2);
  app.add_option ("--gt-sample", out.gt_sample,
                  "Evaluate only this many evenly spaced ground-truth points (one geodesic solve each: large "
                  "shapes with many points take minutes otherwise)")
      ->check (CLI::PositiveNumber)
      ->needs ("--gt");
  sgsoft_apps::addMapOptions (app, map_flags);
  sgsoft_apps::addSecondModelOption (app, map_flags);
  app.callback ([&] {
    if (pairs->count () == 0 && (source_path.empty () || target_path.empty ()))
      throw CLI::ValidationError ("SRC TGT", "two shapes are needed (or --pairs FILE)");
  });
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    const sgsoft_apps::LazyModel model (model_path);
    if (!pairs_path.empty ())
    {
      if (!map_flags.second_model.empty ())
        throw std::runtime_error ("--second-model: not with --pairs (match the pairs one at a time)");
      return matchPairs (pairs_path, model, map_flags);
    }
    const bool descriptors = isDescriptorFile (source_path) || isDescriptorFile (target_path);
    if (descriptors && (!out.colors.empty () || !out.gt.empty ()))
      throw std::runtime_error ("--colors and --gt need the shapes themselves, not descriptor files");
    const auto m = sgsoft_apps::matchFilesAsAsked (source_path, target_path, model, map_flags,
                                                   !out.colors.empty () ? sgsoft_apps::Directions::Both
                                                                        : sgsoft_apps::Directions::Forward,
                                                   true);
    printSummary (m, source_path, target_path, model, map_flags.second_model);
    writeOutputs (m, out);
  });
}
