#include "work_queue.h"

// The C API only: OpenMPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdlib>
#include <regex>
#include <stdexcept>

namespace sgsoft_apps {
namespace {

/** Every item in order, or every n-th from i (a shard of a job array). */
class StridedQueue : public WorkQueue
{
public:
  StridedQueue (long items, int index, int count) : items_ (items), next_ (index), index_ (index), count_ (count) {}
  long
  next () override
  {
    if (next_ >= items_)
      return -1;
    const long item = next_;
    next_ += count_;
    return item;
  }
  int
  rank () const override
  {
    return index_;
  }
  int
  size () const override
  {
    return count_;
  }
  std::string
  name () const override
  {
    return count_ > 1 ? "shard " + std::to_string (index_) + "/" + std::to_string (count_) : "";
  }

private:
  long items_, next_;
  int index_, count_;
};

/** A shared counter on rank 0 (MPI one-sided fetch-and-add): each rank takes the next item
 * when it is ready for one. */
class MpiQueue : public WorkQueue
{
public:
  explicit MpiQueue (long items) : items_ (items)
  {
    int initialised = 0;
    MPI_Initialized (&initialised);
    if (!initialised)
      MPI_Init (nullptr, nullptr);
    MPI_Comm_rank (MPI_COMM_WORLD, &rank_);
    MPI_Comm_size (MPI_COMM_WORLD, &size_);
    MPI_Win_allocate (rank_ == 0 ? sizeof (long) : 0, sizeof (long), MPI_INFO_NULL, MPI_COMM_WORLD, &counter_, &window_);
    if (rank_ == 0)
      *counter_ = 0;
    MPI_Barrier (MPI_COMM_WORLD);
  }
  ~MpiQueue () override
  {
    MPI_Win_free (&window_);
    MPI_Finalize ();
  }
  long
  next () override
  {
    const long one = 1;
    long item = 0;
    MPI_Win_lock (MPI_LOCK_SHARED, 0, 0, window_);
    MPI_Fetch_and_op (&one, &item, MPI_LONG, 0, 0, MPI_SUM, window_);
    MPI_Win_unlock (0, window_);
    return item < items_ ? item : -1;
  }
  void
  barrier () override
  {
    MPI_Barrier (MPI_COMM_WORLD);
  }
  int
  rank () const override
  {
    return rank_;
  }
  int
  size () const override
  {
    return size_;
  }
  std::string
  name () const override
  {
    return "rank " + std::to_string (rank_) + "/" + std::to_string (size_);
  }

private:
  long items_;
  int rank_ = 0, size_ = 1;
  long* counter_ = nullptr;
  MPI_Win window_;
};

} // namespace

bool
launchedByMpi ()
{
  return std::getenv ("OMPI_COMM_WORLD_SIZE") || std::getenv ("PMI_SIZE") || std::getenv ("PMIX_RANK");
}

int
processesOnThisNode ()
{
  const char* local = std::getenv ("OMPI_COMM_WORLD_LOCAL_SIZE");
  return local ? std::max (1, std::atoi (local)) : 1;
}

std::unique_ptr<WorkQueue>
makeWorkQueue (long items, const std::string& shard)
{
  if (launchedByMpi ())
  {
    if (!shard.empty ())
      throw std::invalid_argument ("--shard and mpirun do not go together: MPI shares the shapes out itself");
    return std::make_unique<MpiQueue> (items);
  }
  if (shard.empty ())
    return std::make_unique<StridedQueue> (items, 0, 1);
  std::smatch m;
  if (!std::regex_match (shard, m, std::regex ("([0-9]+)/([0-9]+)")) || std::stoi (m[2]) < 1 ||
      std::stoi (m[1]) >= std::stoi (m[2]))
    throw std::invalid_argument ("--shard " + shard + ": expected i/n with 0 <= i < n");
  return std::make_unique<StridedQueue> (items, std::stoi (m[1]), std::stoi (m[2]));
}

} // namespace sgsoft_apps
