/**
 * \file threads.h
 * \brief How many threads pcl_sgsoft uses.
 *
 * By default every core the process may run on (its CPU affinity). Several processes on one
 * machine (MPI ranks, job arrays) should each take their share, or they oversubscribe the cores.
 */
#pragma once

namespace pcl {
namespace sgsoft {

/** \brief Caps the threads of the descriptor searches, the solvers, the library's parallel loops
 * and (in pcl_sgsoft_train) LibTorch's training threads at \a threads (0: no cap). The network's
 * forward pass runs on the thread that calls describe(): describe shapes from several threads
 * to use more cores. Call it before training starts: LibTorch's thread count is set then. */
void
setThreadLimit (int threads);

/** \brief The threads pcl_sgsoft uses: the cap, or the cores this process may run on. */
int
threadLimit ();

} // namespace sgsoft
} // namespace pcl
