// Reliability: writes are all or nothing, one model serves several threads with the same
// answer as one, the same input gives the same bits, and degenerate but valid shapes never
// make describe() return NaN.
#include "support/test_shapes.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/sgsoft_model.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

using namespace pcl::sgsoft;
namespace fs = std::filesystem;

namespace {

std::string
contentOf (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf ();
  return s.str ();
}

const SGSoftModel&
shippedModel ()
{
  static const auto model = SGSoftModel::load (defaultModelPath ());
  return *model;
}

bool
bitIdentical (const DescriptorMatrix& a, const DescriptorMatrix& b)
{
  return a.rows () == b.rows () && a.cols () == b.cols () &&
         std::memcmp (a.data (), b.data (), sizeof (float) * static_cast<std::size_t> (a.size ())) == 0;
}

} // namespace

TEST (AtomicFile, AWriterKilledPartWayLeavesTheOldFileIntact)
{
  const std::string path = sgsoft_test::freshDirectory ("atomic_killed") + "/map.txt";
  writeFileAtomically (path, [] (std::ostream& out) { out << "old content\n"; });
  const pid_t child = fork ();
  ASSERT_GE (child, 0);
  if (child == 0)
  {
    // Half a file, flushed to disk, then the process dies without unwinding.
    writeFileAtomically (path, [] (std::ostream& out) {
      out << std::string (1 << 20, 'x');
      out.flush ();
      std::raise (SIGKILL);
    });
    _exit (0);
  }
  int status = 0;
  waitpid (child, &status, 0);
  ASSERT_TRUE (WIFSIGNALED (status));
  EXPECT_EQ (contentOf (path), "old content\n");
}

TEST (AtomicFile, AModelSaveKilledAtRandomNeverLeavesAnUnreadableModel)
{
  const std::string path = sgsoft_test::freshDirectory ("atomic_model") + "/model.sgsoft";
  shippedModel ().save (path);
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    const pid_t child = fork ();
    ASSERT_GE (child, 0);
    if (child == 0)
    {
      for (;;)
        shippedModel ().save (path);
    }
    usleep (static_cast<useconds_t> (20000 + 15000 * attempt));
    kill (child, SIGKILL);
    waitpid (child, nullptr, 0);
    EXPECT_NO_THROW (SGSoftModel::load (path)) << "attempt " << attempt;
  }
}

TEST (AtomicFile, AThrowingWriterLeavesTheDestinationAndNoTemporaryFile)
{
  const std::string dir = sgsoft_test::freshDirectory ("atomic_throw");
  const std::string path = dir + "/scores.txt";
  writeFileAtomically (path, [] (std::ostream& out) { out << "kept\n"; });
  EXPECT_THROW (writeFileAtomically (path,
                                     [] (std::ostream& out) {
                                       out << "partial";
                                       throw std::runtime_error ("stop");
                                     }),
                std::runtime_error);
  EXPECT_EQ (contentOf (path), "kept\n");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator (dir))
    ++files;
  EXPECT_EQ (files, 1);
}

TEST (AtomicFile, AnUnwritableFolderIsAnErrorNamingTheFile)
{
  try
  {
    writeFileAtomically ("/nonexistent-folder/map.txt", [] (std::ostream& out) { out << 1; });
    FAIL () << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("/nonexistent-folder/map.txt"), std::string::npos) << e.what ();
  }
}

TEST (Concurrency, FourThreadsOnOneModelGiveTheSameDescriptorsAsOne)
{
  const Surface shape = sgsoft_test::makeBumpyShape (1200);
  const DescriptorMatrix serial = shippedModel ().describe (shape);
  std::vector<DescriptorMatrix> parallel (4);
  std::vector<std::thread> threads;
  for (auto& out : parallel)
    threads.emplace_back ([&out, &shape] { out = shippedModel ().describe (shape); });
  for (auto& t : threads)
    t.join ();
  for (const auto& p : parallel)
    EXPECT_TRUE (bitIdentical (p, serial));
}

TEST (Determinism, TheSameInputGivesTheSameBitsRunAfterRun)
{
  const Surface shape = sgsoft_test::makeBumpyShape (1200);
  const DescriptorMatrix first = shippedModel ().describe (shape);
  EXPECT_TRUE (bitIdentical (shippedModel ().describe (shape), first));
  // And through a file: what is written and read back describes identically.
  const std::string path = sgsoft_test::freshDirectory ("determinism") + "/shape.off";
  saveOff (path, shape);
  const DescriptorMatrix a = shippedModel ().describe (loadSurface (path));
  EXPECT_TRUE (bitIdentical (shippedModel ().describe (loadSurface (path)), a));
}

TEST (DegenerateShapes, NoNanAtTinyAndHugeScales)
{
  const Surface shape = sgsoft_test::makeBumpyShape (1200);
  for (double scale : {1e-12, 1e12})
  {
    Surface scaled = shape;
    scaled.vertices *= scale;
    const DescriptorMatrix d = shippedModel ().describe (scaled);
    EXPECT_TRUE (d.allFinite ()) << "scale " << scale;
    // Descriptors are scale-free: the scaled shape describes like the original.
    EXPECT_LT (sgsoft_test::relativeDifference (shippedModel ().describe (shape), d), 1e-2) << "scale " << scale;
  }
}

TEST (DegenerateShapes, NoNanOnNeedleTriangles)
{
  // A grid whose every other column sits 1e-6 from its neighbour: half the triangles are
  // needles with an aspect ratio of about a million.
  Surface needles = sgsoft_test::makeGrid (40, 40, 1.0);
  for (int i = 0; i < needles.numVertices (); ++i)
  {
    const double x = needles.vertices (i, 0);
    const long column = std::lround (x);
    needles.vertices (i, 0) = static_cast<double> (column / 2) * 2.0 + (column % 2 ? 1e-6 : 0.0);
    needles.vertices (i, 2) = 0.05 * std::sin (0.3 * needles.vertices (i, 1)); // not flat, not symmetric
  }
  const DescriptorMatrix d = shippedModel ().describe (needles);
  EXPECT_EQ (d.rows (), needles.numVertices ());
  EXPECT_TRUE (d.allFinite ());
}
