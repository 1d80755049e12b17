// sgsoft_index build DIR -o INDEX [--kind auto|exact|ivf] [--nlist N] [--nprobe P]
// sgsoft_index query INDEX SHAPE [--vertices 0,10,...] [--k K] [--template-coordinates] [--out FILE]
// sgsoft_index evaluate INDEX SHAPE... [--nprobe P,P,...]
// A FAISS index over every vertex descriptor of a repository of described shapes (the
// descriptor files sgsoft_batch writes). "query" answers, for vertices of a new shape (a shape
// file, described by the index's model, or a descriptor file), the most similar vertices across
// the repository: shape id, vertex of that shape's file, cosine similarity; with
// --template-coordinates also the template vertex, through that shape's stored map. "evaluate"
// measures recall@1 of the index against exact search, and the time per query of both.
// Any two indexed shapes match without recomputing either: sgsoft_match A.sgdesc B.sgdesc.
#include "cli.h"
#include "described_files.h"
#include "repository_index.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/evaluation.h>

#include <faiss/IndexFlat.h>

#include <pcl/console/print.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

double
secondsSince (std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - t).count ();
}

/** The query shape's descriptors (a shape file is described by \a model_path's model, which
 * must be the index's). */
sgsoft_apps::DescribedFile
describeQuery (const std::string& path, const std::string& model_path, const sgsoft_apps::RepositoryIndex& index)
{
  const sgsoft_apps::LazyModel model (model_path);
  auto d = sgsoft_apps::describeFile (path, model, sgsoft_apps::ShapeLoadOptions ());
  if (d.model_identity != index.model ())
    throw std::runtime_error (path + ": described by model " + d.model_identity + ", the index holds model " +
                              index.model () + "'s descriptors");
  return d;
}

/** Rows of \a d to query: the file vertices asked for (all when empty). */
std::vector<int>
queryRows (const sgsoft_apps::DescribedFile& d, const std::vector<int>& vertices)
{
  std::vector<int> rows;
  if (vertices.empty ())
  {
    for (int r = 0; r < d.rows (); ++r)
      rows.push_back (r);
    return rows;
  }
  std::map<int, int> row_of_file_vertex;
  for (int r = 0; r < d.rows (); ++r)
    row_of_file_vertex[d.file_index[static_cast<std::size_t> (r)]] = r;
  for (int v : vertices)
  {
    const auto it = row_of_file_vertex.find (v);
    if (it == row_of_file_vertex.end ())
      throw std::runtime_error (d.path + ": has no vertex " + std::to_string (v));
    rows.push_back (it->second);
  }
  return rows;
}

void
buildCommand (const std::string& dir, const std::string& out, sgsoft_apps::IndexOptions options)
{
  const auto start = std::chrono::steady_clock::now ();
  const auto index = sgsoft_apps::RepositoryIndex::build (dir, options);
  const double build_seconds = secondsSince (start);
  index.save (out);
  std::cout << "index: " << out << " (" << index.options ().kind << ", " << index.size () << " descriptors of "
            << index.shapes ().size () << " shapes" << (index.options ().kind == "ivf" ? ", nlist " + std::to_string (index.options ().nlist) +
                                                             ", nprobe " + std::to_string (index.options ().nprobe) : "")
            << "), built in " << build_seconds << " s, " << fs::file_size (out) / 1e6 << " MB\n";
}

struct QueryFlags
{
  std::vector<int> vertices;
  int k = 1, nprobe = 0;
  bool template_coordinates = false;
  std::string out, model;
};

void
queryCommand (const std::string& index_path, const std::string& shape_path, const QueryFlags& f)
{
  const auto index = sgsoft_apps::RepositoryIndex::load (index_path);
  const auto d = describeQuery (shape_path, f.model, index);
  const auto rows = queryRows (d, f.vertices);
  DescriptorMatrix queries (static_cast<Eigen::Index> (rows.size ()), d.shape.descriptors.cols ());
  for (std::size_t i = 0; i < rows.size (); ++i)
    queries.row (static_cast<Eigen::Index> (i)) = d.shape.descriptors.row (rows[i]);
  std::vector<long> labels;
  std::vector<float> similarities;
  const auto start = std::chrono::steady_clock::now ();
  index.search (queries, f.k, labels, similarities, f.nprobe);
  const double seconds = secondsSince (start);
  std::map<std::string, std::vector<int>> maps; // loaded on first use
  std::ostringstream text;
  text << "vertex" << (f.template_coordinates ? "\ttemplate_vertex" : "") << "\tshape\tshape_vertex\tsimilarity\n";
  for (std::size_t i = 0; i < labels.size (); ++i)
  {
    const auto& shape = index.shapeOfRow (labels[i]);
    const int vertex = index.fileVertexOfRow (labels[i]);
    text << d.file_index[static_cast<std::size_t> (rows[i / static_cast<std::size_t> (f.k)])];
    if (f.template_coordinates)
    {
      if (shape.map.empty ())
        throw std::runtime_error (shape.id + ": no map to the template was indexed (run sgsoft_batch with --template)");
      auto& map = maps[shape.map];
      if (map.empty ())
        map = readMap (shape.map);
      text << '\t' << map.at (static_cast<std::size_t> (vertex));
    }
    text << '\t' << shape.id << '\t' << vertex << '\t' << similarities[i] << '\n';
  }
  if (f.out.empty ())
    std::cout << text.str ();
  else
    writeFileAtomically (f.out, [&] (std::ostream& o) { o << text.str (); });
  std::cerr << rows.size () << " vertices queried against " << index.size () << " descriptors in " << seconds << " s ("
            << 1e3 * seconds / static_cast<double> (rows.size ()) << " ms per vertex)\n";
}

} // namespace

void
evaluateCommand (const std::string& index_path, const std::vector<std::string>& shapes, const std::vector<int>& nprobes,
                 const std::string& model);

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"A FAISS index over every vertex descriptor of a repository of described shapes.", "sgsoft_index"};
  app.require_subcommand (1);
  std::string dir, out, index_path, shape_path;
  sgsoft_apps::IndexOptions options;
  auto* build = app.add_subcommand ("build", "Index every descriptor file under DIR");
  build->add_option ("DIR", dir, "Folder of descriptor files (sgsoft_batch's OUT or OUT/descriptors)")->required ();
  build->add_option ("-o,--out", out, "Index file to write (and INDEX.json, INDEX.rows)")->required ();
  build->add_option ("--kind", options.kind, "exact, ivf, or auto (exact below 200,000 descriptors)")->capture_default_str ();
  build->add_option ("--nlist", options.nlist, "IVF cells (default 4 x sqrt(descriptors))");
  build->add_option ("--nprobe", options.nprobe, "IVF cells searched per query, stored with the index")->capture_default_str ();
  QueryFlags q;
  auto* query = app.add_subcommand ("query", "The most similar repository vertices of a shape's vertices");
  query->add_option ("INDEX", index_path, "Index file")->required ();
  query->add_option ("SHAPE", shape_path, "Shape file or descriptor file")->required ();
  query->add_option ("--vertices", q.vertices, "File vertices to query (default: all)")->delimiter (',');
  query->add_option ("--k", q.k, "Neighbours per vertex")->capture_default_str ()->check (CLI::PositiveNumber);
  query->add_option ("--nprobe", q.nprobe, "IVF cells searched (default: the index's)");
  query->add_flag ("--template-coordinates", q.template_coordinates, "Also give each match's template vertex");
  query->add_option ("--out", q.out, "Write the table here instead of standard output");
  query->add_option ("--model", q.model, "Model for a shape file (default: the shipped default model)");
  std::vector<std::string> eval_shapes;
  std::vector<int> nprobes;
  auto* evaluate = app.add_subcommand ("evaluate", "Recall@1 against exact search, and time per query");
  evaluate->add_option ("INDEX", index_path, "Index file")->required ();
  evaluate->add_option ("SHAPES", eval_shapes, "Query shapes (shape or descriptor files)")->required ();
  evaluate->add_option ("--nprobe", nprobes, "IVF cells searched, one or more")->delimiter (',');
  evaluate->add_option ("--model", q.model, "Model for shape files (default: the shipped default model)");
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (*build)
      buildCommand (dir, out, options);
    else if (*query)
      queryCommand (index_path, shape_path, q);
    else
      evaluateCommand (index_path, eval_shapes, nprobes, q.model);
  });
}

void
evaluateCommand (const std::string& index_path, const std::vector<std::string>& shapes, const std::vector<int>& nprobes,
                 const std::string& model)
{
  const auto index = sgsoft_apps::RepositoryIndex::load (index_path);
  std::vector<float> queries;
  long count = 0;
  int dim = 0;
  for (const auto& path : shapes)
  {
    const auto d = describeQuery (path, model, index);
    dim = static_cast<int> (d.shape.descriptors.cols ());
    queries.insert (queries.end (), d.shape.descriptors.data (), d.shape.descriptors.data () + d.shape.descriptors.size ());
    count += d.rows ();
  }
  // Exact search: every indexed descriptor, read back from the descriptor files.
  faiss::IndexFlatIP exact (dim);
  for (const auto& s : index.shapes ())
  {
    const auto d = loadDescriptorFile (s.descriptors);
    exact.add (d.descriptors.rows (), d.descriptors.data ());
  }
  std::vector<long> truth (static_cast<std::size_t> (count));
  std::vector<float> scores (truth.size ());
  auto start = std::chrono::steady_clock::now ();
  exact.search (count, queries.data (), 1, scores.data (), truth.data ());
  const double exact_ms = 1e3 * secondsSince (start) / static_cast<double> (count);
  std::cout << "queries: " << count << " vertices of " << shapes.size () << " shapes; index: " << index.size ()
            << " descriptors\nexact: " << exact_ms << " ms per query\n";
  const Eigen::Map<const DescriptorMatrix> q (queries.data (), count, dim);
  for (int nprobe : nprobes.empty () ? std::vector<int>{0} : nprobes)
  {
    std::vector<long> labels;
    std::vector<float> similarities;
    start = std::chrono::steady_clock::now ();
    index.search (q, 1, labels, similarities, nprobe);
    const double ms = 1e3 * secondsSince (start) / static_cast<double> (count);
    long hits = 0;
    for (std::size_t i = 0; i < labels.size (); ++i)
      hits += labels[i] == truth[i];
    std::cout << index.options ().kind << " nprobe " << (nprobe > 0 ? nprobe : index.options ().nprobe) << ": recall@1 "
              << static_cast<double> (hits) / static_cast<double> (count) << ", " << ms << " ms per query, "
              << exact_ms / ms << "x faster than exact\n";
  }
}
