// Reading numbers from JSON into C++ fields without undefined behaviour: nlohmann's get<int>()
// of 3e45 converts a double outside int's range (found by fuzzing the configuration readers).
// checkFits<T> refuses any number in a JSON value that the field T (or its elements) cannot hold.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pcl {
namespace sgsoft {

template <typename T>
struct JsonFits
{
  static void
  check (const nlohmann::json& j, const std::string& key)
  {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
    {
      if (!j.is_number ())
        return; // nlohmann reports the wrong type itself
      const long double v = j.is_number_float () ? static_cast<long double> (j.get<double> ())
                            : j.is_number_unsigned () ? static_cast<long double> (j.get<std::uint64_t> ())
                                                      : static_cast<long double> (j.get<std::int64_t> ());
      if (!(v >= static_cast<long double> (std::numeric_limits<T>::min ()) &&
            v <= static_cast<long double> (std::numeric_limits<T>::max ())))
        throw std::runtime_error (key + ": " + j.dump () + " is outside the range of an integer field");
    }
  }
};

template <typename U>
struct JsonFits<std::vector<U>>
{
  static void
  check (const nlohmann::json& j, const std::string& key)
  {
    if (j.is_array ())
      for (const auto& e : j)
        JsonFits<U>::check (e, key);
  }
};

template <typename A, typename B>
struct JsonFits<std::pair<A, B>>
{
  static void
  check (const nlohmann::json& j, const std::string& key)
  {
    if (j.is_array () && j.size () == 2)
    {
      JsonFits<A>::check (j[0], key);
      JsonFits<B>::check (j[1], key);
    }
  }
};

/** j.get<T>() after checking that every number in \a j fits T. */
template <typename T>
T
fittingValue (const nlohmann::json& j, const std::string& key)
{
  JsonFits<T>::check (j, key);
  return j.get<T> ();
}

} // namespace sgsoft
} // namespace pcl
