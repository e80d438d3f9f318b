// The benchmarks run under the same memory policy as the program they
// measure (see app/base/memory_policy.hpp), baselines included.
#include <benchmark/benchmark.h>

#include "memory_policy.hpp"

int main(int argc, char** argv) {
  app::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
