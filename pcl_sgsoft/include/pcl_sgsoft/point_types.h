/**
 * \file point_types.h
 * \brief The SGSoft descriptor as a PCL point type.
 */
#pragma once

#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <ostream>

namespace pcl {

/** \brief A 64-dimensional SGSoft descriptor (unit length; compare by cosine similarity).
 * The dimension matches the shipped models (ModelConfig::descriptor_dim = 64). */
struct SGSoftSignature64
{
  float descriptor[64] = {0.0f};
  static constexpr int
  descriptorSize ()
  {
    return 64;
  }
  friend std::ostream&
  operator<< (std::ostream& os, const SGSoftSignature64& p)
  {
    os << "(";
    for (int i = 0; i < 64; ++i)
      os << (i ? ", " : "") << p.descriptor[i];
    return os << ")";
  }
};

} // namespace pcl

POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::SGSoftSignature64, (float[64], descriptor, sgsoft64))
