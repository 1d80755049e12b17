#include <pcl_sgsoft/eval/descriptor_method.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/eval/spectral_methods.h>

#include <map>
#include <mutex>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

using Factory = std::function<DescriptorMethod::Ptr (const MethodOptions&)>;

std::map<std::string, Factory>&
registry ()
{
  // The library's own methods are registered on first use, so no static-initialisation order
  // matters. PCL's FPFH and SHOT live in pcl_sgsoft_baselines: registerPclBaselines().
  static std::map<std::string, Factory> methods{
      {"hks", [] (const MethodOptions&) { return std::make_shared<SpectralMethod> (SpectralMethod::Kind::Hks); }},
      {"wks", [] (const MethodOptions&) { return std::make_shared<SpectralMethod> (SpectralMethod::Kind::Wks); }},
      {"sgsoft", [] (const MethodOptions& o) { return std::make_shared<SGSoftMethod> (o); }},
  };
  return methods;
}

std::mutex registry_mutex;

} // namespace

ShapeDescription
DescriptorMethod::describe (const Surface& surface, int basis_size) const
{
  ShapeDescription d;
  d.descriptors = compute (surface);
  if (basis_size > 0)
    d.basis = unitAreaEigenpairs (surface, basis_size);
  return d;
}

void
registerDescriptorMethod (const std::string& name, Factory factory)
{
  std::lock_guard<std::mutex> lock (registry_mutex);
  registry ()[name] = std::move (factory);
}

std::vector<std::string>
descriptorMethodNames ()
{
  std::lock_guard<std::mutex> lock (registry_mutex);
  std::vector<std::string> names;
  for (const auto& m : registry ())
    names.push_back (m.first);
  return names;
}

DescriptorMethod::Ptr
makeDescriptorMethod (const std::string& name, const MethodOptions& options)
{
  Factory factory;
  {
    std::lock_guard<std::mutex> lock (registry_mutex);
    const auto it = registry ().find (name);
    if (it != registry ().end ())
      factory = it->second;
  }
  if (!factory)
  {
    std::string known;
    for (const auto& n : descriptorMethodNames ())
      known += (known.empty () ? "" : ", ") + n;
    throw std::invalid_argument ("unknown method '" + name + "' (known: " + known + ")");
  }
  return factory (options);
}

} // namespace sgsoft
} // namespace pcl
