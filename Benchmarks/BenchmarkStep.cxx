// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkStep: the cost of one simulation step (MeshSimulation::advance: advect, maintain,
// coarsen every 10 steps, check) per 1000 curved triangles, from 1e3 to 1e6 triangles, in
// two shapes of problem:
// - Cells: a grid of Evans-Fung red blood cells (about 250 triangles each) in a shear flow
//   (rows slide past each other, every cell is strained by 1% per step);
// - Disc: one large disc in the same shear.
// and the memory the mesh holds per triangle (live heap bytes counted by CountedHeap's
// operator new, after the mesh is built; and the peak during the steps, per triangle). The
// meshes keep their size (see stepSettings), and the timed steps include one coarsening
// step.
//
// Counters: triangles, ms_per_1000_triangles (amortized over a coarsening period),
// coarsening_step_ms_per_1000_triangles, bytes_per_triangle, peak_bytes_per_triangle,
// held_bytes_per_triangle (the simulation between steps), released_bytes_per_triangle
// (the same after MeshSimulation::releaseStepMemory), threads, vcpu (where the
// calling thread ran, see benchmarkSteps). BEZMESH_BENCH_QUICK=1 skips the 1e6 sizes.
//
// BM_ThreadSpeedup: the thread target (2 threads over 1, many objects) and what this
// machine gives two threads for this very work, whatever our code does, measured in the
// same rounds, at 1e3 to 1e6 triangles of cells (in the caches, in the last-level cache,
// beyond it). A virtual machine's two vCPUs need not run like two equal cores: one may run
// the same 1-thread step markedly slower than the other at times and alike at others, and
// each one's speed may drift over minutes, even between the repetitions of one benchmark
// (Benchmarks/RESULTS.md). Each round steps the cells on 1 thread alone on
// each vCPU in turn, then two copies at once, one pinned to each vCPU, then one simulation
// on 2 threads (the caller on the vCPU that was faster alone, the worker on the other),
// every one a fresh simulation making the same steps. Counters (medians of the rounds):
// - two_threads_speedup: the steps per second of the 2-thread simulation over those of the
//   faster vCPU alone: the thread target, from runs seconds apart;
// - two_copies_speedup: the steps per second of both copies together over those of the
//   faster vCPU alone, the most that 2 threads can give over 1 here;
// - share_of_machine: two_threads_speedup over two_copies_speedup, round by round;
// - alone_faster_ms, alone_slower_ms, together_ms, two_threads_ms: ms per step.
// BEZMESH_BENCH_QUICK=1 skips 1e6.
//
// BM_StepVortex: strong deformation. LeVeque's reversed single vortex (period T = 8) winds
// a disc of radius 0.15 at (0.5, 0.75) into a spiral until T/2 and back by T, as
// Examples/ReversedVortex runs it (N = 24, H = 0.01, DT = 0.01, default maintenance); the
// mesh grows with the spiral and coarsening thins it again. The whole period, 800 steps
// from the same meshed disc, in two flows: /builtin, the kernel's ReversedVortexField;
// /formula, the same velocity as the formula flow of the filters and of bezmesh --flow
// formula (vtkBezmeshFlow's FORMULA, the expressions compiled with ExprTk and evaluated
// stage by stage over the batch; measured when the program is built with the VTK module,
// skipped otherwise). The formulas follow the
// built-in's order of operations, so that both flows give the same velocities, bit for bit,
// and make the same steps (counter triangle_steps). Counters: ms_per_1000_triangles (the
// run's time over its triangle-steps), cpu_ms_per_1000_triangles (the same in the calling
// thread's CPU time, which time lost to other processes on a shared machine does not
// inflate), triangles (the mean after a step), peak_triangles, triangle_steps, vcpu. One
// thread: the disc is one object.
#include "CountedHeap.h"
#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"
#include "Simulation/VelocityField.h"

#if BEZMESH_BENCH_HAVE_FORMULA
#include "vtkBezmeshFlow.h"
#include "vtkBezmeshFlowTypes.h"
#endif

#include <benchmark/benchmark.h>

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace
{
using namespace bezmesh;

constexpr double CellSpacing = 10.0;   // um; a cell is 7.8 um wide and 2.6 um thick
constexpr double CellMaxSize = 0.55;   // about 250 triangles per cell
constexpr double StrainPerStep = 0.01; // shear rate x dt

CurvedMesh triangulated(const Boundary& boundary, double maxSize)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  // The default budgets (1e6) are for one call of a pipeline, not for a 1e6-triangle disc.
  settings.refinement.maxInsertions = 20000000;
  settings.refinement.maxIterations = 20000000;
  TriangulationResult result = triangulate(boundary, settings);
  if (!result.status.isOk())
  {
    throw std::runtime_error("triangulation failed: " + result.status.message());
  }
  return std::move(result.mesh);
}

CurvedMesh oneCell()
{
  RedBloodCellFit fit = redBloodCell();
  if (!fit.status.isOk())
  {
    throw std::runtime_error("red blood cell fit failed: " + fit.status.message());
  }
  return triangulated(Boundary{ BoundaryLoop{ { *fit.spline } } }, CellMaxSize);
}

// copies x copies... of one meshed cell on a grid centred at the origin, as one mesh with
// one loop and one object per cell (what triangulating the grid of loops would give, up to
// numbering, without meshing every cell again).
CurvedMesh cellGrid(const CurvedMesh& cell, int cells)
{
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(cells))));
  const int rows = (cells + columns - 1) / columns;
  const MeshInput one = canonicalMeshInput(cell);
  MeshInput grid;
  for (int k = 0; k < cells; ++k)
  {
    const Point2 offset((k % columns - 0.5 * (columns - 1)) * CellSpacing,
      (k / columns - 0.5 * (rows - 1)) * CellSpacing);
    MeshInput moved = one;
    for (Point2& p : moved.vertices)
    {
      p += offset;
    }
    for (std::array<Point2, 3>& controls : moved.edgeControlPoints)
    {
      for (Point2& c : controls)
      {
        c += offset;
      }
    }
    moved.objectIds.assign(moved.triangles.size(), k);
    appendMeshInput(grid, moved, { k });
  }
  return CurvedMesh::fromTriangles(grid);
}

// The size bound that gives a disc of radius 1 about `triangles` triangles (an
// equilateral-ish mesh of edge h has about 2 pi / (sqrt(3) h^2) triangles in the unit
// disc; Delaunay refinement's edges are shorter than its bound).
double discMaxSize(int triangles)
{
  return std::sqrt(2.0 * 3.14159265358979323846 / (std::sqrt(3.0) * triangles)) * 2.1;
}

CurvedMesh largeDisc(int triangles)
{
  const double h = discMaxSize(triangles);
  const int controlPoints = std::max(12, static_cast<int>(2.0 * 3.14159265358979323846 / h / 2.0));
  return triangulated(
    Boundary{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, controlPoints) } } }, h);
}

bool quick()
{
  const char* value = std::getenv("BEZMESH_BENCH_QUICK");
  return value && std::string(value) == "1";
}

// Ends the benchmark as skipped, with why (its loop run empty, as the library wants).
void skip(benchmark::State& state, const char* why)
{
  state.SkipWithError(why);
  for (auto _ : state)
  {
  }
}

// Whether the benchmark of `triangles` is skipped by BEZMESH_BENCH_QUICK=1 (the 1e6 sizes);
// if so, it is ended as skipped.
bool skippedWhenQuick(benchmark::State& state, int triangles)
{
  if (!quick() || triangles < 1000000)
  {
    return false;
  }
  skip(state, "skipped (BEZMESH_BENCH_QUICK=1)");
  return true;
}

// The mesh keeps its size: maintenance refines to the triangulator's bound and coarsening
// spaces by the mesh's own edges, at most half that bound (coarsenMesh's cap), so it removes
// only where the flow has packed vertices (with the default grading, coarsening would thin
// a uniform mesh of 1e4 triangles to a graded one of 1e3 in its first pass).
SimulationSettings stepSettings(double dt, int threads, double maxSize)
{
  SimulationSettings settings;
  settings.dt = dt;
  settings.parallelFor = threads > 1 ? threadedFor(threads) : ParallelFor();
  settings.maintenance.maxSize = maxSize;
  settings.maintenance.coarsening.grading = 0.0;
  return settings;
}

// Per triangle: the heap the mesh holds, the peak of one step, what the simulation holds
// between steps (its mesh, fields and the storage it keeps for the next step) and what it
// holds once that storage is released (releaseStepMemory), from `baseline`, the live
// bytes before the mesh was built. Two untimed steps (the bookkeeping of every allocation
// would slow timed ones): the first measured, the second to take the storage back.
void measureMemory(benchmark::State& state, MeshSimulation& simulation,
  const VelocityField& field, long long meshBytes, long long baseline)
{
  const double triangles = simulation.mesh().triangleCount();
  const long long before = heap::liveBytes();
  heap::resetPeak();
  simulation.advance(field);
  const double stepped = simulation.mesh().triangleCount();
  state.counters["bytes_per_triangle"] = static_cast<double>(meshBytes) / triangles;
  state.counters["peak_bytes_per_triangle"] =
    static_cast<double>(heap::peakBytes() - before + meshBytes) / triangles;
  state.counters["held_bytes_per_triangle"] = static_cast<double>(heap::liveBytes() - baseline) / stepped;
  simulation.releaseStepMemory();
  state.counters["released_bytes_per_triangle"] =
    static_cast<double>(heap::liveBytes() - baseline) / stepped;
  simulation.advance(field);
}

// Times `simulation`'s steps: the cost of a step amortized over a coarsening period (one
// coarsening step and coarsenEvery - 1 plain ones, each kind's mean time), per 1000
// triangles, and the coarsening step's own cost.
void timeSteps(benchmark::State& state, MeshSimulation& simulation, const VelocityField& field)
{
  const int threads = static_cast<int>(state.range(1));
  double plainSeconds = 0.0;
  double coarseningSeconds = 0.0;
  int plainSteps = 0;
  int coarseningSteps = 0;
  long long triangleSteps = 0;
  heap::setCounting(false);
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    const StepReport report = simulation.advance(field);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!report.status.isOk())
    {
      state.SkipWithError(("step failed: " + report.status.message()).c_str());
      break;
    }
    (report.coarsened ? coarseningSeconds : plainSeconds) += seconds;
    ++(report.coarsened ? coarseningSteps : plainSteps);
    triangleSteps += simulation.mesh().triangleCount();
  }
  heap::setCounting(true);
  const double steps = static_cast<double>(std::max(1, plainSteps + coarseningSteps));
  const double thousands = triangleSteps / steps / 1e3;
  const int every = simulation.settings().coarsenEvery;
  const double plain = plainSeconds / std::max(1, plainSteps);
  double amortized = plain;
  if (coarseningSteps > 0 && every > 0)
  {
    const double coarsening = coarseningSeconds / coarseningSteps;
    amortized = (plain * (every - 1) + coarsening) / every;
    state.counters["coarsening_step_ms_per_1000_triangles"] = 1e3 * coarsening / thousands;
  }
  state.counters["triangles"] = thousands * 1e3;
  state.counters["threads"] = threads;
  state.counters["ms_per_1000_triangles"] = 1e3 * amortized / thousands;
}

// One red blood cell, meshed once for every benchmark.
const CurvedMesh& meshedCell()
{
  static const CurvedMesh cell = oneCell();
  return cell;
}

// A grid of cells of about `target` triangles in all (at least one cell).
CurvedMesh cellsOf(int target)
{
  const CurvedMesh& cell = meshedCell();
  return cellGrid(cell, std::max(1, static_cast<int>(std::lround(target / double(cell.triangleCount())))));
}

// The grid of four cells (about 1e3 triangles) that fastestCpuNow steps.
const CurvedMesh& fourCells()
{
  static const CurvedMesh cells = cellsOf(1000);
  return cells;
}

// --- What the machine gives two threads ---------------------------------------------------

// The vCPUs this process may run on (its affinity at start).
std::vector<int> usableCpus()
{
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
  {
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    {
      if (CPU_ISSET(cpu, &set))
      {
        cpus.push_back(cpu);
      }
    }
  }
  return cpus;
}

// The calling thread pinned to vCPU `cpu` (or, with allBut, to every usable vCPU but
// that one) while this lives, then given back its former set. Threads started meanwhile
// keep the pinned set.
class PinnedToCpu
{
public:
  explicit PinnedToCpu(int cpu, bool allBut = false)
  {
    CPU_ZERO(&this->Before);
    if (sched_getaffinity(0, sizeof(this->Before), &this->Before) != 0)
    {
      throw std::runtime_error("cannot read this thread's vCPUs");
    }
    cpu_set_t set;
    CPU_ZERO(&set);
    if (allBut)
    {
      set = this->Before;
      CPU_CLR(cpu, &set);
    }
    else
    {
      CPU_SET(cpu, &set);
    }
    if (CPU_COUNT(&set) == 0 || sched_setaffinity(0, sizeof(set), &set) != 0)
    {
      throw std::runtime_error("cannot pin a thread to vCPU " + std::string(allBut ? "all but " : "") +
        std::to_string(cpu));
    }
  }
  ~PinnedToCpu() { sched_setaffinity(0, sizeof(this->Before), &this->Before); }
  PinnedToCpu(const PinnedToCpu&) = delete;
  PinnedToCpu& operator=(const PinnedToCpu&) = delete;

private:
  cpu_set_t Before;
};

// stepSettings, its workers started on the vCPUs other than `cpu`, then `pin` holding the
// calling thread on `cpu` (nothing pinned when cpu < 0).
SimulationSettings pinnedStepSettings(
  int cpu, std::optional<PinnedToCpu>& pin, double dt, int threads, double maxSize)
{
  if (cpu >= 0)
  {
    pin.emplace(cpu, true); // the workers start on the other vCPUs
  }
  SimulationSettings settings = stepSettings(dt, threads, maxSize);
  if (cpu >= 0)
  {
    pin.emplace(cpu); // the caller alone on its vCPU
  }
  return settings;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// Seconds per step of a fresh simulation of `cells` on `threads` threads, the caller on
// vCPU `cpu` and the workers on the others, over `steps` steps after one untimed, as
// benchmarkSteps times them. The timed steps start once `copies` simulations have counted
// themselves `ready`, and each copy steps on until all have counted themselves done
// (`ready` again).
double timedCopy(const CurvedMesh& cells, int cpu, std::atomic<int>& ready, int copies, int steps,
  int threads = 1)
{
  const double dt = 0.1;
  std::optional<PinnedToCpu> pin;
  const SimulationSettings settings = pinnedStepSettings(cpu, pin, dt, threads, CellMaxSize);
  const ShearField field(StrainPerStep / dt);
  MeshSimulation simulation(cells, settings);
  simulation.advance(field);
  ++ready;
  while (ready.load() < copies)
  {
  }
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i)
  {
    const StepReport report = simulation.advance(field);
    if (!report.status.isOk())
    {
      throw std::runtime_error("step failed: " + report.status.message());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // On, untimed, until every copy is done: the last timed steps of the slower copy must
  // not run alone.
  ++ready;
  while (ready.load() < 2 * copies && simulation.advance(field).status.isOk())
  {
  }
  return seconds / steps;
}

// One round of BM_ThreadSpeedup: seconds per step alone on vCPU a, alone on b, of each
// copy when both run at once, then on 2 threads.
struct CopiesRound
{
  double alone[2] = { 0.0, 0.0 };
  double together[2] = { 0.0, 0.0 };
  double twoThreads = 0.0;
  double fastestAlone() const { return std::min(this->alone[0], this->alone[1]); }
  double twoCopiesSpeedup() const
  {
    return this->fastestAlone() * (1.0 / this->together[0] + 1.0 / this->together[1]);
  }
  double twoThreadsSpeedup() const { return this->fastestAlone() / this->twoThreads; }
};

// The alone and together times of a round.
CopiesRound twoCopiesRound(const CurvedMesh& cells, int a, int b, int steps)
{
  CopiesRound round;
  for (int k = 0; k < 2; ++k)
  {
    std::atomic<int> ready{ 0 };
    round.alone[k] = timedCopy(cells, k == 0 ? a : b, ready, 1, steps);
  }
  std::atomic<int> ready{ 0 };
  std::exception_ptr failure;
  std::thread other(
    [&]
    {
      try
      {
        round.together[1] = timedCopy(cells, b, ready, 2, steps);
      }
      catch (...)
      {
        failure = std::current_exception();
        ready += 2; // the other copy must not wait for this one
      }
    });
  try
  {
    round.together[0] = timedCopy(cells, a, ready, 2, steps);
  }
  catch (...)
  {
    ready += 2;
    other.join();
    throw;
  }
  other.join();
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  return round;
}

// A whole round: the copies, then 2 threads with the caller on the vCPU faster alone.
CopiesRound copiesRound(const CurvedMesh& cells, int a, int b, int steps)
{
  CopiesRound round = twoCopiesRound(cells, a, b, steps);
  std::atomic<int> ready{ 0 };
  round.twoThreads = timedCopy(cells, round.alone[0] <= round.alone[1] ? a : b, ready, 1, steps, 2);
  return round;
}

// The vCPU on which the 1e3-triangle cells step fastest alone now (10 steps on each), or
// -1 with fewer than two vCPUs.
int fastestCpuNow()
{
  const std::vector<int> cpus = usableCpus();
  if (cpus.size() < 2)
  {
    return -1;
  }
  const CurvedMesh& cells = fourCells();
  int fastest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (const int cpu : cpus)
  {
    std::atomic<int> ready{ 0 };
    const double seconds = timedCopy(cells, cpu, ready, 1, 10);
    if (seconds < best)
    {
      best = seconds;
      fastest = cpu;
    }
  }
  return fastest;
}

// Builds the simulation (mesh bytes counted), steps it three times untimed (the first
// steps of a fresh triangulation are maintenance's busiest; the second measures the peak
// and the held memory, the third follows the memory's release), then
// times steps. The step count starts so that the last timed step coarsens: 3 timed steps
// at 1e6 triangles include one, as 20 do at every size. The calling thread is pinned to
// the vCPU that is fastest now (counter vcpu), the workers of 2 threads to the others:
// otherwise a run takes the speed of whichever vCPU it lands on, and a worker left free
// can be woken onto the caller's vCPU and start its share late.
template <typename MakeMesh>
void benchmarkSteps(
  benchmark::State& state, MakeMesh makeMesh, double maxSize, double rate, double dt)
{
  const int target = static_cast<int>(state.range(0));
  if (skippedWhenQuick(state, target))
  {
    return;
  }
  const ShearField field(rate);
  try
  {
    const int cpu = fastestCpuNow();
    const long long before = heap::liveBytes();
    std::optional<PinnedToCpu> pin;
    const SimulationSettings settings =
      pinnedStepSettings(cpu, pin, dt, static_cast<int>(state.range(1)), maxSize);
    if (cpu >= 0)
    {
      state.counters["vcpu"] = cpu;
    }
    const int untimed = 3;
    const int timed = static_cast<int>(state.max_iterations);
    const int every = settings.coarsenEvery;
    // Step k coarsens when (k + 1) % every == 0; the last timed step is untimed + timed - 1.
    const int first = ((every - (untimed + timed) % every) % every);
    MeshSimulation simulation(makeMesh(target), settings, 0.0, first);
    const long long meshBytes = heap::liveBytes() - before;
    simulation.advance(field);
    measureMemory(state, simulation, field, meshBytes, before);
    timeSteps(state, simulation, field);
  }
  catch (const std::exception& error)
  {
    state.SkipWithError(error.what());
  }
}

void BM_StepCells(benchmark::State& state)
{
  const double dt = 0.1;
  benchmarkSteps(state, cellsOf, CellMaxSize, StrainPerStep / dt, dt);
}

void BM_StepDisc(benchmark::State& state)
{
  const double dt = 0.01;
  benchmarkSteps(state, largeDisc, discMaxSize(static_cast<int>(state.range(0))), StrainPerStep / dt, dt);
}

void BM_ThreadSpeedup(benchmark::State& state)
{
  const std::vector<int> cpus = usableCpus();
  if (cpus.size() < 2)
  {
    skip(state, "needs two vCPUs");
    return;
  }
  const int target = static_cast<int>(state.range(0));
  if (skippedWhenQuick(state, target))
  {
    return;
  }
  std::vector<double> threads, copies, shares, faster, slower, together, twoThreads;
  heap::setCounting(false); // two threads counting allocations would slow each other
  try
  {
    const CurvedMesh cells = cellsOf(target);
    const int steps = target >= 1000000 ? 2 : target >= 100000 ? 5 : 20;
    for (auto _ : state)
    {
      const CopiesRound round = copiesRound(cells, cpus[0], cpus[1], steps);
      threads.push_back(round.twoThreadsSpeedup());
      copies.push_back(round.twoCopiesSpeedup());
      shares.push_back(round.twoThreadsSpeedup() / round.twoCopiesSpeedup());
      faster.push_back(1e3 * round.fastestAlone());
      slower.push_back(1e3 * std::max(round.alone[0], round.alone[1]));
      together.push_back(1e3 * 0.5 * (round.together[0] + round.together[1]));
      twoThreads.push_back(1e3 * round.twoThreads);
    }
  }
  catch (const std::exception& error)
  {
    heap::setCounting(true);
    state.SkipWithError(error.what());
    return;
  }
  heap::setCounting(true);
  state.counters["two_threads_speedup"] = median(threads);
  state.counters["two_copies_speedup"] = median(copies);
  state.counters["share_of_machine"] = median(shares);
  state.counters["alone_faster_ms"] = median(faster);
  state.counters["alone_slower_ms"] = median(slower);
  state.counters["together_ms"] = median(together);
  state.counters["two_threads_ms"] = median(twoThreads);
}

// --- Strong deformation: the reversed vortex ---------------------------------------------

constexpr double VortexPeriod = 8.0;
constexpr int VortexControlPoints = 24; // de Boor points of the disc's circle
constexpr double VortexMaxSize = 0.01;
constexpr double VortexDt = 0.01;
constexpr int VortexSteps = 800; // T / DT: from the disc to the spiral and back

SimulationSettings vortexSettings()
{
  SimulationSettings settings;
  settings.dt = VortexDt;
  settings.maintenance.maxSize = VortexMaxSize;
  return settings;
}

// The disc at t = 0, meshed once for both flows as Examples/ReversedVortex meshes it.
const CurvedMesh& vortexDisc()
{
  static const CurvedMesh disc = []
  {
    TriangulationSettings triangulation;
    triangulation.refinement.maxSize = VortexMaxSize;
    triangulation.refinement.minAngle = vortexSettings().maintenance.minAngle;
    TriangulationResult result = triangulate(
      Boundary{ BoundaryLoop{ { circleSpline(Point2(0.5, 0.75), 0.15, VortexControlPoints) } } },
      triangulation);
    if (!result.status.isOk())
    {
      throw std::runtime_error("vortex disc: " + result.status.message());
    }
    return std::move(result.mesh);
  }();
  return disc;
}

// The reversed vortex as the formula flow, or nullptr with why in `error`. The built-in
// computes u = sx sx sin(2 pi y) c, v = -sin(2 pi x) sy sy c, with sx = sin(pi x),
// sy = sin(pi y), c = cos(pi t / T), left to right; the formulas are written in that order.
std::unique_ptr<VelocityField> vortexFormulaField(std::string& error)
{
#if BEZMESH_BENCH_HAVE_FORMULA
  static_assert(VortexPeriod == 8.0, "the formulas divide t by the period, 8");
  const std::string pi = "3.141592653589793";
  const std::string c = "cos(" + pi + "*t/8)";
  vtkBezmeshFlow::Parameters parameters;
  parameters.FlowType = vtkBezmeshFlowTypes::FORMULA;
  parameters.UFormula = "sin(" + pi + "*x)*sin(" + pi + "*x)*sin(2*" + pi + "*y)*" + c;
  parameters.VFormula = "-sin(2*" + pi + "*x)*sin(" + pi + "*y)*sin(" + pi + "*y)*" + c;
  return vtkBezmeshFlow::CreateField(parameters, nullptr, error);
#else
  error = "the formula flow needs the VTK module (configure with BEZMESH_WITH_VTK=ON)";
  return nullptr;
#endif
}

// CPU seconds the calling thread has used.
double threadCpuSeconds()
{
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Steps the meshed disc through the whole period in `field`, every step timed, on the vCPU
// that is fastest now.
void benchmarkVortex(benchmark::State& state, const VelocityField& field)
{
  const int cpu = fastestCpuNow();
  std::optional<PinnedToCpu> pin;
  if (cpu >= 0)
  {
    pin.emplace(cpu);
    state.counters["vcpu"] = cpu;
  }
  MeshSimulation simulation(vortexDisc(), vortexSettings());
  double seconds = 0.0;
  double cpuSeconds = 0.0;
  long long triangleSteps = 0;
  int peak = 0;
  int steps = 0;
  heap::setCounting(false);
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadCpuSeconds();
    const StepReport report = simulation.advance(field);
    cpuSeconds += threadCpuSeconds() - cpuStart;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!report.status.isOk())
    {
      state.SkipWithError(("step failed: " + report.status.message()).c_str());
      break;
    }
    const int triangles = simulation.mesh().triangleCount();
    triangleSteps += triangles;
    peak = std::max(peak, triangles);
    ++steps;
  }
  heap::setCounting(true);
  if (steps == 0)
  {
    return;
  }
  state.counters["ms_per_1000_triangles"] = 1e3 * seconds / (triangleSteps / 1e3);
  state.counters["cpu_ms_per_1000_triangles"] = 1e3 * cpuSeconds / (triangleSteps / 1e3);
  state.counters["triangles"] = static_cast<double>(triangleSteps) / steps;
  state.counters["peak_triangles"] = peak;
  state.counters["triangle_steps"] = static_cast<double>(triangleSteps);
}

void BM_StepVortexBuiltin(benchmark::State& state)
{
  try
  {
    benchmarkVortex(state, ReversedVortexField(VortexPeriod));
  }
  catch (const std::exception& error)
  {
    state.SkipWithError(error.what());
  }
}

void BM_StepVortexFormula(benchmark::State& state)
{
  std::string error;
  const std::unique_ptr<VelocityField> field = vortexFormulaField(error);
  if (!field)
  {
    skip(state, error.c_str());
    return;
  }
  try
  {
    benchmarkVortex(state, *field);
  }
  catch (const std::exception& failure)
  {
    state.SkipWithError(failure.what());
  }
}

void registerVortex(const char* name, void (*function)(benchmark::State&))
{
  benchmark::RegisterBenchmark(name, function)
    ->Iterations(VortexSteps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
}

// Steps timed per size: the shear strains every object by 1% per step, so the count is
// fixed (a steady shear would stretch a disc without end); 3 at 1e6 triangles, where a
// step takes seconds, the last of them a coarsening step (see benchmarkSteps).
int timedSteps(int triangles)
{
  return triangles >= 1000000 ? 3 : 20;
}

const int StepSizes[] = { 1000, 10000, 100000, 1000000 };

// One size, 1 thread then 2 (scripts/run-benchmarks.sh interleaves three repetitions of
// all at random, so that a spell of the machine does not land on one size alone; the thread
// target comes from BM_ThreadSpeedup, whose runs are seconds apart).
void registerSteps(const char* name, void (*function)(benchmark::State&), int n)
{
  for (const int threads : { 1, 2 })
  {
    benchmark::RegisterBenchmark(name, function)
      ->ArgNames({ "triangles", "threads" })
      ->Args({ n, threads })
      ->Iterations(timedSteps(n))
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  }
}

// The thread target and the machine's two copies for the cells of size n. Rounds: 5 at
// 1e3 and 1e4, 3 at 1e5, 1 at 1e6 (a round there lasts seconds; scripts/run-benchmarks.sh
// repeats every benchmark three times and takes the medians).
void registerThreadSpeedup(int n)
{
  benchmark::RegisterBenchmark("BM_ThreadSpeedup", BM_ThreadSpeedup)
    ->ArgNames({ "triangles" })
    ->Arg(n)
    ->Iterations(n >= 1000000 ? 1 : n >= 100000 ? 3 : 5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
}

} // namespace

int main(int argc, char** argv)
{
  for (const int n : StepSizes)
  {
    registerSteps("BM_StepCells", BM_StepCells, n);
    registerThreadSpeedup(n);
  }
  for (const int n : StepSizes)
  {
    registerSteps("BM_StepDisc", BM_StepDisc, n);
  }
  registerVortex("BM_StepVortex/builtin", BM_StepVortexBuiltin);
  registerVortex("BM_StepVortex/formula", BM_StepVortexFormula);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
