#include "cli.h"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <new>

#ifdef __GLIBC__
#include <malloc.h>
#endif
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace sgsoft_apps {

std::string
zoomOutDefaults ()
{
  const pcl::sgsoft::ZoomOutOptions z;
  return std::to_string (z.initial_size) + " " + std::to_string (z.final_size) + " " + std::to_string (z.step);
}

namespace {

/** glibc malloc keeps freed memory for reuse: blocks below 64 MB come from its heaps, and the
 * heaps are not trimmed below 1 GB. By default each large temporary is mapped afresh and its
 * pages faulted in again (page faults are a quarter of describing a 5k shape on this kind of VM):
 * sgsoft_describe of a 5k shape went from 0.322 s to 0.295 s (12 interleaved runs each) and its
 * page faults from 12,000 to 9,300; the peak memory of a 1M-point pair did not change (1.33 GB).
 * Settings a user gives through glibc's MALLOC_* variables are left alone. */
void
keepFreedMemory ()
{
#ifdef __GLIBC__
  if (!std::getenv ("MALLOC_MMAP_THRESHOLD_"))
    mallopt (M_MMAP_THRESHOLD, 64 << 20);
  if (!std::getenv ("MALLOC_TRIM_THRESHOLD_"))
    mallopt (M_TRIM_THRESHOLD, 1 << 30);
#endif
}

/** Transparent huge pages for the first 60 MB of the main thread's heap: one fault maps 2 MB
 * instead of 4 kB. The heap is grown by one block just below the mmap threshold set above, the
 * block's range is advised (MADV_HUGEPAGE, for systems whose THP mode is "madvise") and freed
 * back to the heap, which keeps it (trim threshold). Nothing is touched, so nothing is mapped
 * until used. glibc's own glibc.malloc.hugetlb=1 tunable does this for every heap, but only
 * through GLIBC_TUNABLES at process start. sgsoft_describe of a 5k shape: 10,400 page faults
 * against 6,200. */
void
adviseHugePagesOnHeap ()
{
#if defined(__GLIBC__) && defined(__linux__) && defined(MADV_HUGEPAGE)
  if (std::getenv ("MALLOC_MMAP_THRESHOLD_") || std::getenv ("MALLOC_TRIM_THRESHOLD_") || std::getenv ("GLIBC_TUNABLES"))
    return; // the user's malloc settings: the block might be mapped on its own and unmapped again
  constexpr std::size_t kBlock = 60u << 20, kHugePage = 2u << 20;
  void* block = std::malloc (kBlock);
  if (!block)
    return;
  const auto at = reinterpret_cast<std::uintptr_t> (block);
  const std::uintptr_t begin = (at + kHugePage - 1) & ~std::uintptr_t (kHugePage - 1);
  const std::uintptr_t end = (at + kBlock) & ~std::uintptr_t (kHugePage - 1);
  if (end > begin)
    (void) madvise (reinterpret_cast<void*> (begin), end - begin, MADV_HUGEPAGE); // advice: failure is harmless
  std::free (block);
#endif
}

} // namespace

int
runApp (CLI::App& app, int argc, char** argv, const std::function<void ()>& body)
{
  try
  {
    app.parse (argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    std::cout << app.help ();
    return 0;
  }
  catch (const CLI::ParseError& e)
  {
    std::cerr << app.get_name () << ": " << e.what () << " (see " << app.get_name () << " --help)\n";
    return 2;
  }
  keepFreedMemory ();
  adviseHugePagesOnHeap ();
  try
  {
    body ();
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << app.get_name () << ": out of memory (the inputs are too large for this machine)\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << app.get_name () << ": " << e.what () << "\n";
    return 1;
  }
  return 0;
}

void
addMapOptions (CLI::App& app, MapFlags& flags)
{
  const std::string group = "Map refinement";
  app.add_flag ("--raw", flags.raw, "Plain nearest-neighbour map: no spectral refinement, no left-right decision")->group (group);
  app.add_option ("--zoomout", flags.zoomout, "Refinement basis sizes: first, last, step (default " + zoomOutDefaults () + ")")
      ->expected (3)
      ->group (group);
  app.add_flag ("--left-right,!--no-left-right", flags.left_right,
                "Test-time left-right decision (the default; --no-left-right leaves it out): a map whose orientation "
                "score is below --min-orientation is compared with the mirror image's map and a region-by-region "
                "combination, and the one that keeps orientation best is kept (one more network pass)")
      ->group (group);
  app.add_option ("--min-orientation", flags.min_orientation,
                  "Try the alternatives only for maps whose orientation score is below this (1: always)")
      ->capture_default_str ()
      ->check (CLI::Range (-1.0, 1.0))
      ->group (group);
  app.add_flag ("--consistency,!--no-consistency", flags.consistency,
                "Anchor check after the left-right decision: a map whose anchors' geodesic distances disagree "
                "between the shapes (a limb matched to the other side) is matched again with those distances "
                "beside the descriptors, and the repair is kept if it is less distorted")
      ->group (group);
  addLoadOptions (app, flags);
}

void
addSecondModelOption (CLI::App& app, MapFlags& flags)
{
  app.add_option ("--second-model", flags.second_model,
                  "Also match with this model file and keep the map whose anchors keep their geodesic distances "
                  "better (a model file with the same inputs costs a second network pass per shape; another one, "
                  "a second description)")
      ->group ("Map refinement");
}

void
addLoadOptions (CLI::App& app, MapFlags& flags)
{
  app.add_flag ("--largest-component", flags.largest_component,
                "Keep only the largest connected component of each shape (by default several are matched as "
                "a whole: the largest is described, the other vertices take their nearest vertex's descriptor)")
      ->group ("Loading");
  app.add_option ("--max-vertices", flags.max_vertices,
                  "Refuse input files that claim more vertices than this (faces: four times as many)")
      ->capture_default_str ()
      ->group ("Loading");
  app.add_option ("--working-resolution", flags.working_resolution,
                  "Shapes with more vertices are described through a simplified proxy of this many vertices, "
                  "and the result carried back to every vertex (0: describe every shape as it is)")
      ->capture_default_str ()
      ->check (CLI::NonNegativeNumber)
      ->group ("Loading");
}

ShapeLoadOptions
loadOptions (const MapFlags& flags)
{
  ShapeLoadOptions o;
  o.validation.allow_components = true;
  o.validation.keep_largest_component = flags.largest_component;
  o.validation.max_vertices = flags.max_vertices;
  o.working.vertices = flags.working_resolution;
  const pcl::sgsoft::DenseMapOptions map = mapOptions (flags);
  o.basis_size = map.refine ? map.zoomout.final_size : 0;
  return o;
}

pcl::sgsoft::DenseMapOptions
mapOptions (const MapFlags& flags)
{
  pcl::sgsoft::DenseMapOptions o;
  o.refine = !flags.raw;
  o.left_right = flags.left_right && !flags.raw; // --raw: the plain nearest-neighbour map
  o.min_orientation = flags.min_orientation;
  o.consistency.enabled = flags.consistency && !flags.raw;
  if (flags.zoomout.size () == 3)
  {
    o.zoomout.initial_size = flags.zoomout[0];
    o.zoomout.final_size = flags.zoomout[1];
    o.zoomout.step = flags.zoomout[2];
  }
  return o;
}

} // namespace sgsoft_apps
