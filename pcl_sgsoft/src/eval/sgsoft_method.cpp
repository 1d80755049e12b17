#include <pcl_sgsoft/eval/sgsoft_method.h>

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>

namespace pcl {
namespace sgsoft {

namespace {
/** The file name of the model the apps use by default (see models/README and the model cards). */
constexpr const char* kDefaultModel = SGSOFT_DEFAULT_MODEL;
} // namespace

std::string
defaultModelPath ()
{
  // SGSOFT_MODEL overrides; then an installed copy next to this library (prefix/share/...);
  // then the model shipped in the source tree the library was built from.
  if (const char* env = std::getenv ("SGSOFT_MODEL"))
    return env;
  Dl_info info;
  if (dladdr (reinterpret_cast<void*> (&defaultModelPath), &info) && info.dli_fname)
  {
    const auto installed = std::filesystem::path (info.dli_fname).parent_path () / ".." / "share" / "pcl_sgsoft" /
                           "models" / kDefaultModel;
    if (std::filesystem::exists (installed))
      return installed.lexically_normal ().string ();
  }
  return std::string (SGSOFT_MODELS_DIR) + "/" + kDefaultModel;
}

SGSoftMethod::SGSoftMethod (const MethodOptions& options)
  : model_ (SGSoftModel::load (options.model_path.empty () ? defaultModelPath () : options.model_path))
{}

} // namespace sgsoft
} // namespace pcl
