// One closed-loop step (predict, plan, act, move, measure, update) on the shipped scenarios.
#include <benchmark/benchmark.h>

#include <string>

#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"

namespace {

// Argument: threads. The run restarts (outside the timing) when the scenario's steps are used up.
void simulation_step(benchmark::State& state, const char* name) {
  const mrtt::Scenario scenario = mrtt::parse_scenario(*mrtt::builtin_scenario(name), name);
  const mrtt::SimulationOptions options{.execution = {.threads = static_cast<int>(state.range(0))}};
  mrtt::Simulator simulator(scenario, options);
  for (auto _ : state) {
    if (simulator.done()) {
      state.PauseTiming();
      simulator = mrtt::Simulator(scenario, options);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(simulator.step().planned_value);
  }
}
BENCHMARK_CAPTURE(simulation_step, paper_limited, "paper-limited")->ArgName("threads")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation_step, large, "large")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
