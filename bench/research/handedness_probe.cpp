// Whether a model's left-right errors are reflections (orientation reversed) or not.
//
// handedness_probe shapes MODEL.sgsoft REFERENCE MESH...
//   For each mesh, the orientation score (map_orientation.h) of the model's map from it onto
//   REFERENCE, as read and with the mirror-image inputs (mirrorShapeInputs). A body the model
//   reads as its mirror image scores below zero as read and above zero mirrored.
// handedness_probe pair SRC TGT MAP SRC.vts SRC.sym.vts TGT.vts
//   For a map SRC -> TGT (sgsoft_match --map) and the ground truth: the source vertices whose
//   match lies nearer the true image ("direct") or the mirrored one ("flipped"); the triangles of
//   each kind whose winding the map keeps or reverses; and where on the target each kind lies,
//   in fifths of its longest bounding-box axis (the height of a standing body).
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/registration/map_orientation.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iomanip>
#include <iostream>

using namespace pcl::sgsoft;

namespace {

int
probeShapes (int argc, char** argv)
{
  const auto model = SGSoftModel::load (argv[2]);
  const ShapeInputOptions& options = model->config ().inputs;
  const Surface reference = loadSurface (argv[3]);
  const DescriptorMatrix reference_descriptors = model->describe (computeShapeInputs (reference, options));
  std::cout << "shape\tas_read\tmirrored\n" << std::fixed << std::setprecision (3);
  for (int i = 4; i < argc; ++i)
  {
    const Surface s = loadSurface (argv[i]);
    ShapeInputs in = computeShapeInputs (s, options);
    const auto score = [&] {
      const auto nn = exactNearestNeighbours (model->describe (in), reference_descriptors, DescriptorMetric::Cosine);
      return mapOrientation (s, reference, nn.index).score ();
    };
    const double as_read = score ();
    mirrorShapeInputs (options, in);
    std::cout << std::filesystem::path (argv[i]).stem ().string () << "\t" << as_read << "\t" << score () << "\n";
  }
  return 0;
}

enum Kind { kDirect, kFlipped, kUnjudged };

int
probePair (char** argv)
{
  const Surface src = loadSurface (argv[2]), tgt = loadSurface (argv[3]);
  const std::vector<int> map = readMap (argv[4]);
  const std::vector<int> src_gt = readVts (argv[5]), src_sym = readVts (argv[6]), tgt_gt = readVts (argv[7]);
  if (static_cast<int> (map.size ()) != src.numVertices () || src_gt.size () != tgt_gt.size () ||
      src_sym.size () != tgt_gt.size ())
    throw std::invalid_argument ("the map or the ground-truth files do not fit the shapes");
  // Correspondence k: source vertex src_gt[k] is target vertex tgt_gt[k]; its mirror image on the
  // source is src_sym[k], so a left-right swap sends src_sym[k] to tgt_gt[k].
  std::vector<int> kind (static_cast<std::size_t> (src.numVertices ()), kUnjudged);
  std::vector<int> true_image (kind.size (), -1), mirrored_image (kind.size (), -1);
  for (std::size_t k = 0; k < src_gt.size (); ++k)
  {
    true_image[static_cast<std::size_t> (src_gt[k])] = tgt_gt[k];
    mirrored_image[static_cast<std::size_t> (src_sym[k])] = tgt_gt[k];
  }
  // Near the plane of symmetry both images coincide: such vertices are left unjudged.
  const double near = 0.02 * surfaceScale (tgt);
  for (std::size_t v = 0; v < kind.size (); ++v)
  {
    if (true_image[v] < 0 || mirrored_image[v] < 0)
      continue;
    const auto at = tgt.vertices.row (map[v]);
    const double to_true = (at - tgt.vertices.row (true_image[v])).norm ();
    const double to_mirror = (at - tgt.vertices.row (mirrored_image[v])).norm ();
    if ((tgt.vertices.row (true_image[v]) - tgt.vertices.row (mirrored_image[v])).norm () > near)
      kind[v] = to_true <= to_mirror ? kDirect : kFlipped;
  }
  // Triangles whose three corners are of one kind, judged by mapOrientation on that subset.
  Eigen::Index axis = 0;
  const Eigen::RowVector3d low = tgt.vertices.colwise ().minCoeff (), extent = tgt.vertices.colwise ().maxCoeff () - low;
  extent.maxCoeff (&axis);
  const char* names[] = {"direct", "flipped"};
  std::cout << "kind\tvertices\ttriangles_kept\ttriangles_reversed\theight_fifths_low_to_high\n";
  for (int k : {kDirect, kFlipped})
  {
    Surface part = src;
    int rows = 0;
    for (int f = 0; f < src.numFaces (); ++f)
      if (kind[static_cast<std::size_t> (src.faces (f, 0))] == k && kind[static_cast<std::size_t> (src.faces (f, 1))] == k &&
          kind[static_cast<std::size_t> (src.faces (f, 2))] == k)
        part.faces.row (rows++) = src.faces.row (f);
    part.faces.conservativeResize (rows, 3);
    const MapOrientation o = rows > 0 ? mapOrientation (part, tgt, map) : MapOrientation ();
    std::array<int, 5> fifths{};
    int count = 0;
    for (std::size_t v = 0; v < kind.size (); ++v)
      if (kind[v] == k)
      {
        ++count;
        const double h = (tgt.vertices (true_image[v], axis) - low (axis)) / extent (axis);
        ++fifths[static_cast<std::size_t> (std::min (4, static_cast<int> (5 * h)))];
      }
    std::cout << names[k] << "\t" << count << "\t" << o.kept << "\t" << o.reversed << "\t";
    for (int i = 0; i < 5; ++i)
      std::cout << (i ? " " : "") << fifths[static_cast<std::size_t> (i)];
    std::cout << "\n";
  }
  return 0;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!((mode == "shapes" && argc >= 5) || (mode == "pair" && argc == 8)))
  {
    std::cerr << "usage: handedness_probe shapes MODEL.sgsoft REFERENCE MESH...\n"
                 "       handedness_probe pair SRC TGT MAP SRC.vts SRC.sym.vts TGT.vts\n";
    return 2;
  }
  try
  {
    return mode == "shapes" ? probeShapes (argc, argv) : probePair (argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "handedness_probe: " << e.what () << "\n";
    return 1;
  }
}
