#include <pcl_sgsoft/atomic_file.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace pcl {
namespace sgsoft {

std::string
temporaryPathFor (const std::string& path)
{
  // The process id and a counter keep concurrent writers (threads, MPI ranks on a shared
  // folder) from sharing a temporary file.
  static std::atomic<unsigned long> counter{0};
  return path + ".part-" + std::to_string (::getpid ()) + "-" + std::to_string (counter++);
}

void
replaceFileAtomically (const std::string& path, const std::function<void (const std::string& temporary)>& write)
{
  const std::string temporary = temporaryPathFor (path);
  try
  {
    write (temporary);
  }
  catch (...)
  {
    std::remove (temporary.c_str ());
    throw;
  }
  if (std::rename (temporary.c_str (), path.c_str ()) != 0)
  {
    const std::error_code error (errno, std::generic_category ());
    std::remove (temporary.c_str ());
    throw std::runtime_error (path + ": cannot write the file (" + error.message () + ")");
  }
}

void
writeFileAtomically (const std::string& path, const std::function<void (std::ostream&)>& write, bool binary)
{
  replaceFileAtomically (path, [&] (const std::string& temporary) {
    std::ofstream out (temporary, binary ? std::ios::binary | std::ios::out : std::ios::out);
    if (!out)
      throw std::runtime_error (path + ": cannot open the file for writing (is the folder there and writable?)");
    write (out);
    out.flush ();
    if (!out)
      throw std::runtime_error (path + ": writing failed (disk full?)");
  });
}

} // namespace sgsoft
} // namespace pcl
