// sgsoft_describe SHAPE -o SHAPE.sgdesc [--model FILE] [--no-basis] [--basis K] [--pcd OUT.pcd]   (--help lists them)
// Describes a shape once: its descriptors (and the Laplacian basis that refinement needs) in a
// descriptor file that sgsoft_match takes in place of the shape, without running the network.
// The file records the model's identity and the shape's vertex numbering: descriptors of another
// model are refused when matched. --pcd also writes the descriptors as a PCL point cloud of
// pcl::SGSoftSignature64 (64-dimensional models only).
#include "cli.h"
#include "described_files.h"

#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <iostream>

using namespace pcl::sgsoft;

namespace {

/** The apps' loading, with the descriptor file's own basis size (0: the model's eigenpairs; a
 * larger basis costs a larger eigensolve). */
sgsoft_apps::ShapeLoadOptions
describeOptions (const sgsoft_apps::MapFlags& flags, int basis)
{
  sgsoft_apps::ShapeLoadOptions o = sgsoft_apps::loadOptions (flags);
  o.basis_size = basis;
  return o;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Describes a shape once: a descriptor file that sgsoft_match takes in place of the shape.",
               "sgsoft_describe"};
  std::string shape_path, out_path, model_path, pcd_path;
  bool no_basis = false;
  sgsoft_apps::MapFlags load_flags;
  app.add_option ("SHAPE", shape_path, "Shape to describe (OFF, OBJ, PLY, PCD)")->required ();
  app.add_option ("-o,--out", out_path, "Descriptor file to write (.sgdesc)")->required ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_flag ("--no-basis", no_basis, "Leave out the Laplacian basis (smaller; the file then matches only with --raw)");
  app.add_option ("--pcd", pcd_path, "Also write the descriptors as a PCD cloud of pcl::SGSoftSignature64");
  // The model's own eigenpairs by default: refinement's 128 cost a 5k shape 0.08 s more (0.27 s
  // against 0.19 s for the whole process), which a file meant for --raw or index search need not pay.
  int basis = 0;
  app.add_option ("--basis", basis,
                  "Laplacian eigenpairs the file keeps for refinement (0: the model's own, 64 for the shipped models, which cost nothing "
                  "more; refinement's default uses " +
                      std::to_string (pcl::sgsoft::ZoomOutOptions ().final_size) +
                      ", and matches a file that holds fewer with that many, with a note)")
      ->check (CLI::NonNegativeNumber)
      ->capture_default_str ();
  sgsoft_apps::addLoadOptions (app, load_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (!isDescriptorFile (out_path))
      throw std::runtime_error (out_path + ": descriptor files end in " + std::string (kDescriptorFileExtension));
    const sgsoft_apps::LazyModel model (model_path);
    auto described = sgsoft_apps::describeFile (shape_path, model, describeOptions (load_flags, basis), false);
    for (const auto& note : described.notes)
      std::cout << "note: " << note << "\n";
    const int rows = described.rows ();
    const double seconds = described.seconds_load + described.seconds_describe;
    const DescriptorFile file = sgsoft_apps::toDescriptorFile (std::move (described), model, !no_basis);
    saveDescriptorFile (out_path, file);
    std::cout << "descriptors: " << out_path << " (" << rows << " vertices, " << file.descriptors.cols ()
              << " dimensions, model " << file.model << ", " << seconds << " s)\n";
    if (!pcd_path.empty ())
    {
      saveSignaturePcd (pcd_path, file.descriptors);
      std::cout << "pcd: " << pcd_path << "\n";
    }
  });
}
