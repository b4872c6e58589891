// SPDX-License-Identifier: BSD-3-Clause
// Micro-benchmarks of the geometry kernel: the exact predicates, validity
// certification, point location and curved flips. They show where the time of a step can
// go, call by call; the per-step figures are BenchmarkStep's.
//
// Every benchmark reports items/s (calls per second) and ns_per_call; the others add what
// explains the time (walk steps, subdivisions, triangles). BEZMESH_BENCH_QUICK=1 skips the
// largest mesh. Inputs are fixed by seeds, so two runs time the same work.
#include "Geometry/Shapes.h"
#include "Mesh/CurvedMesh.h"
#include "Mesh/PointLocation.h"
#include "Operations/Triangulate.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/TriangleValidity.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace bezmesh;

// Inputs per predicate benchmark: enough that branch predictors cannot learn the answers,
// few enough to stay in L1/L2 cache (the predicates, not memory, are measured).
constexpr std::size_t PredicateInputs = 4096;
// Query points per location benchmark, cycled through.
constexpr std::size_t LocationQueries = 4096;
// Interior edges flipped in turn by the flip benchmark.
constexpr std::size_t FlipEdges = 256;
// Each benchmark runs about this long: the whole program stays well under a minute.
constexpr double MinSeconds = 0.2;
constexpr double Pi = 3.14159265358979323846;

bool quickMode()
{
  const char* value = std::getenv("BEZMESH_BENCH_QUICK");
  return value != nullptr && std::string(value) == "1";
}

// Counters -------------------------------------------------------------------------------

// A rate of calls * 1e-9 per second, inverted: nanoseconds per call. (The console prints
// inverted rates with an "s" suffix; the value, as in the JSON, is in nanoseconds.)
benchmark::Counter nanosecondsPerCall(double calls)
{
  return benchmark::Counter(
    calls * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void reportCalls(benchmark::State& state, std::int64_t callsPerIteration)
{
  const std::int64_t calls = state.iterations() * callsPerIteration;
  state.SetItemsProcessed(calls);
  state.counters["ns_per_call"] = nanosecondsPerCall(static_cast<double>(calls));
}

// A mean over the benchmark's iterations of a quantity summed per iteration.
benchmark::Counter perIteration(double total)
{
  return benchmark::Counter(total, benchmark::Counter::kAvgIterations);
}

// Predicate inputs -----------------------------------------------------------------------

struct PointTriple
{
  Point2 a, b, c;
};

struct PointQuadruple
{
  Point2 a, b, c, d;
};

Point2 randomPoint(std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double x = unit(rng);
  return Point2(x, unit(rng));
}

// Shewchuk's first-stage filters, as in ExactPredicates.cxx: an input they cannot decide
// goes on to the exact (expansion) stages. Near-degenerate inputs are kept only when they
// fail the filter, so that benchmark measures the exact path and nothing else.
constexpr double Epsilon = 0x1p-53;
constexpr double Orient2dFilterBound = (3.0 + 16.0 * Epsilon) * Epsilon;
constexpr double IncircleFilterBound = (10.0 + 96.0 * Epsilon) * Epsilon;

bool orient2dNeedsExactPath(const PointTriple& t)
{
  const double left = (t.a.x() - t.c.x()) * (t.b.y() - t.c.y());
  const double right = (t.a.y() - t.c.y()) * (t.b.x() - t.c.x());
  if ((left > 0.0) != (right > 0.0) || left == 0.0 || right == 0.0)
  {
    return false; // no cancellation: the filter answers at once
  }
  return std::abs(left - right) < Orient2dFilterBound * std::abs(left + right);
}

bool incircleNeedsExactPath(const PointQuadruple& q)
{
  const Point2 a = q.a - q.d, b = q.b - q.d, c = q.c - q.d;
  const double aLift = a.squaredNorm(), bLift = b.squaredNorm(), cLift = c.squaredNorm();
  const double det = aLift * cross(b, c) + bLift * cross(c, a) + cLift * cross(a, b);
  const double permanent = (std::abs(b.x() * c.y()) + std::abs(c.x() * b.y())) * aLift +
    (std::abs(c.x() * a.y()) + std::abs(a.x() * c.y())) * bLift +
    (std::abs(a.x() * b.y()) + std::abs(b.x() * a.y())) * cLift;
  return std::abs(det) <= IncircleFilterBound * permanent;
}

std::vector<PointTriple> randomTriples(std::mt19937_64& rng)
{
  std::vector<PointTriple> triples(PredicateInputs);
  for (PointTriple& t : triples)
  {
    t = { randomPoint(rng), randomPoint(rng), randomPoint(rng) };
  }
  return triples;
}

// c on the line through a and b, up to the rounding of a + s (b - a).
std::vector<PointTriple> nearlyCollinearTriples(std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> along(-0.5, 1.5);
  std::vector<PointTriple> triples;
  while (triples.size() < PredicateInputs)
  {
    const Point2 a = randomPoint(rng), b = randomPoint(rng);
    const PointTriple t{ a, b, a + along(rng) * (b - a) };
    if (orient2dNeedsExactPath(t))
    {
      triples.push_back(t);
    }
  }
  return triples;
}

std::vector<PointQuadruple> randomQuadruples(std::mt19937_64& rng)
{
  std::vector<PointQuadruple> quadruples(PredicateInputs);
  for (PointQuadruple& q : quadruples)
  {
    q = { randomPoint(rng), randomPoint(rng), randomPoint(rng), randomPoint(rng) };
  }
  return quadruples;
}

// Four points of one circle, up to the rounding of centre + r (cos, sin).
std::vector<PointQuadruple> nearlyCocircularQuadruples(std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> angle(0.0, 2.0 * Pi);
  std::uniform_real_distribution<double> radius(0.1, 1.0);
  std::vector<PointQuadruple> quadruples;
  while (quadruples.size() < PredicateInputs)
  {
    const Point2 centre = randomPoint(rng);
    const double r = radius(rng);
    auto onCircle = [&]() {
      const double phi = angle(rng);
      return Point2(centre + r * Point2(std::cos(phi), std::sin(phi)));
    };
    const PointQuadruple q{ onCircle(), onCircle(), onCircle(), onCircle() };
    if (incircleNeedsExactPath(q))
    {
      quadruples.push_back(q);
    }
  }
  return quadruples;
}

struct PredicateInputSets
{
  std::vector<PointTriple> randomTriples;
  std::vector<PointTriple> nearlyCollinear;
  std::vector<PointQuadruple> randomQuadruples;
  std::vector<PointQuadruple> nearlyCocircular;
};

PredicateInputSets makePredicateInputs()
{
  std::mt19937_64 rng(20240601u);
  PredicateInputSets sets;
  sets.randomTriples = randomTriples(rng);
  sets.nearlyCollinear = nearlyCollinearTriples(rng);
  sets.randomQuadruples = randomQuadruples(rng);
  sets.nearlyCocircular = nearlyCocircularQuadruples(rng);
  return sets;
}

// Predicate benchmarks: one iteration is one pass over all inputs; summing the signs keeps
// the calls from being optimised away.
void benchmarkOrient2d(benchmark::State& state, const std::vector<PointTriple>& inputs)
{
  for (auto _ : state)
  {
    int signSum = 0;
    for (const PointTriple& t : inputs)
    {
      signSum += static_cast<int>(orient2d(t.a, t.b, t.c));
    }
    benchmark::DoNotOptimize(signSum);
  }
  reportCalls(state, static_cast<std::int64_t>(inputs.size()));
}

void benchmarkIncircle(benchmark::State& state, const std::vector<PointQuadruple>& inputs)
{
  for (auto _ : state)
  {
    int signSum = 0;
    for (const PointQuadruple& q : inputs)
    {
      signSum += static_cast<int>(incircle(q.a, q.b, q.c, q.d));
    }
    benchmark::DoNotOptimize(signSum);
  }
  reportCalls(state, static_cast<std::int64_t>(inputs.size()));
}

// Validity certification ------------------------------------------------------------------

// The unit right triangle (0,0), (1,0), (0,1) with straight edges.
QuadraticTriangle straightTriangle()
{
  return { Point2(0.0, 0.0), Point2(1.0, 0.0), Point2(0.0, 1.0), Point2(0.5, 0.0),
    Point2(0.5, 0.5), Point2(0.0, 0.5) };
}

// Its hypotenuse bulging outwards by a tenth of the leg, like a triangle on a convex
// boundary curve.
QuadraticTriangle mildlyCurvedTriangle()
{
  QuadraticTriangle t = straightTriangle();
  t[4] += Point2(0.1, 0.1);
  return t;
}

// All three edge control points moved by scale * these offsets. At the validity limit of
// this family det J first vanishes inside an edge, not at a corner, so certifying it near
// the limit takes subdivision (a corner-limited family is decided by its coefficients alone).
QuadraticTriangle sCurvedTriangle(double scale)
{
  QuadraticTriangle t = straightTriangle();
  t[3] += scale * Point2(0.85, 1.0);
  t[4] += scale * Point2(1.0, -0.75);
  t[5] += scale * Point2(-0.2, -0.5);
  return t;
}

// The S-curved triangle at 0.9999 of the largest scale that is still valid (bisection).
QuadraticTriangle nearLimitTriangle()
{
  SubdivisionOptions generous;
  generous.maxSubTriangles = 100000;
  double valid = 0.0, invalid = 4.0;
  for (int i = 0; i < 60; ++i)
  {
    const double middle = 0.5 * (valid + invalid);
    const bool isValid =
      certifyValidity(sCurvedTriangle(middle), generous).validity == Validity::Valid;
    (isValid ? valid : invalid) = middle;
  }
  return sCurvedTriangle(0.9999 * valid);
}

void benchmarkCertifyValidity(benchmark::State& state, const QuadraticTriangle& triangle)
{
  ValidityCertificate certificate;
  for (auto _ : state)
  {
    certificate = certifyValidity(triangle);
    benchmark::DoNotOptimize(certificate);
  }
  if (certificate.validity != Validity::Valid)
  {
    state.SkipWithError("the benchmark triangle was not certified valid");
    return;
  }
  reportCalls(state, 1);
  state.counters["subdivisions"] = certificate.subdivisions;
  state.counters["min_detJ_lower"] = certificate.lowerBound;
}

// Meshes of the unit disc -----------------------------------------------------------------

// The triangulator gives about this many triangles times 1 / maxSize^2 on the unit disc
// (measured: 15.5 to 15.9 from 400 to 100000 triangles).
constexpr double TrianglesTimesSizeSquared = 15.8;

struct DiscMesh
{
  CurvedMesh mesh;
  std::vector<Point2> queries; // uniform in the disc of radius 0.95, inside every triangle's domain
};

CurvedMesh triangulateDisc(int targetTriangles)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = std::sqrt(TrianglesTimesSizeSquared / targetTriangles);
  const Boundary disc{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 16) } } };
  TriangulationResult result = triangulate(disc, settings);
  if (!result.status.isOk())
  {
    throw std::runtime_error("triangulate failed: " + result.status.message());
  }
  return std::move(result.mesh);
}

std::vector<Point2> pointsInDisc(double radius, std::size_t count)
{
  std::mt19937_64 rng(987654321u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point2> points(count);
  for (Point2& p : points)
  {
    const double r = radius * std::sqrt(unit(rng)); // uniform by area
    const double phi = 2.0 * Pi * unit(rng);
    p = Point2(r * std::cos(phi), r * std::sin(phi));
  }
  return points;
}

// Meshes are built on first use and shared by the benchmarks of a run, so a filter that
// excludes a size never pays for its mesh.
class DiscMeshes
{
public:
  const DiscMesh& ofSize(int targetTriangles)
  {
    auto found = this->Meshes.find(targetTriangles);
    if (found == this->Meshes.end())
    {
      DiscMesh disc{ triangulateDisc(targetTriangles), pointsInDisc(0.95, LocationQueries) };
      found = this->Meshes.emplace(targetTriangles, std::move(disc)).first;
    }
    return found->second;
  }

private:
  std::map<int, DiscMesh> Meshes;
};

// Point location --------------------------------------------------------------------------

enum class Hint
{
  PreviousAnswer, // the triangle found for the previous (random) query
  None            // NoId: the walk starts wherever locate starts it
};

void benchmarkLocate(benchmark::State& state, DiscMeshes& meshes, Hint hintPolicy)
{
  const DiscMesh& disc = meshes.ofSize(static_cast<int>(state.range(0)));
  TriangleId previous = NoId;
  std::size_t next = 0;
  double walkSteps = 0.0, bruteForce = 0.0;
  for (auto _ : state)
  {
    const Point2& p = disc.queries[next];
    next = (next + 1) % disc.queries.size();
    const LocationResult found =
      locate(disc.mesh, p, hintPolicy == Hint::PreviousAnswer ? previous : NoId);
    if (found.status != LocationStatus::Found)
    {
      state.SkipWithError("a query point inside the disc was not found");
      return;
    }
    previous = found.triangle;
    walkSteps += found.steps;
    bruteForce += found.usedBruteForce ? 1.0 : 0.0;
  }
  reportCalls(state, 1);
  state.counters["triangles"] = disc.mesh.triangleCount();
  state.counters["walk_steps"] = perIteration(walkSteps);
  state.counters["brute_force"] = perIteration(bruteForce);
}

// Flips -----------------------------------------------------------------------------------

// Up to `count` interior edges spread over the mesh whose flip and flip back both succeed
// (and leave the control point where it was, so flipping them in turn never drifts).
std::vector<EdgeId> flippableEdges(CurvedMesh& mesh, std::size_t count)
{
  std::vector<EdgeId> edges;
  const std::vector<EdgeId> all = mesh.edgeIds();
  const std::size_t stride = std::max<std::size_t>(1, all.size() / (4 * count));
  for (std::size_t i = 0; i < all.size() && edges.size() < count; i += stride)
  {
    const EdgeId e = all[i];
    if (mesh.isConstraint(e) || !mesh.canFlip(e).done())
    {
      continue;
    }
    const Point2 controlPoint = mesh.controlPoint(e);
    if (mesh.flipEdge(e).done() && mesh.flipEdge(e).done() &&
      mesh.controlPoint(e) == controlPoint)
    {
      edges.push_back(e);
    }
  }
  return edges;
}

void benchmarkFlipAndFlipBack(benchmark::State& state, DiscMeshes& meshes)
{
  CurvedMesh mesh = meshes.ofSize(static_cast<int>(state.range(0))).mesh; // a copy to flip
  const std::vector<EdgeId> edges = flippableEdges(mesh, FlipEdges);
  if (edges.empty())
  {
    state.SkipWithError("no flippable interior edge");
    return;
  }
  std::size_t next = 0;
  for (auto _ : state)
  {
    const EdgeId e = edges[next];
    next = (next + 1) % edges.size();
    const bool there = mesh.flipEdge(e).done();
    const bool back = mesh.flipEdge(e).done();
    if (!there || !back)
    {
      state.SkipWithError("a flip that had succeeded was refused");
      return;
    }
  }
  reportCalls(state, 2); // per flip, not per pair
  state.counters["triangles"] = mesh.triangleCount();
}

// Registration ----------------------------------------------------------------------------

std::vector<std::int64_t> meshSizes()
{
  if (quickMode())
  {
    return { 1000, 10000 };
  }
  return { 1000, 10000, 100000 };
}

// Every benchmark of this program: short runs (see MinSeconds), rates in real time like
// the time that print_table.py shows.
benchmark::internal::Benchmark* shortRun(benchmark::internal::Benchmark* benchmark)
{
  return benchmark->MinTime(MinSeconds)->UseRealTime();
}

void registerPredicates(const PredicateInputSets& inputs)
{
  shortRun(benchmark::RegisterBenchmark(
    "Orient2d/random", benchmarkOrient2d, std::cref(inputs.randomTriples)));
  shortRun(benchmark::RegisterBenchmark(
    "Orient2d/near_degenerate", benchmarkOrient2d, std::cref(inputs.nearlyCollinear)));
  shortRun(benchmark::RegisterBenchmark(
    "Incircle/random", benchmarkIncircle, std::cref(inputs.randomQuadruples)));
  shortRun(benchmark::RegisterBenchmark(
    "Incircle/near_degenerate", benchmarkIncircle, std::cref(inputs.nearlyCocircular)));
}

struct NamedTriangle
{
  const char* name;
  QuadraticTriangle controlPoints;
};

void registerValidity(const std::vector<NamedTriangle>& triangles)
{
  for (const NamedTriangle& triangle : triangles)
  {
    shortRun(benchmark::RegisterBenchmark(
      triangle.name, benchmarkCertifyValidity, std::cref(triangle.controlPoints)));
  }
}

void registerMeshBenchmarks(DiscMeshes& meshes)
{
  shortRun(benchmark::RegisterBenchmark(
    "LocateWithPreviousHint", benchmarkLocate, std::ref(meshes), Hint::PreviousAnswer))
    ->ArgName("triangles")
    ->ArgsProduct({ meshSizes() });
  shortRun(benchmark::RegisterBenchmark(
    "LocateWithoutHint", benchmarkLocate, std::ref(meshes), Hint::None))
    ->ArgName("triangles")
    ->ArgsProduct({ meshSizes() });
  // Flip cost does not depend on the mesh size: one mid-sized mesh is enough.
  shortRun(benchmark::RegisterBenchmark(
    "FlipAndFlipBack", benchmarkFlipAndFlipBack, std::ref(meshes)))
    ->ArgName("triangles")
    ->Arg(10000);
}

} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::AddCustomContext("bezmesh_quick", quickMode() ? "1" : "0");

  // Inputs live here, for the whole run; the benchmarks read them by reference.
  const PredicateInputSets predicateInputs = makePredicateInputs();
  const std::vector<NamedTriangle> validityTriangles = {
    { "CertifyValidity/straight", straightTriangle() },
    { "CertifyValidity/mildly_curved", mildlyCurvedTriangle() },
    { "CertifyValidity/near_limit", nearLimitTriangle() } };
  DiscMeshes meshes;

  registerPredicates(predicateInputs);
  registerValidity(validityTriangles);
  registerMeshBenchmarks(meshes);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
