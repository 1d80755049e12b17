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

/** \brief Caps the threads of the network, the descriptor searches and the solvers at
 * \a threads (0: no cap). Call it before the first model is created or loaded: the network's
 * thread count is set then. */
void
setThreadLimit (int threads);

/** \brief The threads pcl_sgsoft uses: the cap, or the cores this process may run on. */
int
threadLimit ();

} // namespace sgsoft
} // namespace pcl
