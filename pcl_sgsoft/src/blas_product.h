// One matrix product, C = A B^T on row-major floats, through the system's BLAS loaded on first use.
#pragma once

namespace pcl {
namespace sgsoft {

/** \a out (rows x cols) = \a a (rows x depth) times the transpose of \a b (cols x depth), all
 * row-major. The BLAS behind Debian's alternatives (OpenBLAS) is opened on the first call, with
 * one BLAS thread: callers run independent products on threads of their own. Linked at start-up
 * instead, OpenBLAS would add its start-up to every program, and its idle workers spin for about
 * 0.1 s of a core after each call, beside the library's own threads. Without a loadable BLAS,
 * Eigen's product does the same (several times slower). Thread-safe. */
void
productWithTransposed (const float* a, int rows, const float* b, int cols, int depth, float* out);

/** Opens the BLAS now rather than at the first product (about 5 ms): for a caller that knows
 * products will follow and has time to spare, such as a model loaded beside a shape file. */
void
openBlas ();

} // namespace sgsoft
} // namespace pcl
