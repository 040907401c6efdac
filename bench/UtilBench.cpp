#include "util/Random.h"

#include <benchmark/benchmark.h>

static void BM_RngNext(benchmark::State& state) {
    hbf::Rng rng(1);
    for (auto _ : state) benchmark::DoNotOptimize(rng.next());
}
BENCHMARK(BM_RngNext);

static void BM_RngUniform(benchmark::State& state) {
    hbf::Rng rng(1);
    for (auto _ : state) benchmark::DoNotOptimize(rng.uniform(-1.0, 1.0));
}
BENCHMARK(BM_RngUniform);
