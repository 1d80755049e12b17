/**
 * \file surface_error.h
 * \brief The exception thrown for unreadable or invalid surfaces.
 */
#pragma once

#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

/** \brief A surface could not be read or is unusable. The message names the
 * file, the problem and how many elements are affected. */
class SurfaceError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

} // namespace sgsoft
} // namespace pcl
