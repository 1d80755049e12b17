// A FAISS index over every vertex descriptor of a repository of described shapes (descriptor
// files, as sgsoft_batch writes them), with what it takes to answer in the shapes' own terms:
// which shape, which of its file's vertices, and (through the stored maps) which template vertex.
#pragma once

#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <memory>
#include <string>
#include <vector>

namespace faiss {
struct Index;
}

namespace sgsoft_apps {

/** One indexed shape: its rows in the index are [first_row, first_row + rows). */
struct IndexedShape
{
  std::string id, descriptors, map; ///< map: its map to the template ("" when there is none)
  long first_row = 0, rows = 0;
};

/** How an index is built: exact inner-product search, or an inverted file (IVF-Flat: k-means
 * cells, only the nprobe nearest cells are searched). */
struct IndexOptions
{
  std::string kind = "auto"; ///< "exact", "ivf", or "auto" (exact below 200,000 descriptors)
  int nlist = 0;             ///< IVF cells; 0 = 4 x sqrt(descriptors)
  int nprobe = 16;           ///< IVF cells searched per query (stored with the index)
};

/** A built or loaded repository index. */
class RepositoryIndex
{
public:
  /** Every descriptor file under \a dir (OUT/descriptors of a batch, or any folder), with the map
   * OUT/maps/ID.map beside them when it exists. \throws std::runtime_error naming the folder when
   * it holds no descriptor files or they come from different models. */
  static RepositoryIndex
  build (const std::string& dir, const IndexOptions& options);

  /** Reads INDEX (FAISS), INDEX.json (shapes, model, options) and INDEX.rows (file vertex of each row). */
  static RepositoryIndex
  load (const std::string& path);

  /** Writes the three files, each atomically. */
  void
  save (const std::string& path) const;

  /** The \a k nearest indexed descriptors of each row of \a queries (rows x k: labels, similarities). */
  void
  search (const pcl::sgsoft::DescriptorMatrix& queries, int k, std::vector<long>& labels, std::vector<float>& similarities,
          int nprobe = 0) const;

  /** The shape an index row belongs to, and that shape file's vertex. */
  const IndexedShape&
  shapeOfRow (long row) const;
  int
  fileVertexOfRow (long row) const
  {
    return row_vertex_[static_cast<std::size_t> (row)];
  }

  const std::vector<IndexedShape>&
  shapes () const
  {
    return shapes_;
  }
  long
  size () const
  {
    return static_cast<long> (row_vertex_.size ());
  }
  const std::string&
  model () const
  {
    return model_;
  }
  const IndexOptions&
  options () const
  {
    return options_;
  }

  RepositoryIndex ();
  RepositoryIndex (RepositoryIndex&&) noexcept;
  ~RepositoryIndex ();

private:
  std::unique_ptr<faiss::Index> index_;
  std::vector<IndexedShape> shapes_;
  std::vector<int> row_vertex_;
  std::string model_;
  IndexOptions options_;
};

} // namespace sgsoft_apps
