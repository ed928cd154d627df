// Mechanism benchmarks: six-bar poses per second in closed form and in the general solver, and
// warm-started position solves per second for the synthetic seven-bar ring of N = 8 and 48 loops.
#include <benchmark/benchmark.h>

#include "mechanism/kinematic_ring_example.h"
#include "mechanism/kinematic_solver.h"
#include "mechanism/seven_bar_ring.h"
#include "mechanism/six_bar.h"
#include "mechanism/six_bar_model.h"

namespace unfurl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// a drive value that sweeps [lo, hi] back and forth in `steps` frames a sweep
class PingPong {
 public:
  PingPong(double lo, double hi, int steps) : lo_(lo), hi_(hi), step_((hi - lo) / steps), value_(lo) {}
  double Next() {
    value_ += step_;
    if (value_ > hi_ || value_ < lo_) {
      step_ = -step_;
      value_ += 2 * step_;
    }
    return value_;
  }

 private:
  double lo_, hi_, step_, value_;
};

void BM_SixBarClosedForm(benchmark::State& state) {
  const SixBarGeometry geometry;
  PingPong drive(0.0, 72 * kDeg, 160);
  for (auto _ : state) {
    SixBarSolution solution = SolveSixBar(geometry, drive.Next());
    benchmark::DoNotOptimize(solution.pose.p5_mm);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SixBarClosedForm);

void SixBarGeneral(benchmark::State& state, bool rates) {
  const SixBarGeometry geometry;
  const SixBarModel six_bar = BuildSixBarModel(geometry, SolveSixBar(geometry, 0.0).pose, SixBarDriver::kTheta1,
                                               DriverProfile{0.0, 0.0, 0.0, 0.0});
  KinematicSolver solver(six_bar.model);
  KinematicState q = solver.InitialState();
  solver.SolvePosition(0.0, &q);
  PingPong drive(0.0, 72 * kDeg, 160);  // the thesis's run, 0.45 deg a frame
  int failures = 0;
  for (auto _ : state) {
    solver.SetDriverProfile(0, DriverProfile{drive.Next(), 9 * kDeg, 0.0, 0.0});
    const SolveResult result = rates ? solver.Solve(0.0, &q) : solver.SolvePosition(0.0, &q);
    failures += result.ok() ? 0 : 1;
    benchmark::DoNotOptimize(q.p_WB_mm.data());
  }
  state.counters["failures"] = failures;
  state.SetItemsProcessed(state.iterations());
}
void BM_SixBarGeneralPosition(benchmark::State& state) { SixBarGeneral(state, false); }
void BM_SixBarGeneralPositionVelocityAcceleration(benchmark::State& state) { SixBarGeneral(state, true); }
BENCHMARK(BM_SixBarGeneralPosition);
BENCHMARK(BM_SixBarGeneralPositionVelocityAcceleration);

// state.range(0): ribs; range(1): 1 to reuse factorisations (simplified Newton), 0 for full Newton;
// range(2): 1 to solve velocities and accelerations too
void BM_Ring(benchmark::State& state) {
  RingExampleGeometry geometry;
  geometry.ribs = static_cast<int>(state.range(0));
  const RingExample ring = BuildRingExample(geometry, DriverProfile{});
  SolverOptions options;
  options.reuse_factorization = state.range(1) != 0;
  KinematicSolver solver(ring.model, options);
  KinematicState q = solver.InitialState();
  // the first solve analyses the Jacobian (rank-revealing sparse QR, once per model): not timed
  solver.SolvePosition(0.0, &q);
  // rib 0 sweeps 0.8 rad (elevation 1.1 to 0.3 rad) in 160 frames, 0.29 deg a frame
  PingPong drive(-0.5, 0.3, 160);
  int failures = 0, iterations = 0;
  for (auto _ : state) {
    solver.SetDriverProfile(0, DriverProfile{drive.Next(), 0.1, 0.0, 0.0});
    const SolveResult result = state.range(2) ? solver.Solve(0.0, &q) : solver.SolvePosition(0.0, &q);
    failures += result.ok() ? 0 : 1;
    iterations += result.iterations;
    benchmark::DoNotOptimize(q.p_WB_mm.data());
  }
  state.counters["failures"] = failures;
  state.counters["newton_its"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["coordinates"] = solver.equations().coordinates();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Ring)
    ->ArgNames({"ribs", "reuse", "rates"})
    ->Args({8, 1, 0})
    ->Args({8, 0, 0})
    ->Args({8, 1, 1})
    ->Args({48, 1, 0})
    ->Args({48, 0, 0})
    ->Args({48, 1, 1})
    ->Unit(benchmark::kMicrosecond);

// The thesis's seven-bar ring itself (seven_bar_ring.h): N loops of U-P-U legs between N ribs,
// rib 0's hinge driven from stowed (76.683 deg) to deployed (0.5715 deg) and back in 160 frames,
// each solve warm-started from the last frame's solution.
void BM_SevenBarRing(benchmark::State& state) {
  SevenBarParams params;
  params.ribs = static_cast<int>(state.range(0));
  KinematicSolver solver(BuildSevenBarRing(params));
  KinematicState q = solver.InitialState();
  const DriverIndex drive_index = solver.model().FindDriver("rib0_angle");
  solver.SetDriverProfile(drive_index, DriverProfile{params.stowed_deg * kDeg, 0.0, 0.0, 0.0});
  solver.SolvePosition(0.0, &q);  // the once-per-model rank analysis: not timed
  PingPong drive(params.deployed_deg * kDeg, params.stowed_deg * kDeg, 160);
  int failures = 0;
  for (auto _ : state) {
    solver.SetDriverProfile(drive_index, DriverProfile{drive.Next(), 0.0, 0.0, 0.0});
    const SolveResult result = state.range(1) ? solver.Solve(0.0, &q) : solver.SolvePosition(0.0, &q);
    failures += result.ok() ? 0 : 1;
    benchmark::DoNotOptimize(q.p_WB_mm.data());
  }
  state.counters["failures"] = failures;
  state.counters["coordinates"] = solver.equations().coordinates();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SevenBarRing)
    ->ArgNames({"ribs", "rates"})
    ->Args({8, 0})
    ->Args({8, 1})
    ->Args({48, 0})
    ->Args({48, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unfurl

BENCHMARK_MAIN();
