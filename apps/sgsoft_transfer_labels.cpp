// sgsoft_transfer_labels SRC SRC_VALUES TGT OUT_VALUES [--model FILE] [--map TGT_TO_SRC.map]
//                        [--colors OUT.ply]   (--help: all options)
// Per-vertex values carried from a source onto a target: integer labels, colours, scalar
// fields, UV coordinates, anything written one line per vertex. Each target vertex takes the
// line of the source vertex it is matched to, as written. The match is made here (one network
// pass per shape, refined), or read from a map that sgsoft_match wrote (--map). --colors writes
// the target coloured by label (one integer per line) or by its own colours (three 0-255 values).
#include "app_support.h"
#include <pcl_sgsoft/atomic_file.h>
#include "cli.h"

#include <pcl_sgsoft/mesh/surface_io.h>

#include <pcl/console/print.h>

#include <fstream>
#include <limits>
#include <iostream>
#include <set>
#include <sstream>

using namespace pcl::sgsoft;

namespace {

/** A per-vertex values file: one line per vertex, the same number of whitespace-separated
 * values on every line (kept as written). */
struct VertexValues
{
  std::vector<std::string> lines;
  std::vector<std::vector<std::string>> fields;
};

VertexValues
readVertexValues (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open the per-vertex values");
  VertexValues v;
  std::string line;
  while (std::getline (in, line))
  {
    std::istringstream words (line);
    std::vector<std::string> fields;
    for (std::string w; words >> w;)
      fields.push_back (w);
    if (fields.empty ())
      throw std::runtime_error (path + ": line " + std::to_string (v.lines.size () + 1) +
                                " is empty (one line of values per vertex is needed)");
    if (!v.fields.empty () && fields.size () != v.fields.front ().size ())
      throw std::runtime_error (path + ": line " + std::to_string (v.lines.size () + 1) + " has " +
                                std::to_string (fields.size ()) + " values, line 1 has " +
                                std::to_string (v.fields.front ().size ()));
    std::string joined;
    for (const auto& f : fields)
      joined += (joined.empty () ? "" : " ") + f;
    v.lines.push_back (joined);
    v.fields.push_back (std::move (fields));
  }
  if (v.lines.empty ())
    throw std::runtime_error (path + ": no values (one line per vertex is needed)");
  return v;
}

/** The value as an integer in [lowest, highest], or false. */
bool
integerIn (const std::string& text, long lowest, long highest, long& value)
{
  std::size_t used = 0;
  try
  {
    value = std::stol (text, &used);
  }
  catch (const std::exception&)
  {
    return false;
  }
  return used == text.size () && value >= lowest && value <= highest;
}

/** A colour per target line: a fixed pseudo-random one per label (one integer per line), or the
 * line's own (three integers 0-255). */
Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>
coloursOf (const VertexValues& values, const std::vector<int>& rows, const std::string& path)
{
  const std::size_t width = values.fields.front ().size ();
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor> rgb (static_cast<Eigen::Index> (rows.size ()), 3);
  for (std::size_t t = 0; t < rows.size (); ++t)
  {
    const auto& f = values.fields[static_cast<std::size_t> (rows[t])];
    long c[3] = {0, 0, 0};
    const bool label = width == 1 && integerIn (f[0], std::numeric_limits<long>::min (), std::numeric_limits<long>::max (), c[0]);
    const bool colour = width == 3 && integerIn (f[0], 0, 255, c[0]) && integerIn (f[1], 0, 255, c[1]) &&
                        integerIn (f[2], 0, 255, c[2]);
    if (!label && !colour)
      throw std::runtime_error (path + ": --colors needs one integer label or three 0-255 values per line");
    if (label)
    {
      const unsigned long h = static_cast<unsigned long> (c[0]) * 2654435761ul;
      c[0] = 60 + static_cast<long> ((h & 0xff) % 180);
      c[1] = 60 + static_cast<long> (((h >> 8) & 0xff) % 180);
      c[2] = 60 + static_cast<long> (((h >> 16) & 0xff) % 180);
    }
    rgb.row (static_cast<Eigen::Index> (t)) << static_cast<unsigned char> (c[0]), static_cast<unsigned char> (c[1]),
        static_cast<unsigned char> (c[2]);
  }
  return rgb;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Carries per-vertex values (labels, colours, scalars, UVs: one line per vertex) from a source onto a "
               "target: each target vertex takes the line of the source vertex it is matched to.",
               "sgsoft_transfer_labels"};
  std::string source_path, values_path, target_path, out_path, model_path, colors_path, map_path;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("SRC_VALUES", values_path,
                  "The source's per-vertex values, one line per vertex (integer labels, 'r g b', scalars, 'u v', ...)")
      ->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("OUT_VALUES", out_path, "The target's values, written one line per vertex")->required ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--map", map_path,
                  "Take the match from this map instead of making it: one line per target vertex naming its source "
                  "vertex, as 'sgsoft_match TGT SRC --map FILE' writes it");
  app.add_option ("--colors", colors_path,
                  "Write the target as PLY, coloured by label (one integer per line) or by the values (three 0-255 values)");
  sgsoft_apps::addMapOptions (app, map_flags);
  sgsoft_apps::addSecondModelOption (app, map_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    const VertexValues values = readVertexValues (values_path);
    Surface target;
    std::vector<int> rows; // the source vertex of each target vertex
    int source_vertices = 0;
    if (!map_path.empty ())
    {
      source_vertices = loadSurface (source_path).numVertices ();
      target = loadSurface (target_path);
      rows = sgsoft_apps::readTargetToSourceMap (map_path, target.numVertices (), source_vertices);
    }
    else
    {
      const sgsoft_apps::LazyModel model (model_path);
      auto m = sgsoft_apps::matchFilesAsAsked (source_path, target_path, model, map_flags, sgsoft_apps::Directions::Backward);
      for (const auto& note : m.notes)
        std::cout << "note: " << note << "\n";
      source_vertices = m.source.numVertices ();
      target = std::move (m.target);
      rows = std::move (m.target_to_source);
    }
    if (static_cast<int> (values.lines.size ()) != source_vertices)
      throw std::runtime_error (values_path + ": " + std::to_string (values.lines.size ()) + " lines for a source with " +
                                std::to_string (source_vertices) + " vertices (one line per vertex is needed)");
    // Colours first: values that cannot colour the target are refused before anything is written.
    Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor> rgb;
    if (!colors_path.empty ())
      rgb = coloursOf (values, rows, values_path);
    std::set<std::string> distinct;
    pcl::sgsoft::writeFileAtomically (out_path, [&] (std::ostream& out) {
      for (int s : rows)
      {
        out << values.lines[static_cast<std::size_t> (s)] << "\n";
        distinct.insert (values.lines[static_cast<std::size_t> (s)]);
      }
    });
    std::cout << "values: " << out_path << " (" << rows.size () << " target vertices, " << distinct.size ()
              << " distinct values)\n";
    if (!colors_path.empty ())
    {
      savePly (colors_path, target, rgb);
      std::cout << "colours: " << colors_path << "\n";
    }
  });
}
