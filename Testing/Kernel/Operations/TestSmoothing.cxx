// SPDX-License-Identifier: BSD-3-Clause
// Tests of Operations/Smoothing.h: untangling from many starts, optimality on symmetric
// pairs (the unique optimum lies on the symmetry lines), improvement of badly curved edges,
// the kernel constraint, stars that cannot be untangled, the quality trigger, scale
// invariance, determinism, bad input, and the mesh-level wrapper on a two-triangle mesh.
#include "Operations/Smoothing.h"

#include "Mesh/CurvedMesh.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Predicates/ExactPredicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace
{
using bezmesh::ControlPointStar;
using bezmesh::InputError;
using bezmesh::Point2;
using bezmesh::QuadraticTriangle;
using bezmesh::SmoothingOptions;
using bezmesh::SmoothingPhase;
using bezmesh::SmoothingResult;
using bezmesh::StatusCode;
using bezmesh::Validity;

const double kPi = 3.14159265358979323846;

QuadraticTriangle straightTriangle(const Point2& a, const Point2& b, const Point2& c)
{
  return { a, b, c, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a) };
}

// Triangles (a, b, c) and (b, a, d) sharing edge (a, b) (slot 0 in both), other edges
// straight, the shared edge's control point at x.
ControlPointStar pairStar(
  const Point2& a, const Point2& b, const Point2& c, const Point2& d, const Point2& x)
{
  ControlPointStar star;
  star.triangles = { straightTriangle(a, b, c), straightTriangle(b, a, d) };
  star.slots = { 0, 0 };
  star.setControlPoint(x);
  return star;
}

// The rhombus (0,0), (1,0), (0.5, +-0.8): symmetric about y = 0 and x = 0.5.
ControlPointStar rhombus(const Point2& x)
{
  return pairStar(Point2(0, 0), Point2(1, 0), Point2(0.5, 0.8), Point2(0.5, -0.8), x);
}

ControlPointStar withPosition(ControlPointStar star, const Point2& x)
{
  star.setControlPoint(x);
  return star;
}

// Independent re-check of a result: the control point written back, every triangle
// certified by certifyValidity directly, every incident control-net sub-triangle
// counter-clockwise by exact orient2d.
void expectValidAndInKernel(const ControlPointStar& star, const SmoothingResult& result)
{
  const ControlPointStar after = withPosition(star, result.position);
  for (const QuadraticTriangle& t : after.triangles)
  {
    EXPECT_EQ(bezmesh::certifyValidity(t).validity, Validity::Valid);
  }
  for (std::size_t t = 0; t < after.triangles.size(); ++t)
  {
    const QuadraticTriangle& p = after.triangles[t];
    const int s = after.slots[t];
    const Point2& e = p[3 + s];
    const Point2& c0 = p[s];
    const Point2& c1 = p[(s + 1) % 3];
    const Point2& e1 = p[3 + (s + 1) % 3];
    const Point2& e2 = p[3 + (s + 2) % 3];
    EXPECT_EQ(bezmesh::orient2d(e, e2, c0), bezmesh::Sign::Positive);
    EXPECT_EQ(bezmesh::orient2d(e, c1, e1), bezmesh::Sign::Positive);
    EXPECT_EQ(bezmesh::orient2d(e, e1, e2), bezmesh::Sign::Positive);
  }
  EXPECT_TRUE(result.validAfter);
  EXPECT_TRUE(result.insideKernelAfter);
  EXPECT_DOUBLE_EQ(result.qualityAfter, bezmesh::starQuality(after));
}

TEST(Smoothing, UntanglesFromManyStarts)
{
  // Starts on circles around the edge midpoint, from just past the apexes to 100 star
  // radii away: phase 1 maximises a concave (min of affine) measure, so every start
  // must reach a certified valid position.
  const Point2 middle(0.5, 0.0);
  int tangledStarts = 0;
  int worstEvaluations = 0;
  double sumEvaluations = 0.0;
  for (double radius : { 0.9, 1.5, 3.0, 10.0, 100.0 })
  {
    for (int k = 0; k < 16; ++k)
    {
      const double angle = 2.0 * kPi * (k + 0.5) / 16.0;
      const Point2 x = middle + radius * Point2(std::cos(angle), std::sin(angle));
      const ControlPointStar star = rhombus(x);
      for (bool improve : { false, true })
      {
        SmoothingOptions options;
        options.improve = improve;
        const SmoothingResult result = smoothControlPoint(star, options);
        ASSERT_TRUE(result.status.isOk()) << result.status.message() << " from " << x.transpose();
        EXPECT_FALSE(result.validBefore);
        EXPECT_TRUE(result.untangled);
        EXPECT_TRUE(result.moved);
        EXPECT_NE(result.phase, SmoothingPhase::Tangled);
        EXPECT_TRUE(result.validAfter);
        if (improve)
        {
          // Phase 2 then moves it into the kernel, next to the optimum (0.5, 0).
          expectValidAndInKernel(star, result);
          EXPECT_LT((result.position - middle).norm(), 1e-4);
        }
        else
        {
          EXPECT_EQ(result.improveEvaluations, 0);
          const ControlPointStar after = withPosition(star, result.position);
          EXPECT_TRUE(bezmesh::starCertifiedValid(after));
          ++tangledStarts;
          worstEvaluations = std::max(worstEvaluations, result.untangleEvaluations);
          sumEvaluations += result.untangleEvaluations;
        }
      }
    }
  }
  EXPECT_EQ(tangledStarts, 80);
  std::printf("untangle: %d starts, mean %.1f, worst %d evaluations\n", tangledStarts,
    sumEvaluations / tangledStarts, worstEvaluations);
}

TEST(Smoothing, PushedAcrossTheOppositeCorner)
{
  // The control point pushed far beyond the apex (0.5, 0.8): triangle 0 folds over.
  const ControlPointStar star = rhombus(Point2(0.5, 3.0));
  EXPECT_EQ(bezmesh::certifyValidity(star.triangles[0]).validity, Validity::Invalid);
  const SmoothingResult result = smoothControlPoint(star);
  ASSERT_TRUE(result.status.isOk());
  EXPECT_TRUE(result.untangled);
  EXPECT_EQ(result.phase, SmoothingPhase::Improved);
  expectValidAndInKernel(star, result);
  EXPECT_GT(result.qualityAfter, result.qualityBefore);
  std::printf("pushed across: min tau %.6f -> %.6f, %d + %d evaluations\n",
    result.qualityBefore, result.qualityAfter, result.untangleEvaluations,
    result.improveEvaluations);
}

TEST(Smoothing, StraightRhombusStaysOptimal)
{
  // The unique maximiser of min tau (quasi-concave, disc-shaped superlevel sets) is fixed
  // by both mirror symmetries: the midpoint. From the midpoint nothing better exists;
  // from nearby starts the result returns to it. Tolerance 1e-5: COBYLA's end radius is
  // 1e-9 star radii, but at a minimax kink its accuracy is a few orders coarser.
  const Point2 middle(0.5, 0.0);
  const ControlPointStar straight = rhombus(middle);
  const SmoothingResult atOptimum = smoothControlPoint(straight);
  ASSERT_TRUE(atOptimum.status.isOk());
  EXPECT_TRUE(atOptimum.validBefore);
  EXPECT_FALSE(atOptimum.untangled);
  EXPECT_GE(atOptimum.qualityAfter, atOptimum.qualityBefore);
  EXPECT_LT((atOptimum.position - middle).norm(), 1e-5);
  expectValidAndInKernel(straight, atOptimum);

  for (const Point2& start : { Point2(0.55, 0.05), Point2(0.42, -0.1), Point2(0.6, 0.0) })
  {
    const ControlPointStar star = rhombus(start);
    const SmoothingResult result = smoothControlPoint(star);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_EQ(result.phase, SmoothingPhase::Improved);
    EXPECT_LT((result.position - middle).norm(), 1e-5) << result.position.transpose();
    EXPECT_GT(result.qualityAfter, result.qualityBefore);
    // Near the optimum, at least the optimum's quality up to the position error.
    EXPECT_NEAR(result.qualityAfter, atOptimum.qualityBefore, 1e-4);
    expectValidAndInKernel(star, result);
  }
  std::printf("rhombus: min tau at midpoint %.6f, %d evaluations from there\n",
    atOptimum.qualityBefore, atOptimum.evaluations);
}

TEST(Smoothing, MirrorPairOptimumOnTheSymmetryLine)
{
  // A kite: (0,0), (1,0), (0.3, +-0.8) is symmetric about y = 0 only, so the optimum has
  // y = 0 (straight shared edge) at some x; from starts on both sides the same point.
  const Point2 a(0, 0), b(1, 0), c(0.3, 0.8), d(0.3, -0.8);
  std::vector<Point2> optima;
  for (const Point2& start : { Point2(0.5, 0.0), Point2(0.45, 0.2), Point2(0.5, -0.2) })
  {
    const ControlPointStar star = pairStar(a, b, c, d, start);
    const SmoothingResult result = smoothControlPoint(star);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_GE(result.qualityAfter, result.qualityBefore);
    EXPECT_NEAR(result.position.y(), 0.0, 1e-5);
    expectValidAndInKernel(star, result);
    optima.push_back(result.position);
  }
  EXPECT_LT((optima[1] - optima[0]).norm(), 2e-5);
  EXPECT_LT((optima[2] - optima[0]).norm(), 2e-5);
}

TEST(Smoothing, BadlyCurvedEdgeIsStraightened)
{
  // Valid, but the control point sits far off the chord, towards the apex (0.5, 0.8).
  // Triangle 0's area drops to 0.4 - y / 3 (2/3 of the bulge triangle's y / 2), while det J
  // at its apex stays 8 area(P5, P4, P2) = 0.8: ratio 0.4 / (0.4 - y / 3), deviation
  // y / (1.2 - y) (0.41, 0.6, 1.0 here). Beyond y = 0.4 the point is also outside the
  // kernel (past the control-net edge P4 P5 at y = 0.4).
  for (double y : { 0.35, 0.45, 0.6 })
  {
    const ControlPointStar star = rhombus(Point2(0.5, y));
    ASSERT_TRUE(bezmesh::starCertifiedValid(star));
    const double deviationBefore = bezmesh::starCurvatureDeviation(star);
    // curvatureQuality's bounds are tightened to 1e-6 of det J's scale.
    EXPECT_NEAR(deviationBefore, y / (1.2 - y), 1e-5);
    EXPECT_EQ(bezmesh::needsSmoothing(star), deviationBefore > 0.5);
    EXPECT_EQ(bezmesh::insideStarKernel(star), y < 0.4);
    const SmoothingResult result = smoothControlPoint(star);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_TRUE(result.validBefore);
    EXPECT_EQ(result.phase, SmoothingPhase::Improved);
    EXPECT_GT(result.qualityAfter, result.qualityBefore);
    expectValidAndInKernel(star, result);
    const ControlPointStar after = withPosition(star, result.position);
    const double deviationAfter = bezmesh::starCurvatureDeviation(after);
    EXPECT_LT(deviationAfter, deviationBefore);
    // The optimum is the straight edge, where det J / (2 A) == 1: the deviation is the
    // position error times the derivative, far below the trigger.
    EXPECT_LT(deviationAfter, 1e-3);
    EXPECT_FALSE(bezmesh::needsSmoothing(after));
    std::printf("curved edge y = %.2f: min tau %.6f -> %.6f, curvature deviation %.4f -> "
                "%.2e, %d evaluations\n",
      y, result.qualityBefore, result.qualityAfter, deviationBefore, deviationAfter,
      result.evaluations);
  }
}

TEST(Smoothing, CurvedNeighbourForcesACurvedEdge)
{
  // What the triangulator needs: triangle 0's edge (c, a) bulges inwards past the chord
  // (a, b), so with a straight shared edge triangle 0 folds; the shared edge must curve
  // into triangle 1 to make room. The result lies in the kernel and both are certified.
  const Point2 a(0, 0), b(1, 0), c(0.5, 0.8), d(0.5, -0.8);
  ControlPointStar star = pairStar(a, b, c, d, Point2(0.5, 0.0));
  star.triangles[0][5] = Point2(0.55, -0.1); // control point of edge (c, a)
  ASSERT_FALSE(bezmesh::starCertifiedValid(star));
  const SmoothingResult result = smoothControlPoint(star);
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  EXPECT_TRUE(result.untangled);
  expectValidAndInKernel(star, result);
  EXPECT_LT(result.position.y(), 0.0);
  std::printf("curved neighbour: control point (%.4f, %.4f), min tau %.6f -> %.6f, "
              "%d + %d evaluations\n",
    result.position.x(), result.position.y(), result.qualityBefore, result.qualityAfter,
    result.untangleEvaluations, result.improveEvaluations);
}

TEST(Smoothing, NeverLeavesTheStarWorse)
{
  // Random valid stars (fixed seed): the quality never decreases, validity is kept, and
  // an accepted position lies in the kernel.
  std::mt19937 random(20031);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  int improved = 0, trials = 0;
  for (int k = 0; k < 60; ++k)
  {
    const Point2 a(jitter(random), jitter(random));
    const Point2 b(1.0 + jitter(random), jitter(random));
    const Point2 c(0.5 + 2 * jitter(random), 0.8 + jitter(random));
    const Point2 d(0.5 + 2 * jitter(random), -0.8 + jitter(random));
    const Point2 x = 0.5 * (a + b) + Point2(jitter(random), 2 * jitter(random));
    ControlPointStar star = pairStar(a, b, c, d, x);
    star.triangles[0][4] += Point2(0.5 * jitter(random), 0.5 * jitter(random));
    star.triangles[1][5] += Point2(0.5 * jitter(random), 0.5 * jitter(random));
    if (!bezmesh::starCertifiedValid(star))
    {
      continue;
    }
    ++trials;
    const SmoothingResult result = smoothControlPoint(star);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_GE(result.qualityAfter, result.qualityBefore);
    EXPECT_TRUE(result.validAfter);
    if (result.moved)
    {
      ++improved;
      EXPECT_GT(result.qualityAfter, result.qualityBefore);
      expectValidAndInKernel(star, result);
    }
    else
    {
      EXPECT_EQ(result.position, x);
    }
  }
  EXPECT_GT(trials, 30);
  EXPECT_GT(improved, trials / 2);
  std::printf("random stars: %d of %d improved\n", improved, trials);
}

TEST(Smoothing, InvertedTriangleCannotBeUntangled)
{
  // Triangle 0's corners are clockwise: its corner coefficient at c, 8 area(P5, P4, P2),
  // does not depend on the control point, so no position is valid.
  const Point2 start(0.5, 0.3);
  const ControlPointStar star =
    pairStar(Point2(0, 0), Point2(1, 0), Point2(0.5, -0.5), Point2(0.5, -0.8), start);
  SmoothingOptions options;
  options.maxEvaluations = 200;
  const SmoothingResult result = smoothControlPoint(star, options);
  EXPECT_EQ(result.status.code(), StatusCode::NotConverged);
  EXPECT_FALSE(result.status.message().empty());
  EXPECT_EQ(result.phase, SmoothingPhase::Tangled);
  EXPECT_FALSE(result.moved);
  EXPECT_EQ(result.position, start);
  EXPECT_FALSE(result.validBefore);
  EXPECT_FALSE(result.validAfter);
  EXPECT_FALSE(result.untangled);
  EXPECT_GT(result.untangleEvaluations, 0);
  EXPECT_LE(result.untangleEvaluations, 2 * options.maxEvaluations);
  EXPECT_EQ(result.qualityAfter, result.qualityBefore);
}

TEST(Smoothing, SingleTriangleStar)
{
  // A star of one triangle (its other side outside the domain), control point pulled
  // through the opposite corner.
  ControlPointStar star;
  star.triangles = { straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0.2, 0.9)) };
  star.slots = { 1 }; // edge (1, 2)
  star.setControlPoint(Point2(-1.0, -0.5));
  ASSERT_FALSE(bezmesh::starCertifiedValid(star));
  const SmoothingResult result = smoothControlPoint(star);
  ASSERT_TRUE(result.status.isOk());
  EXPECT_TRUE(result.untangled);
  expectValidAndInKernel(star, result);
}

TEST(Smoothing, ScaleAndTranslationInvariant)
{
  // The search runs in coordinates of the star's own size, so a scaled and moved copy
  // gives the scaled and moved answer (to the optimiser's accuracy).
  const Point2 start(0.5, 0.35);
  const SmoothingResult unit = smoothControlPoint(rhombus(start));
  for (double scale : { 1e-4, 1e4 })
  {
    const Point2 shift(3.0, -7.0);
    auto map = [&](const Point2& p) { return Point2(shift + scale * p); };
    const ControlPointStar star = pairStar(map(Point2(0, 0)), map(Point2(1, 0)),
      map(Point2(0.5, 0.8)), map(Point2(0.5, -0.8)), map(start));
    const SmoothingResult result = smoothControlPoint(star);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_EQ(result.phase, SmoothingPhase::Improved);
    EXPECT_LT(((result.position - shift) / scale - unit.position).norm(), 1e-5);
    EXPECT_NEAR(result.qualityAfter, unit.qualityAfter, 1e-6);
  }
}

TEST(Smoothing, Deterministic)
{
  const ControlPointStar star = rhombus(Point2(2.0, 1.5));
  const SmoothingResult first = smoothControlPoint(star);
  const SmoothingResult second = smoothControlPoint(star);
  EXPECT_EQ(first.position, second.position);
  EXPECT_EQ(first.evaluations, second.evaluations);
  EXPECT_EQ(first.nloptResult, second.nloptResult);
}

TEST(Smoothing, ImproveOffLeavesValidStarsAlone)
{
  SmoothingOptions options;
  options.improve = false;
  const ControlPointStar star = rhombus(Point2(0.5, 0.35));
  const SmoothingResult result = smoothControlPoint(star, options);
  ASSERT_TRUE(result.status.isOk());
  EXPECT_EQ(result.phase, SmoothingPhase::Valid);
  EXPECT_FALSE(result.moved);
  EXPECT_EQ(result.evaluations, 0);
  EXPECT_EQ(result.nloptResult, 0);
}

TEST(Smoothing, NeedsSmoothingTrigger)
{
  // Straight: det J / (2 A) == 1 exactly, deviation 0.
  const ControlPointStar straight = rhombus(Point2(0.5, 0.0));
  EXPECT_NEAR(bezmesh::starCurvatureDeviation(straight), 0.0, 1e-9);
  EXPECT_FALSE(bezmesh::needsSmoothing(straight));
  // Tangled: not valid.
  EXPECT_TRUE(bezmesh::needsSmoothing(rhombus(Point2(0.5, 3.0))));
  // Curved: the trigger follows the threshold.
  const ControlPointStar curved = rhombus(Point2(0.5, 0.2));
  const double deviation = bezmesh::starCurvatureDeviation(curved);
  EXPECT_GT(deviation, 0.0);
  SmoothingOptions options;
  options.curvatureThreshold = 0.9 * deviation;
  EXPECT_TRUE(bezmesh::needsSmoothing(curved, options));
  options.curvatureThreshold = 1.1 * deviation;
  EXPECT_FALSE(bezmesh::needsSmoothing(curved, options));
}

TEST(Smoothing, StarQualityOfKnownConfiguration)
{
  // Rhombus with a straight shared edge: the incident sub-triangles of triangle 0 are
  // (m, (0.75, 0.4), (0.5, 0)) ... halves of the logical triangle scaled by 1/2; each is
  // similar to a logical triangle or its medial triangle, all with tau of the logical
  // triangle (0,0), (1,0), (0.5, 0.8): 4 sqrt(3) 0.4 / (1 + 2 * 0.89).
  const double expected = 4.0 * std::sqrt(3.0) * 0.4 / (1.0 + 2.0 * (0.25 + 0.64));
  EXPECT_NEAR(bezmesh::starQuality(rhombus(Point2(0.5, 0.0))), expected, 1e-15);
  EXPECT_TRUE(bezmesh::insideStarKernel(rhombus(Point2(0.5, 0.0))));
  EXPECT_FALSE(bezmesh::insideStarKernel(rhombus(Point2(0.5, 0.5))));
}

TEST(Smoothing, BadInput)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ControlPointStar good = rhombus(Point2(0.5, 0.1));

  ControlPointStar nanPoint = good;
  nanPoint.triangles[0][3] = nanPoint.triangles[1][3] = Point2(nan, 0.0);
  EXPECT_THROW(smoothControlPoint(nanPoint), InputError);
  ControlPointStar infCorner = good;
  infCorner.triangles[1][2] = Point2(0.0, inf);
  EXPECT_THROW(smoothControlPoint(infCorner), InputError);

  ControlPointStar badSlot = good;
  badSlot.slots[1] = 3;
  EXPECT_THROW(smoothControlPoint(badSlot), InputError);
  badSlot.slots[1] = -1;
  EXPECT_THROW(smoothControlPoint(badSlot), InputError);
  ControlPointStar wrongEdge = good;
  wrongEdge.slots[1] = 1; // a different edge of triangle 1
  EXPECT_THROW(smoothControlPoint(wrongEdge), InputError);

  ControlPointStar sizes = good;
  sizes.slots.push_back(0);
  EXPECT_THROW(smoothControlPoint(sizes), InputError);
  EXPECT_THROW(smoothControlPoint(ControlPointStar()), InputError);
  ControlPointStar three = good;
  three.triangles.push_back(good.triangles[0]);
  three.slots.push_back(0);
  EXPECT_THROW(smoothControlPoint(three), InputError);

  ControlPointStar differentPoints = good;
  differentPoints.triangles[1][3] += Point2(1e-12, 0.0);
  EXPECT_THROW(smoothControlPoint(differentPoints), InputError);
  ControlPointStar sameDirection = good;
  std::swap(sameDirection.triangles[1][0], sameDirection.triangles[1][1]);
  EXPECT_THROW(smoothControlPoint(sameDirection), InputError);

  ControlPointStar star = good;
  EXPECT_THROW(star.setControlPoint(Point2(nan, 1.0)), InputError);
  EXPECT_EQ(star.controlPoint(), good.controlPoint());

  SmoothingOptions options;
  options.maxEvaluations = 0;
  EXPECT_THROW(smoothControlPoint(good, options), InputError);
  options = SmoothingOptions();
  options.positionTolerance = 0.0;
  EXPECT_THROW(smoothControlPoint(good, options), InputError);
  options.positionTolerance = nan;
  EXPECT_THROW(smoothControlPoint(good, options), InputError);
  options = SmoothingOptions();
  options.maxBacktracks = -1;
  EXPECT_THROW(smoothControlPoint(good, options), InputError);
  options = SmoothingOptions();
  options.validity.maxSubTriangles = 0;
  EXPECT_THROW(smoothControlPoint(good, options), InputError);
  options = SmoothingOptions();
  options.curvatureThreshold = -1.0;
  EXPECT_THROW(bezmesh::needsSmoothing(good, options), InputError);
  EXPECT_THROW(bezmesh::needsSmoothing(nanPoint), InputError);
  EXPECT_THROW(bezmesh::starQuality(badSlot), InputError);
}

TEST(Smoothing, DegenerateStar)
{
  // All fixed points coincide: well-formed, nothing to do but report.
  const Point2 o(1.0, 1.0);
  ControlPointStar star;
  star.triangles = { QuadraticTriangle{ o, o, o, Point2(2, 2), o, o } };
  star.slots = { 0 };
  const SmoothingResult result = smoothControlPoint(star);
  EXPECT_FALSE(result.status.isOk());
  EXPECT_FALSE(result.moved);
  EXPECT_EQ(result.position, Point2(2, 2));
}

// The rhombus as a mesh: vertices 0 (0,0), 1 (1,0), 2 (0.5,0.8), 3 (0.5,-0.8), triangles
// (0,1,2) and (1,0,3), the shared edge's control point at x, other edges straight.
bezmesh::CurvedMesh rhombusMesh(const Point2& x)
{
  bezmesh::MeshInput input;
  input.vertices = { Point2(0, 0), Point2(1, 0), Point2(0.5, 0.8), Point2(0.5, -0.8) };
  input.triangles = { { 0, 1, 2 }, { 1, 0, 3 } };
  const auto& v = input.vertices;
  input.edgeControlPoints = { { x, 0.5 * (v[1] + v[2]), 0.5 * (v[2] + v[0]) },
    { x, 0.5 * (v[0] + v[3]), 0.5 * (v[3] + v[1]) } };
  return bezmesh::CurvedMesh::fromTriangles(input);
}

TEST(Smoothing, MeshEdgeUntangledAndWrittenBack)
{
  bezmesh::CurvedMesh mesh = rhombusMesh(Point2(0.5, 3.0));
  const bezmesh::EdgeId shared = mesh.edgeBetween(0, 1);
  ASSERT_NE(shared, bezmesh::NoId);
  EXPECT_TRUE(bezmesh::edgeNeedsSmoothing(mesh, shared));
  const ControlPointStar star = bezmesh::edgeStar(mesh, shared);
  ASSERT_EQ(star.triangles.size(), 2u);
  EXPECT_EQ(star.controlPoint(), Point2(0.5, 3.0));

  const SmoothingResult result = bezmesh::smoothEdge(mesh, shared);
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  EXPECT_TRUE(result.moved);
  EXPECT_TRUE(result.untangled);
  EXPECT_EQ(mesh.controlPoint(shared), result.position);
  expectValidAndInKernel(star, result);
  for (const bezmesh::TriangleId t : mesh.triangleIds())
  {
    EXPECT_EQ(mesh.certify(t).validity, Validity::Valid);
  }
  EXPECT_FALSE(bezmesh::edgeNeedsSmoothing(mesh, shared));
  // Smoothing again finds nothing better: the mesh stays as it is.
  const Point2 settled = mesh.controlPoint(shared);
  const SmoothingResult again = bezmesh::smoothEdge(mesh, shared);
  ASSERT_TRUE(again.status.isOk());
  EXPECT_GE(again.qualityAfter, again.qualityBefore);
  EXPECT_LT((mesh.controlPoint(shared) - settled).norm(), 1e-6);
}

TEST(Smoothing, MeshEdgeNotMovableIsRejected)
{
  bezmesh::CurvedMesh mesh = rhombusMesh(Point2(0.5, 0.2));
  const bezmesh::EdgeId outer = mesh.edgeBetween(1, 2);
  ASSERT_NE(outer, bezmesh::NoId);
  const Point2 before = mesh.controlPoint(outer);
  EXPECT_THROW(bezmesh::smoothEdge(mesh, outer), InputError);
  EXPECT_THROW(bezmesh::edgeNeedsSmoothing(mesh, outer), InputError);
  EXPECT_EQ(mesh.controlPoint(outer), before);
  EXPECT_THROW(bezmesh::smoothEdge(mesh, mesh.edgeIdEnd()), InputError);
  // A tagged boundary edge keeps its de Boor point even with triangles on both sides.
  const bezmesh::EdgeId shared = mesh.edgeBetween(0, 1);
  bezmesh::EdgeBoundaryTag tag;
  tag.loop = 0;
  tag.curve = 0;
  tag.piece = 0;
  tag.startParameter = 0.0;
  tag.endParameter = 1.0;
  bezmesh::CurvedMeshBuilder(mesh).setEdgeBoundary(shared, tag, 0);
  EXPECT_THROW(bezmesh::smoothEdge(mesh, shared), InputError);
  EXPECT_EQ(mesh.controlPoint(shared), Point2(0.5, 0.2));
  EXPECT_THROW(bezmesh::smoothEdge(mesh, -5), InputError);
}

TEST(Smoothing, MeshEdgeThatCannotBeUntangledIsLeftAlone)
{
  // In triangle (1, 0, 3) det J at vertex 3 is 8 area(e(3,1), e(0,3), vertex 3), which
  // does not involve the shared edge: pulling e(3,1)'s control point to (-0.5, -0.5)
  // makes it clockwise, and no position of the shared control point helps.
  bezmesh::CurvedMesh mesh = rhombusMesh(Point2(0.5, 0.1));
  const bezmesh::EdgeId shared = mesh.edgeBetween(0, 1);
  bezmesh::CurvedMeshBuilder(mesh).setEdgeControlPoint(mesh.edgeBetween(3, 1), Point2(-0.5, -0.5));
  ASSERT_FALSE(bezmesh::starCertifiedValid(bezmesh::edgeStar(mesh, shared)));
  const SmoothingResult result = bezmesh::smoothEdge(mesh, shared);
  EXPECT_EQ(result.status.code(), StatusCode::NotConverged);
  EXPECT_FALSE(result.moved);
  EXPECT_EQ(mesh.controlPoint(shared), Point2(0.5, 0.1));
}

} // namespace
