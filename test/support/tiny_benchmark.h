// A generated benchmark folder in the FAUST_r layout: permuted, scaled and moved copies of one sphere.
#pragma once

#include <string>

namespace sgsoft_test {

/** Writes DIR/vtx_5k/blobK.off and DIR/vtx_5k/corres/blobK{.vts,.sym.vts} for K < shapes.
 * Vertex i of the canonical sphere is vertex perm_K[i] of shape K; the mirror map reflects x. */
void
writeTinyBenchmark (const std::string& dir, int shapes = 3, int vertices = 400);

} // namespace sgsoft_test
