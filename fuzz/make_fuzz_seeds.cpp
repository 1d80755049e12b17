// make_fuzz_seeds DIR CONFIGS: small valid files of every kind the fuzz targets read, written
// by the library and by PCL, one folder per target (DIR/off, DIR/ply, ...).
#include "../test/support/test_shapes.h"

#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace pcl::sgsoft;
namespace fs = std::filesystem;

namespace {

void
text (const fs::path& path, const std::string& content)
{
  fs::create_directories (path.parent_path ());
  std::ofstream (path) << content;
}

void
surfaceSeeds (const fs::path& dir, const Surface& shape)
{
  fs::create_directories (dir / "off");
  saveOff ((dir / "off" / "sphere.off").string (), shape);
  text (dir / "off" / "quad.off", "OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  std::string obj = "# corners in every form\n";
  for (int i = 0; i < shape.numVertices (); ++i)
    obj += "v " + std::to_string (shape.vertices (i, 0)) + " " + std::to_string (shape.vertices (i, 1)) + " " +
           std::to_string (shape.vertices (i, 2)) + "\n";
  obj += "vt 0 0\nvn 0 0 1\n";
  for (int f = 0; f < shape.numFaces (); ++f)
    obj += "f " + std::to_string (shape.faces (f, 0) + 1) + "/1 " + std::to_string (shape.faces (f, 1) + 1) + "//1 " +
           std::to_string (shape.faces (f, 2) + 1) + "/1/1\n";
  text (dir / "obj" / "sphere.obj", obj);
  text (dir / "obj" / "negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf -4 -3 -2 -1\n");
  fs::create_directories (dir / "ply");
  savePly ((dir / "ply" / "ascii.ply").string (), shape);
  const auto mesh = toPolygonMesh (shape);
  pcl::io::savePLYFileBinary ((dir / "ply" / "binary.ply").string (), mesh);
  const auto cloud = toPointCloud (shape);
  pcl::io::savePLYFileBinary ((dir / "ply" / "cloud.ply").string (), *cloud);
  fs::create_directories (dir / "pcd");
  pcl::io::savePCDFileASCII ((dir / "pcd" / "ascii.pcd").string (), *cloud);
  pcl::io::savePCDFileBinary ((dir / "pcd" / "binary.pcd").string (), *cloud);
  pcl::io::savePCDFileBinaryCompressed ((dir / "pcd" / "compressed.pcd").string (), *cloud);
}

void
dataSeeds (const fs::path& dir, const fs::path& configs, const Surface& shape)
{
  text (dir / "integer_files" / "gt.vts", "1\n2\n3\n4\n");
  text (dir / "integer_files" / "map.txt", "0\n-1\n2\n");
  fs::create_directories (dir / "model");
  const ModelConfig config = sgsoft_test::smallModelConfig (8, 1);
  SGSoftModel (config).save ((dir / "model" / "small.sgsoft").string ());
  text (dir / "json_config" / "model.json", modelConfigToJson (config));
  std::ifstream smoke (configs / "smoke.json");
  text (dir / "json_config" / "smoke.json", std::string (std::istreambuf_iterator<char> (smoke), {}));
  fs::create_directories (dir / "binary_caches");
  saveShapeInputs ((dir / "binary_caches" / "inputs.bin").string (), computeShapeInputs (shape, config.inputs));
  CorrespondenceField field;
  field.weights.resize (4, 4);
  field.weights.setIdentity ();
  field.neighbourhood_size = {1, 1, 1, 1};
  saveCorrespondenceField ((dir / "binary_caches" / "field.bin").string (), field);
  DescriptorFile described;
  described.model = "0123456789abcdef";
  described.shape = "sphere.off";
  described.file_vertices = shape.numVertices ();
  described.descriptors = DescriptorMatrix::Random (shape.numVertices (), 8);
  for (int i = 0; i < shape.numVertices (); ++i)
    described.original_index.push_back (i);
  described.basis = smallestEigenpairs (surfaceLaplacian (shape), 6);
  fs::create_directories (dir / "descriptor_file");
  saveDescriptorFile ((dir / "descriptor_file" / "sphere.sgdesc").string (), described);
  described.basis = Eigenpairs ();
  saveDescriptorFile ((dir / "descriptor_file" / "no-basis.sgdesc").string (), described);
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: make_fuzz_seeds DIR CONFIGS_DIR\n";
    return 2;
  }
  const Surface shape = sgsoft_test::makeSphere (120);
  surfaceSeeds (argv[1], shape);
  dataSeeds (argv[1], argv[2], shape);
  std::cout << "seeds: " << argv[1] << "\n";
  return 0;
}
