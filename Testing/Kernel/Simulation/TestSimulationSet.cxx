// SPDX-License-Identifier: BSD-3-Clause
// Objects stepped by a set of simulations (Simulation/Collisions.h, SimulationSettings::
// exchange), the members being threads of this process: every member agrees on each step,
// and the outcome is that of one simulation holding every member's objects.
#include "Simulation/Simulation.h"

#include "../Operations/OperationsTestSupport.h"
#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "SimulationTestSupport.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bezmesh
{
namespace
{
using test::ApproachField;
using test::meshOf;
using test::sideBySide;

// The meeting point of the members of a set of threads: a gather returns once every member
// has given its value, and the next begins once every member has read the last.
class Rendezvous
{
public:
  explicit Rendezvous(int size)
    : Size(size)
    , Doubles(size)
    , Strings(size)
  {
  }
  int size() const { return this->Size; }

  template <class T>
  std::vector<T> gather(int rank, const T& mine, std::vector<T>& slots)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Changed.wait(lock, [this] { return !this->Reading; });
    slots.at(rank) = mine;
    const long round = this->Round;
    if (++this->Arrived == this->Size)
    {
      this->Reading = true;
      ++this->Round;
      this->Changed.notify_all();
    }
    else
    {
      this->Changed.wait(lock, [this, round] { return this->Round != round; });
    }
    std::vector<T> all = slots;
    if (--this->Arrived == 0)
    {
      this->Reading = false;
      this->Changed.notify_all();
    }
    return all;
  }

  std::vector<std::vector<double>>& doubles() { return this->Doubles; }
  std::vector<std::string>& strings() { return this->Strings; }

private:
  const int Size;
  std::mutex Mutex;
  std::condition_variable Changed;
  int Arrived = 0;
  bool Reading = false;
  long Round = 0;
  std::vector<std::vector<double>> Doubles;
  std::vector<std::string> Strings;
};

class ThreadMember : public ObjectExchange
{
public:
  ThreadMember(Rendezvous& set, int rank)
    : Set(set)
    , Rank(rank)
  {
  }
  int rank() const override { return this->Rank; }
  std::vector<std::vector<double>> allGather(const std::vector<double>& mine) override
  {
    ++this->DoubleGathers;
    return this->Set.gather(this->Rank, mine, this->Set.doubles());
  }
  std::vector<std::string> allGather(const std::string& mine) override
  {
    return this->Set.gather(this->Rank, mine, this->Set.strings());
  }
  int DoubleGathers = 0;

private:
  Rendezvous& Set;
  const int Rank;
};

// body(member, r) on one thread per member of a set of `size`, joined before returning.
void runSet(int size, const std::function<void(ThreadMember&, int)>& body)
{
  Rendezvous set(size);
  std::vector<std::unique_ptr<ThreadMember>> members;
  for (int r = 0; r < size; ++r)
  {
    members.push_back(std::make_unique<ThreadMember>(set, r));
  }
  std::vector<std::thread> threads;
  for (int r = 0; r < size; ++r)
  {
    threads.emplace_back([&, r] { body(*members[r], r); });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
}

// detectCollisionsAcross on a set whose member r holds shares[r], on every member.
std::vector<Status> checkedAcross(
  const std::vector<Boundary>& shares, std::vector<int>* curvesSent = nullptr)
{
  std::vector<Status> found(shares.size());
  std::vector<int> gathers(shares.size());
  runSet(static_cast<int>(shares.size()),
    [&](ThreadMember& member, int r)
    {
      found[r] = detectCollisionsAcross(member, shares[r]);
      gathers[r] = member.DoubleGathers;
    });
  if (curvesSent)
  {
    *curvesSent = gathers;
  }
  return found;
}

// What detectCollisions says of one mesh holding `loops`: checkBoundary's finding, as a
// collision.
void expectFinding(const Status& found, const Boundary& loops)
{
  const Status serial = checkBoundary(loops);
  if (serial.isOk())
  {
    EXPECT_TRUE(found.isOk()) << found.message();
    return;
  }
  EXPECT_EQ(found.code(), StatusCode::Degenerate);
  const std::string& message = found.message();
  ASSERT_GE(message.size(), serial.message().size()) << message;
  EXPECT_EQ(message.substr(message.size() - serial.message().size()), serial.message());
}

BoundaryLoop circle(const Point2& centre, double radius = 1.0)
{
  return BoundaryLoop{ { circleSpline(centre, radius, 12) } };
}

// A closed spline whose control polygon is a bow tie with lobes of different sizes: the
// curve crosses itself (a pinch), and encloses a non-zero signed area.
BoundaryLoop figureEight(const Point2& centre)
{
  const PointList points{ centre + Point2(-2.0, -1.0), centre + Point2(1.0, 0.5),
    centre + Point2(1.0, -0.5), centre + Point2(-2.0, 1.0) };
  return BoundaryLoop{ { QuadraticBSpline::uniformClosed(points) } };
}

// Far apart, near (boxes overlap, curves apart), crossing, a pinch after a crossing, and a
// member without loops: every member finds what checkBoundary finds of all the loops in
// member order.
TEST(SimulationSet, CollisionsAcrossMembersAreThoseOfOneMesh)
{
  const BoundaryLoop a = circle(Point2(0.0, 0.0));
  // Centres 1.6 sqrt(2) = 2.26 apart: the boxes [-1, 1]^2 and [0.6, 2.6]^2 overlap.
  const BoundaryLoop near = circle(Point2(1.6, 1.6));
  const BoundaryLoop crossing = circle(Point2(1.5, 0.0));
  const BoundaryLoop far = circle(Point2(10.0, 0.0));
  ASSERT_TRUE(controlBoxes({ a, near })[0].intersects(controlBoxes({ a, near })[1]));

  std::vector<int> gathers;
  std::vector<Status> found = checkedAcross({ { a }, { near } }, &gathers);
  for (const Status& status : found)
  {
    EXPECT_TRUE(status.isOk()) << status.message();
  }
  // The loop counts, the boxes, then the curves of the loops whose boxes meet.
  EXPECT_EQ(gathers, (std::vector<int>{ 3, 3 }));
  found = checkedAcross({ { a }, { far } }, &gathers);
  EXPECT_TRUE(found[0].isOk() && found[1].isOk());
  EXPECT_EQ(gathers, (std::vector<int>{ 2, 2 })); // no box meets another: no curves sent

  const std::vector<std::vector<Boundary>> sets{
    { { far, a }, { crossing } },                                 // loops 1 and 2 cross
    { { a, crossing }, { far, figureEight(Point2(20.0, 0.0)) } }, // loop 3 pinches: first
    { { far }, {}, { a }, { crossing } },                         // a member without loops
    { { a }, { near, far } },
  };
  for (const std::vector<Boundary>& shares : sets)
  {
    Boundary all;
    for (const Boundary& share : shares)
    {
      all.insert(all.end(), share.begin(), share.end());
    }
    found = checkedAcross(shares);
    for (const Status& status : found)
    {
      expectFinding(status, all);
      EXPECT_EQ(status.message(), found.front().message());
    }
    std::cout << (found.front().isOk() ? "no collision" : found.front().message()) << "\n";
  }
}

CurvedMesh discMesh(const Point2& centre)
{
  return canonicalMesh(meshOf(Boundary{ circle(centre) }, 0.0));
}

struct MemberRun
{
  StepReport failed; // the first failed step, or the last step
  int steps = 0;     // successful steps
  bool stateKept = false;
};

// Up to `steps` steps of `field` for simulation, until one fails; a failed step must leave
// the mesh as it was.
MemberRun runUntilFailure(MeshSimulation& simulation, const VelocityField& field, int steps)
{
  MemberRun run;
  for (; run.steps < steps; ++run.steps)
  {
    const CurvedMesh before = simulation.mesh();
    run.failed = simulation.advance(field);
    if (!run.failed.status.isOk())
    {
      run.stateKept = identicalRecords(simulation.mesh(), before);
      break;
    }
  }
  return run;
}

// Each member's disc (none for an empty member) stepped by a set, and both discs in one
// simulation: every member ends as the one simulation does, at the same step, with the
// same message.
void expectSetStepsAsOne(const std::vector<std::vector<Point2>>& members,
  const VelocityField& field, const SimulationSettings& settings, int steps, bool expectFailure)
{
  CurvedMesh all;
  std::vector<CurvedMesh> meshes;
  for (const std::vector<Point2>& centres : members)
  {
    CurvedMesh mesh;
    for (const Point2& centre : centres)
    {
      mesh = mesh.triangleCount() == 0 ? discMesh(centre) : sideBySide(mesh, discMesh(centre));
    }
    all = mesh.triangleCount() == 0 ? all : all.triangleCount() == 0 ? mesh : sideBySide(all, mesh);
    meshes.push_back(std::move(mesh));
  }
  MeshSimulation one(all, settings);
  const MemberRun serial = runUntilFailure(one, field, steps);
  ASSERT_EQ(!serial.failed.status.isOk(), expectFailure) << serial.failed.status.message();

  std::vector<MemberRun> runs(members.size());
  runSet(static_cast<int>(members.size()),
    [&](ThreadMember& member, int r)
    {
      SimulationSettings memberSettings = settings;
      memberSettings.exchange = std::shared_ptr<ObjectExchange>(&member, [](ObjectExchange*) {});
      MeshSimulation simulation(meshes[r], memberSettings);
      runs[r] = runUntilFailure(simulation, field, steps);
    });
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    EXPECT_EQ(runs[r].steps, serial.steps) << "member " << r;
    EXPECT_EQ(runs[r].failed.status.code(), serial.failed.status.code()) << "member " << r;
    EXPECT_EQ(runs[r].failed.status.message(), serial.failed.status.message()) << "member " << r;
    EXPECT_EQ(runs[r].stateKept, serial.stateKept) << "member " << r;
  }
  std::cout << members.size() << " members, " << serial.steps
            << " steps: " << (expectFailure ? serial.failed.status.message() : "no failure")
            << "\n";
}

// Two discs driven into each other, one per member (and with a member without objects):
// every member fails the step at which they meet (t = 0.2, CollisionIsDetectedAndStateKept)
// with the one simulation's message, its state kept.
TEST(SimulationSet, CollisionAcrossMembersFailsEveryMember)
{
  SimulationSettings settings;
  settings.dt = 0.02;
  const ApproachField approach;
  expectSetStepsAsOne(
    { { Point2(-1.2, 0.0) }, { Point2(1.2, 0.0) } }, approach, settings, 30, true);
  expectSetStepsAsOne(
    { { Point2(-1.2, 0.0) }, {}, { Point2(1.2, 0.0) } }, approach, settings, 30, true);
}

// Discs whose control boxes overlap all along (a uniform flow carries them rigidly, 0.26
// apart): no member fails, as the one simulation does not.
TEST(SimulationSet, OverlappingBoxesAloneFailNothing)
{
  SimulationSettings settings;
  settings.dt = 0.05;
  const UniformField uniform(Point2(1.0, 0.5));
  expectSetStepsAsOne({ { Point2(0.0, 0.0) }, { Point2(1.6, 1.6) } }, uniform, settings, 6, false);
}

// A step that fails on its own on the members (a NaN velocity): every member fails it with
// the message of the first member's failure, as the one simulation gives its first
// object's; and a member of two objects beside a member of one.
TEST(SimulationSet, FailureOfAMemberFailsEveryMember)
{
  class NaNAfter : public VelocityField
  {
  public:
    Point2 velocity(const Point2& x, double t) const override
    {
      return t > 0.05 ? Point2(std::nan(""), 0.0) : Point2(x.y(), 0.0);
    }
  } nan;
  SimulationSettings settings;
  settings.dt = 0.02;
  expectSetStepsAsOne({ { Point2(-3.0, 0.0) }, { Point2(3.0, 0.0) } }, nan, settings, 10, true);
  const ApproachField approach;
  expectSetStepsAsOne({ { Point2(-1.2, 0.0), Point2(-1.2, 5.0) }, { Point2(1.2, 0.0) } }, approach,
    settings, 30, true);
}

// A member whose step throws (its velocity field refuses its points) rethrows, and the
// other member fails the step, its state kept, instead of waiting for it.
TEST(SimulationSet, MemberThatThrowsFailsTheOthers)
{
  class RefusesRightHalf : public VelocityField
  {
  public:
    Point2 velocity(const Point2& x, double) const override
    {
      if (x.x() > 0.0)
      {
        throw InputError("RefusesRightHalf: a point right of x = 0");
      }
      return Point2(1.0, 0.0);
    }
  } field;
  const std::vector<CurvedMesh> meshes{ discMesh(Point2(-3.0, 0.0)), discMesh(Point2(3.0, 0.0)) };
  std::vector<std::string> outcomes(2);
  runSet(2,
    [&](ThreadMember& member, int r)
    {
      SimulationSettings settings;
      settings.exchange = std::shared_ptr<ObjectExchange>(&member, [](ObjectExchange*) {});
      MeshSimulation simulation(meshes[r], settings);
      try
      {
        const StepReport step = simulation.advance(field);
        outcomes[r] = step.status.message();
        EXPECT_TRUE(identicalRecords(simulation.mesh(), meshes[r]));
      }
      catch (const InputError& e)
      {
        outcomes[r] = std::string("threw: ") + e.what();
      }
    });
  EXPECT_EQ(outcomes[0],
    "step 0 at t = 0.000000: the step threw: RefusesRightHalf: a point right of x = 0");
  EXPECT_EQ(outcomes[1], "threw: RefusesRightHalf: a point right of x = 0");
}

} // namespace
} // namespace bezmesh
