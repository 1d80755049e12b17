// Heat-method factorisation and per-source solve against vertex count, and FPS + grouping at G = 256.
//   build/bench/bench_geodesics [--benchmark_filter=...]
#include "../test/support/test_shapes.h"

#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>
#include <pcl_sgsoft/geodesics/grouping.h>
#include <pcl_sgsoft/geodesics/heat_method.h>

#include <benchmark/benchmark.h>

#include <map>

using namespace pcl::sgsoft;

namespace {

const Surface&
sphere (int n)
{
  static std::map<int, Surface> cache;
  auto it = cache.find (n);
  if (it == cache.end ())
    it = cache.emplace (n, sgsoft_test::makeSphere (n)).first;
  return it->second;
}

void
HeatFactorisation (benchmark::State& state)
{
  const Surface& s = sphere (static_cast<int> (state.range (0)));
  for (auto _ : state)
  {
    HeatMethodGeodesics heat (s);
    benchmark::DoNotOptimize (&heat);
  }
  state.counters["vertices"] = s.numVertices ();
}

void
HeatSolvePerSource (benchmark::State& state)
{
  const Surface& s = sphere (static_cast<int> (state.range (0)));
  const HeatMethodGeodesics heat (s);
  int source = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize (heat.distancesFrom (source++ % s.numVertices ()));
  state.counters["vertices"] = s.numVertices ();
}

void
FarthestPointSamplingAndGrouping (benchmark::State& state)
{
  const Surface& s = sphere (static_cast<int> (state.range (0)));
  const HeatMethodGeodesics heat (s);
  for (auto _ : state)
  {
    const auto fps = farthestPointSampling (heat, 256);
    benchmark::DoNotOptimize (groupVertices (fps.distances, 32));
    benchmark::DoNotOptimize (ungroupingWeights (fps.distances, 3));
  }
}

} // namespace

BENCHMARK (HeatFactorisation)->Arg (1000)->Arg (5000)->Arg (20000)->Arg (60000)->Unit (benchmark::kMillisecond);
BENCHMARK (HeatSolvePerSource)->Arg (1000)->Arg (5000)->Arg (20000)->Arg (60000)->Unit (benchmark::kMillisecond);
BENCHMARK (FarthestPointSamplingAndGrouping)->Arg (5000)->Unit (benchmark::kMillisecond);
BENCHMARK_MAIN ();
