#include "fuzz_readers.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/model/model_config.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/train/train_config.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace sgsoft_fuzz {
namespace {

/** Runs \a read; the errors a reader reports for bad input are the expected outcome. */
template <typename F>
void
quietly (F read)
{
  try
  {
    read ();
  }
  catch (const std::exception&)
  {
  }
}

/** The readers take file names: each input is written to a file of this process's own. */
std::string
asFile (const std::uint8_t* data, std::size_t size, const std::string& extension)
{
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path () / ("sgsoft-fuzz-" + std::to_string (::getpid ()));
  std::filesystem::create_directories (dir);
  const std::string path = (dir / ("input." + extension)).string ();
  std::ofstream out (path, std::ios::binary | std::ios::trunc);
  out.write (reinterpret_cast<const char*> (data), static_cast<std::streamsize> (size));
  return path;
}

/** Loads a surface as the apps do (every component kept), with a cap that keeps each run fast. */
void
readSurface (const std::uint8_t* data, std::size_t size, const char* extension)
{
  pcl::sgsoft::ValidationOptions options;
  options.allow_components = true;
  options.max_vertices = 200000;
  quietly ([&] { pcl::sgsoft::loadSurface (asFile (data, size, extension), options); });
}

void off (const std::uint8_t* d, std::size_t n) { readSurface (d, n, "off"); }
void obj (const std::uint8_t* d, std::size_t n) { readSurface (d, n, "obj"); }
void ply (const std::uint8_t* d, std::size_t n) { readSurface (d, n, "ply"); }
void pcd (const std::uint8_t* d, std::size_t n) { readSurface (d, n, "pcd"); }

void
integerFiles (const std::uint8_t* d, std::size_t n)
{
  const std::string path = asFile (d, n, "vts");
  quietly ([&] { pcl::sgsoft::readVts (path); });
  quietly ([&] { pcl::sgsoft::readMap (path); });
}

void
model (const std::uint8_t* d, std::size_t n)
{
  quietly ([&] { pcl::sgsoft::SGSoftModel::load (asFile (d, n, "sgsoft")); });
}

void
jsonConfig (const std::uint8_t* d, std::size_t n)
{
  quietly ([&] { pcl::sgsoft::modelConfigFromJson (std::string (reinterpret_cast<const char*> (d), n)); });
  quietly ([&] { pcl::sgsoft::loadTrainConfig (asFile (d, n, "json")); });
}

void
binaryCaches (const std::uint8_t* d, std::size_t n)
{
  const std::string path = asFile (d, n, "bin");
  quietly ([&] { pcl::sgsoft::loadShapeInputs (path); });
  quietly ([&] { pcl::sgsoft::loadCorrespondenceField (path); });
}

void
descriptorFile (const std::uint8_t* d, std::size_t n)
{
  quietly ([&] { pcl::sgsoft::loadDescriptorFile (asFile (d, n, "sgdesc")); });
}

} // namespace

const std::vector<FuzzTarget>&
fuzzTargets ()
{
  static const std::vector<FuzzTarget> targets{{"off", off},
                                               {"obj", obj},
                                               {"ply", ply},
                                               {"pcd", pcd},
                                               {"integer_files", integerFiles},
                                               {"model", model},
                                               {"json_config", jsonConfig},
                                               {"binary_caches", binaryCaches},
                                               {"descriptor_file", descriptorFile}};
  return targets;
}

const FuzzTarget&
fuzzTarget (const std::string& name)
{
  for (const auto& t : fuzzTargets ())
    if (t.name == name)
      return t;
  throw std::invalid_argument ("no fuzz target '" + name + "'");
}

} // namespace sgsoft_fuzz
