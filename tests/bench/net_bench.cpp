// The token comparison's time against where the guess first differs (net/access.h): a first-byte and a last-byte
// mismatch should take the same time. A benchmark, not a test: timing on a shared machine is noise to assert on.
#include <benchmark/benchmark.h>

#include <string>

#include "net/access.h"

namespace {

// Argument: the index of the only differing byte in a 4096-byte guess.
void BM_ConstantTimeEqual(benchmark::State& state) {
  const std::string token(4096, 'a');
  std::string guess = token;
  guess[static_cast<std::size_t>(state.range(0))] = 'b';
  for (auto _ : state) benchmark::DoNotOptimize(smc::net::constant_time_equal(token, guess));
}
BENCHMARK(BM_ConstantTimeEqual)->Arg(0)->Arg(2048)->Arg(4095);

}  // namespace

BENCHMARK_MAIN();
