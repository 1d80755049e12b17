#include "repository_index.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/model/descriptor_file.h>

#include <faiss/IndexFlat.h>
#include <faiss/IndexIVFFlat.h>
#include <faiss/index_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace sgsoft_apps {
namespace {

std::vector<fs::path>
descriptorFilesUnder (const std::string& dir)
{
  if (!fs::is_directory (dir))
    throw std::runtime_error (dir + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator (dir))
    if (entry.is_regular_file () && isDescriptorFile (entry.path ().string ()))
      files.push_back (entry.path ());
  std::sort (files.begin (), files.end ());
  if (files.empty ())
    throw std::runtime_error (dir + ": no descriptor files (" + std::string (kDescriptorFileExtension) + ") under it");
  return files;
}

/** OUT/maps/ID.map for OUT/descriptors/ID.sgdesc, when it exists. */
std::string
mapBeside (const fs::path& descriptors)
{
  const fs::path map = descriptors.parent_path ().parent_path () / "maps" / (descriptors.stem ().string () + ".map");
  return fs::exists (map) ? map.string () : "";
}

/** A random sample of rows to train the IVF cells on (at least 39 per cell, as FAISS asks). */
std::vector<float>
trainingSample (const std::vector<float>& all, long rows, int dim, long wanted)
{
  if (wanted >= rows)
    return all;
  std::mt19937_64 rng (7);
  std::vector<long> pick (static_cast<std::size_t> (rows));
  for (long i = 0; i < rows; ++i)
    pick[static_cast<std::size_t> (i)] = i;
  std::shuffle (pick.begin (), pick.end (), rng);
  std::vector<float> sample (static_cast<std::size_t> (wanted * dim));
  for (long i = 0; i < wanted; ++i)
    std::copy_n (all.begin () + pick[static_cast<std::size_t> (i)] * dim, dim, sample.begin () + i * dim);
  return sample;
}

std::unique_ptr<faiss::Index>
makeIndex (const std::vector<float>& all, long rows, int dim, IndexOptions& o)
{
  if (o.kind == "auto")
    o.kind = rows < 200000 ? "exact" : "ivf";
  if (o.kind == "exact")
  {
    auto flat = std::make_unique<faiss::IndexFlatIP> (dim);
    flat->add (rows, all.data ());
    return flat;
  }
  if (o.kind != "ivf")
    throw std::invalid_argument ("--kind " + o.kind + ": expected exact, ivf or auto");
  if (o.nlist <= 0)
    o.nlist = std::max (1, static_cast<int> (4.0 * std::sqrt (static_cast<double> (rows))));
  auto* quantizer = new faiss::IndexFlatIP (dim);
  auto ivf = std::make_unique<faiss::IndexIVFFlat> (quantizer, dim, static_cast<std::size_t> (o.nlist), faiss::METRIC_INNER_PRODUCT);
  ivf->own_fields = true;
  const auto sample = trainingSample (all, rows, dim, std::min<long> (rows, 64l * o.nlist));
  ivf->train (static_cast<long> (sample.size ()) / dim, sample.data ());
  ivf->add (rows, all.data ());
  return ivf;
}

} // namespace

RepositoryIndex::RepositoryIndex () = default;
RepositoryIndex::RepositoryIndex (RepositoryIndex&&) noexcept = default;
RepositoryIndex::~RepositoryIndex () = default;

RepositoryIndex
RepositoryIndex::build (const std::string& dir, const IndexOptions& options)
{
  RepositoryIndex r;
  r.options_ = options;
  std::vector<float> all;
  int dim = 0;
  for (const auto& file : descriptorFilesUnder (dir))
  {
    const DescriptorFile d = loadDescriptorFile (file.string ());
    if (r.model_.empty ())
      r.model_ = d.model;
    if (d.model != r.model_ || (dim != 0 && d.descriptors.cols () != dim))
      throw std::runtime_error (file.string () + ": described by model " + d.model + ", the others by " + r.model_ +
                                " (an index holds one model's descriptors)");
    dim = static_cast<int> (d.descriptors.cols ());
    r.shapes_.push_back ({file.stem ().string (), file.string (), mapBeside (file), r.size (), d.descriptors.rows ()});
    all.insert (all.end (), d.descriptors.data (), d.descriptors.data () + d.descriptors.size ());
    r.row_vertex_.insert (r.row_vertex_.end (), d.original_index.begin (), d.original_index.end ());
  }
  r.index_ = makeIndex (all, r.size (), dim, r.options_);
  return r;
}

void
RepositoryIndex::save (const std::string& path) const
{
  replaceFileAtomically (path, [&] (const std::string& temporary) { faiss::write_index (index_.get (), temporary.c_str ()); });
  nlohmann::json shapes = nlohmann::json::array ();
  for (const auto& s : shapes_)
    shapes.push_back ({{"id", s.id}, {"descriptors", s.descriptors}, {"map", s.map}, {"first_row", s.first_row}, {"rows", s.rows}});
  const nlohmann::json j{{"format", "sgsoft-index"}, {"version", 1}, {"model", model_}, {"kind", options_.kind},
                         {"nlist", options_.nlist}, {"nprobe", options_.nprobe}, {"shapes", shapes}};
  writeFileAtomically (path + ".json", [&] (std::ostream& out) { out << j.dump (1) << '\n'; });
  writeFileAtomically (
      path + ".rows",
      [&] (std::ostream& out) {
        out.write (reinterpret_cast<const char*> (row_vertex_.data ()), static_cast<std::streamsize> (row_vertex_.size () * sizeof (int)));
      },
      true);
}

RepositoryIndex
RepositoryIndex::load (const std::string& path)
{
  RepositoryIndex r;
  std::ifstream meta (path + ".json");
  if (!meta)
    throw std::runtime_error (path + ".json: cannot open (build the index with sgsoft_index build)");
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse (meta);
    r.model_ = j.at ("model").get<std::string> ();
    r.options_.kind = j.at ("kind").get<std::string> ();
    r.options_.nlist = j.at ("nlist").get<int> ();
    r.options_.nprobe = j.at ("nprobe").get<int> ();
    for (const auto& s : j.at ("shapes"))
      r.shapes_.push_back ({s.at ("id"), s.at ("descriptors"), s.at ("map"), s.at ("first_row"), s.at ("rows")});
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error (path + ".json: not an sgsoft index description (" + e.what () + ")");
  }
  const long rows = r.shapes_.empty () ? 0 : r.shapes_.back ().first_row + r.shapes_.back ().rows;
  std::ifstream in (path + ".rows", std::ios::binary);
  r.row_vertex_.resize (static_cast<std::size_t> (rows));
  in.read (reinterpret_cast<char*> (r.row_vertex_.data ()), static_cast<std::streamsize> (rows * sizeof (int)));
  if (!in || in.peek () != std::char_traits<char>::eof ())
    throw std::runtime_error (path + ".rows: missing, truncated or of another index");
  try
  {
    r.index_.reset (faiss::read_index (path.c_str ()));
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": not a readable FAISS index (" + e.what () + ")");
  }
  if (r.index_->ntotal != rows)
    throw std::runtime_error (path + ": holds " + std::to_string (r.index_->ntotal) + " descriptors, its description " +
                              std::to_string (rows));
  return r;
}

void
RepositoryIndex::search (const DescriptorMatrix& queries, int k, std::vector<long>& labels, std::vector<float>& similarities,
                         int nprobe) const
{
  if (queries.cols () != index_->d)
    throw std::runtime_error ("the query descriptors have " + std::to_string (queries.cols ()) + " dimensions, the index " +
                              std::to_string (index_->d));
  if (auto* ivf = dynamic_cast<faiss::IndexIVF*> (index_.get ()))
    ivf->nprobe = static_cast<std::size_t> (nprobe > 0 ? nprobe : options_.nprobe);
  labels.resize (static_cast<std::size_t> (queries.rows () * k));
  similarities.resize (labels.size ());
  index_->search (queries.rows (), queries.data (), k, similarities.data (), labels.data ());
}

const IndexedShape&
RepositoryIndex::shapeOfRow (long row) const
{
  const auto it = std::upper_bound (shapes_.begin (), shapes_.end (), row,
                                    [] (long r, const IndexedShape& s) { return r < s.first_row; });
  return *(it - 1);
}

} // namespace sgsoft_apps
