#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/model/shape_inputs.h>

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

ShapeDescription
SGSoftMethod::describe (const Surface& surface, int basis_size) const
{
  auto inputs = std::make_shared<ShapeInputs> (computeShapeInputs (surface, model_->config ().inputs, nullptr, basis_size));
  ShapeDescription d;
  d.descriptors = model_->describe (*inputs);
  if (basis_size > 0)
    d.basis = std::move (inputs->eigenpairs);
  inputs->eigenpairs = Eigenpairs (); // the closure below needs only the network inputs
  d.mirrored = [model = model_, inputs] {
    ShapeInputs mirrored = *inputs;
    mirrorShapeInputs (model->config ().inputs, mirrored);
    return model->describe (mirrored);
  };
  return d;
}

} // namespace sgsoft
} // namespace pcl
