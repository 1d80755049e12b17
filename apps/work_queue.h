// How a batch's shapes are shared out: one process takes all; --shard i/n takes every n-th
// (for SLURM or Kubernetes job arrays); under mpirun, ranks take the next shape from a counter
// on rank 0 whenever they finish one, so slow shapes never stall the others.
#pragma once

#include <memory>
#include <string>

namespace sgsoft_apps {

class WorkQueue
{
public:
  virtual ~WorkQueue () = default;
  /** The next item to process, or -1 when none is left for this process. */
  virtual long
  next () = 0;
  /** Waits until every process is done (MPI); a no-op otherwise. */
  virtual void
  barrier ()
  {}
  virtual int
  rank () const
  {
    return 0;
  }
  virtual int
  size () const
  {
    return 1;
  }
  /** A name for progress lines ("rank 1/2", "shard 0/4", ""). */
  virtual std::string
  name () const
  {
    return "";
  }
};

/** True when this process was started by mpirun (or another PMI launcher). */
bool
launchedByMpi ();

/** Processes on this machine that share its cores (MPI ranks on this node; 1 otherwise). */
int
processesOnThisNode ();

/** The queue for \a items: MPI when launchedByMpi(), a static shard when \a shard is "i/n",
 * else everything in order. \throws std::invalid_argument for a malformed \a shard. */
std::unique_ptr<WorkQueue>
makeWorkQueue (long items, const std::string& shard);

} // namespace sgsoft_apps
