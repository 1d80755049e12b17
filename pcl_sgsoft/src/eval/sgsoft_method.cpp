#include <pcl_sgsoft/eval/sgsoft_method.h>

#include <cstdlib>

namespace pcl {
namespace sgsoft {

std::string
defaultModelPath ()
{
  // SGSOFT_MODEL overrides; otherwise the model shipped in the source tree.
  if (const char* env = std::getenv ("SGSOFT_MODEL"))
    return env;
  return std::string (SGSOFT_MODELS_DIR) + "/human.sgsoft";
}

SGSoftMethod::SGSoftMethod (const MethodOptions& options)
  : model_ (SGSoftModel::load (options.model_path.empty () ? defaultModelPath () : options.model_path))
{}

} // namespace sgsoft
} // namespace pcl
