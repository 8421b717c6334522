// Benchmarks of the crane simulation (populated with the paper's test maneuver).
#include <benchmark/benchmark.h>
