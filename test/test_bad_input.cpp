// The bad-input catalogue (README, "Bad input"): every class of broken file gets one test, and
// each asserts a one-line error that names the file and the problem. The list here and the
// README's list are the same, in the same order.
#include "support/test_shapes.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/model/model_config.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/train/train_config.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>

using namespace pcl::sgsoft;

namespace {

struct BadInput
{
  const char* name;     ///< the test's name
  const char* file;     ///< file name in the scratch folder
  std::string content;  ///< the file's bytes
  const char* expected; ///< a fragment of the error
  std::function<void (const std::string& path)> read;
};

void
load (const std::string& path)
{
  loadSurface (path);
}

void
loadStrict (const std::string& path)
{
  ValidationOptions strict;
  strict.allow_components = false;
  loadSurface (path, strict);
}

void
loadCapped (const std::string& path)
{
  ValidationOptions capped;
  capped.max_vertices = 2;
  loadSurface (path, capped);
}

void
describeForDefaultModel (const std::string& path)
{
  computeShapeInputs (loadSurface (path), ShapeInputOptions ());
}

std::string
binary (std::initializer_list<std::int64_t> words, const std::string& magic)
{
  std::string s = magic;
  for (auto w : words)
    s.append (reinterpret_cast<const char*> (&w), sizeof w);
  return s;
}

/** A valid descriptor file's bytes, cut short (\a truncate) or with one byte changed. */
std::string
damagedDescriptorFile (bool truncate)
{
  DescriptorFile d;
  d.model = "0123456789abcdef";
  d.shape = "shape.off";
  d.file_vertices = 3;
  d.descriptors = DescriptorMatrix::Ones (3, 4);
  d.original_index = {0, 1, 2};
  const std::string path = sgsoft_test::freshDirectory ("bad_input_descriptor_source") + "/valid.sgdesc";
  saveDescriptorFile (path, d);
  std::ifstream in (path, std::ios::binary);
  std::string bytes ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ());
  if (truncate)
    return bytes.substr (0, bytes.size () - 20);
  bytes[bytes.size () - 30] ^= 0x40;
  return bytes;
}

std::string
firstHalfOfDefaultModel ()
{
  std::ifstream in (defaultModelPath (), std::ios::binary);
  const std::string all ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ());
  return all.substr (0, all.size () / 2);
}

const std::string kPlyHead = "ply\nformat ascii 1.0\nelement vertex ";
const std::string kPlyXyz = "\nproperty float x\nproperty float y\nproperty float z\n";
const std::string kPcdHead = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
const std::string kTriangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

const std::vector<BadInput>&
catalogue ()
{
  static const std::vector<BadInput> cases{
      {"MissingFile", "missing.off", "", "cannot open", [] (const std::string& p) { load (p + ".absent"); }},
      {"EmptyFile", "empty.off", "", "empty file", load},
      {"UnknownFormat", "shape.stl", "solid x\n", "unknown surface format", load},
      {"OffWrongMagic", "magic.off", "COFF2\n3 1 0\n", "not an OFF file", load},
      {"OffMissingCounts", "nocounts.off", "OFF\n", "missing vertex and face counts", load},
      {"OffNegativeCounts", "negative.off", "OFF\n-3 1 0\n", "invalid vertex/face counts", load},
      {"OffCountAboveCap", "huge.off", "OFF\n1000000000000 1 0\n0 0 0\n", "more than the limit", load},
      {"OffCountBeyondFileSize", "lying.off", "OFF\n10000000 1 0\n0 0 0\n", "bytes of data can hold", load},
      {"OffTruncatedVertices", "short.off", "OFF\n3 1 0\n0.000 0.000 0.000\n1.000 0.000 0.000\n", "file ends after", load},
      {"OffTwoCoordinates", "twocoords.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "three coordinates", load},
      {"OffShortFace", "shortface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "lists fewer than", load},
      {"FaceIndexOutOfRange", "range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "out of range", load},
      {"NanCoordinate", "nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "NaN or infinite", load},
      {"InfiniteCoordinate", "inf.off", "OFF\n3 1 0\ninf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "NaN or infinite", load},
      {"ObjVertexWithoutCoordinates", "v.obj", "v 0 0\n", "vertex without three coordinates", load},
      {"ObjFaceCornerNotANumber", "f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "is not a vertex index", load},
      {"ObjMoreVerticesThanCap", "cap.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "the limit", loadCapped},
      {"PlyNoEndHeader", "noend.ply", kPlyHead + "3" + kPlyXyz, "no end_header", load},
      {"PlyCountAboveCap", "huge.ply", kPlyHead + "1000000000000" + kPlyXyz + "end_header\n0 0 0\n", "more than the limit",
       load},
      {"PlyCountBeyondFileSize", "lying.ply", kPlyHead + "1000000" + kPlyXyz + "end_header\n0 0 0\n",
       "bytes of data can hold", load},
      {"PlyNegativeCount", "negative.ply", kPlyHead + "-1" + kPlyXyz + "end_header\n", "is not a count", load},
      {"PlyNoZProperty", "noz.ply", kPlyHead + "1\nproperty float x\nproperty float y\nend_header\n0 0\n",
       "no 'z' property", load},
      {"PlyUnknownFormat", "format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "is not ascii", load},
      {"PlyUnknownPropertyType", "type.ply", kPlyHead + "1\nproperty quad x\nend_header\n", "unknown type", load},
      {"PlyFaceWithTooManyCorners", "corners.ply",
       kPlyHead + "1" + kPlyXyz + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"
                  "5000000 0 0 0\n",
       "PLY list of", load},
      {"PlyBinaryDataEndsEarly", "short.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1" + kPlyXyz +
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + std::string (12, '\0') + "\x03",
       "ends early", load},
      {"PcdNoZField", "noz.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0\n",
       "no 'z' field", load},
      {"PcdWidthHeightNotPoints", "wh.pcd", kPcdHead + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n", "is not its POINTS",
       load},
      {"PcdCountBeyondFileSize", "lying.pcd", kPcdHead + "WIDTH 1000000\nHEIGHT 1\nPOINTS 1000000\nDATA binary\nxyz",
       "bytes of data can hold", load},
      {"PcdCompressedSizesLie", "lz.pcd",
       kPcdHead + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n" + binary ({1ll << 40}, ""),
       "compressed data sizes", load},
      {"PcdAsciiDataEndsEarly", "short.pcd", kPcdHead + "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0.000 0.000 0.000\n1.000 1.000 1.000\n",
       "PCD data ends after 2 of 3 points", load},
      {"PcdNoDataLine", "nodata.pcd", kPcdHead + "WIDTH 1\nHEIGHT 1\n", "no DATA line", load},
      {"InconsistentOrientation", "orient.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 3 2\n",
       "inconsistently oriented", load},
      {"SeveralComponentsStrict", "parts.off",
       "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n6 5 5\n5 6 5\n3 0 1 2\n3 3 4 5\n", "connected components", loadStrict},
      {"TooFewVerticesForTheModel", "tri.off", kTriangle, "needs at least", describeForDefaultModel},
      {"VtsNotAnInteger", "gt.vts", "1\n2\nthree\n", "is not an integer", [] (const std::string& p) { readVts (p); }},
      {"VtsZeroIndex", "zero.vts", "1\n0\n", "1-based", [] (const std::string& p) { readVts (p); }},
      {"VtsIndexBeyondInt", "big.vts", "1\n99999999999\n", "1-based", [] (const std::string& p) { readVts (p); }},
      {"VtsEmpty", "none.vts", "\n", "empty ground-truth file", [] (const std::string& p) { readVts (p); }},
      {"MapIndexBelowMinusOne", "bad.map", "0\n-5\n", "not a vertex index", [] (const std::string& p) { readMap (p); }},
      {"ModelMissing", "none.sgsoft", "", "model file not found",
       [] (const std::string& p) { SGSoftModel::load (p + ".absent"); }},
      {"ModelTruncated", "half.sgsoft", firstHalfOfDefaultModel (), "truncated or corrupt",
       [] (const std::string& p) { SGSoftModel::load (p); }},
      {"ModelRandomBytes", "noise.sgsoft", std::string (4096, '\x5a'), "truncated or corrupt",
       [] (const std::string& p) { SGSoftModel::load (p); }},
      {"TrainConfigNotJson", "config.json", "{ \"steps\": ", "config.json",
       [] (const std::string& p) { loadTrainConfig (p); }},
      {"FieldTruncated", "field.bin", binary ({4, 4}, "SGFIELD1") + "abc", "truncated or corrupt",
       [] (const std::string& p) { loadCorrespondenceField (p); }},
      {"DescriptorFileTruncated", "short.sgdesc", damagedDescriptorFile (true), "truncated or corrupt",
       [] (const std::string& p) { loadDescriptorFile (p); }},
      {"DescriptorFileOneByteChanged", "flipped.sgdesc", damagedDescriptorFile (false), "checksum",
       [] (const std::string& p) { loadDescriptorFile (p); }},
      {"DescriptorFileNotOne", "other.sgdesc", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "not a pcl_sgsoft descriptor file", [] (const std::string& p) { loadDescriptorFile (p); }},
      {"ShapeInputsMatrixLargerThanFile", "inputs.bin", binary ({1000000, 1000}, "SGINPUT1"), "larger than the file",
       [] (const std::string& p) { loadShapeInputs (p); }},
  };
  return cases;
}

void
PrintTo (const BadInput& c, std::ostream* os)
{
  *os << c.name;
}

class BadInputCatalogue : public ::testing::TestWithParam<BadInput>
{};

TEST_P (BadInputCatalogue, OneLineErrorNamingTheFileAndTheProblem)
{
  const BadInput& c = GetParam ();
  const std::string dir = sgsoft_test::freshDirectory (std::string ("bad_input_") + c.name);
  const std::string path = dir + "/" + c.file;
  {
    std::ofstream out (path, std::ios::binary);
    out << c.content;
  }
  std::string error;
  try
  {
    c.read (path);
  }
  catch (const std::exception& e)
  {
    error = e.what ();
  }
  ASSERT_FALSE (error.empty ()) << c.name << ": no error";
  EXPECT_NE (error.find (c.file), std::string::npos) << "the error does not name the file: " << error;
  EXPECT_NE (error.find (c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << error;
  EXPECT_EQ (error.find ('\n'), std::string::npos) << "more than one line: " << error;
}

INSTANTIATE_TEST_SUITE_P (Catalogue, BadInputCatalogue, ::testing::ValuesIn (catalogue ()),
                          [] (const ::testing::TestParamInfo<BadInput>& info) { return std::string (info.param.name); });

TEST (BadInputCatalogue, HasAtLeastThirtyClasses) { EXPECT_GE (catalogue ().size (), 30u); }

} // namespace
