// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Collisions.h"

#include "Geometry/Shapes.h"
#include "Simulation/SimulationInternal.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace bezmesh
{
namespace
{
Status asCollision(const Status& boundary)
{
  if (boundary.isOk())
  {
    return boundary;
  }
  return Status::error(StatusCode::Degenerate,
    "objects collide or pinch (tearing and merging are not supported): " + boundary.message());
}

// A failed step whose advection could not go on may be the squeeze of a contact, which
// the last valid sub-step then shows.
bool mayNameContact(
  const Status& moved, const AdvectionResult& advection, const SimulationSettings& settings)
{
  return !advection.status.isOk() && moved.code() == StatusCode::Degenerate &&
    settings.detectCollisions;
}

Status contactNamed(const Status& contact, const Status& moved, double timeReached)
{
  return Status::error(contact.code(),
    contact.message() + " (at t = " + std::to_string(timeReached) +
      ", where the step could not be continued: " + moved.message() + ")");
}

// A loop as numbers, for another member (ObjectExchange): its number in the whole
// numbering, its curve count, then per curve closed (1 or 0), the de Boor point count n,
// the points' coordinates and the n + 1 (closed) or n - 1 (open) knots. Doubles carry
// every value exactly.
void appendLoop(std::vector<double>& out, std::size_t number, const BoundaryLoop& loop)
{
  out.push_back(static_cast<double>(number));
  out.push_back(static_cast<double>(loop.curves.size()));
  for (const QuadraticBSpline& curve : loop.curves)
  {
    out.push_back(curve.isClosed() ? 1.0 : 0.0);
    out.push_back(static_cast<double>(curve.deBoorPoints().size()));
    for (const Point2& p : curve.deBoorPoints())
    {
      out.push_back(p.x());
      out.push_back(p.y());
    }
    out.insert(out.end(), curve.knots().begin(), curve.knots().end());
  }
}

// The loops appendLoop wrote into `in`, by number.
void readLoops(const std::vector<double>& in, std::map<std::size_t, BoundaryLoop>& loops)
{
  std::size_t at = 0;
  auto count = [&] { return static_cast<std::size_t>(in.at(at++)); };
  while (at < in.size())
  {
    BoundaryLoop& loop = loops[count()];
    const std::size_t curves = count();
    for (std::size_t c = 0; c < curves; ++c)
    {
      const bool closed = in.at(at++) != 0.0;
      const std::size_t n = count();
      PointList points;
      for (std::size_t i = 0; i < n; ++i, at += 2)
      {
        points.emplace_back(in.at(at), in.at(at + 1));
      }
      const std::size_t knots = closed ? n + 1 : n - 1;
      if (at + knots > in.size())
      {
        throw std::out_of_range("readLoops: a loop's knots are cut short");
      }
      std::vector<double> values(in.begin() + at, in.begin() + at + knots);
      at += knots;
      loop.curves.emplace_back(std::move(points), std::move(values), closed);
    }
  }
}
} // namespace

namespace detail
{
void checkObjectLoops(ObjectPart& part)
{
  const Boundary boundary = part.mesh.boundary();
  part.boxes = controlBoxes(boundary);
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const int whole = part.loops.at(l);
    if (part.failingLoop >= 0 && whole > part.failingLoop)
    {
      continue; // the first failure in the whole mesh's loop order is the one reported
    }
    const Status own = checkBoundaryLoop(boundary[l], static_cast<std::size_t>(whole));
    if (!own.isOk())
    {
      part.ownLoops = own;
      part.failingLoop = whole;
    }
  }
}

std::optional<Status> collisionsOfParts(const std::vector<ObjectPart>& parts, int loops)
{
  const ObjectPart* first = nullptr;
  for (const ObjectPart& part : parts)
  {
    if (part.failingLoop >= 0 && (!first || part.failingLoop < first->failingLoop))
    {
      first = &part;
    }
  }
  if (first)
  {
    return asCollision(first->ownLoops);
  }
  // Each loop's box, and where it is: its part and its number there.
  std::vector<Eigen::AlignedBox2d> boxes(static_cast<std::size_t>(loops));
  std::vector<std::pair<const ObjectPart*, std::size_t>> where(static_cast<std::size_t>(loops));
  for (const ObjectPart& part : parts)
  {
    for (std::size_t l = 0; l < part.boxes.size(); ++l)
    {
      const auto whole = static_cast<std::size_t>(part.loops.at(l));
      boxes.at(whole) = part.boxes[l];
      where.at(whole) = { &part, l };
    }
  }
  if (where.empty() ||
    std::any_of(where.begin(), where.end(), [](const auto& at) { return at.first == nullptr; }))
  {
    return std::nullopt;
  }
  // The curves of the parts whose loops' boxes meet (few of them), extracted once each.
  std::map<const ObjectPart*, Boundary> curves;
  auto loopAt = [&](std::size_t l) -> const BoundaryLoop&
  {
    const auto& [part, local] = where[l];
    auto known = curves.find(part);
    if (known == curves.end())
    {
      known = curves.emplace(part, part->mesh.boundary()).first;
    }
    return known->second.at(local);
  };
  return asCollision(checkLoopsApart(boxes, loopAt));
}

Status failureNamingContact(const Status& moved, const CurvedMesh& lastValid,
  const AdvectionResult& advection, const SimulationSettings& settings)
{
  if (!mayNameContact(moved, advection, settings))
  {
    return moved;
  }
  const Status contact = detectCollisions(lastValid);
  return contact.isOk() ? moved : contactNamed(contact, moved, advection.timeReached);
}

Status agreedStepOutcome(ObjectExchange& exchange, const Status& moved,
  const AdvectionResult& advection, const std::function<Boundary()>& loops,
  const SimulationSettings& settings)
{
  const bool namesContact = !moved.isOk() && mayNameContact(moved, advection, settings);
  const std::vector<std::vector<double>> outcomes = exchange.allGather(std::vector<double>{
    static_cast<double>(moved.code()), namesContact ? 1.0 : 0.0, advection.timeReached });
  const auto failed = std::find_if(outcomes.begin(), outcomes.end(),
    [](const std::vector<double>& outcome)
    { return static_cast<StatusCode>(outcome.at(0)) != StatusCode::Ok; });
  if (failed == outcomes.end())
  {
    return settings.detectCollisions
      ? detectCollisionsAcross(exchange, loops(), settings.parallelFor)
      : Status::ok();
  }
  const std::size_t first = static_cast<std::size_t>(failed - outcomes.begin());
  const std::vector<std::string> messages = exchange.allGather(moved.message());
  const Status why = Status::error(static_cast<StatusCode>(failed->at(0)), messages.at(first));
  if (failed->at(1) == 0.0)
  {
    return why;
  }
  const Status contact = detectCollisionsAcross(exchange, loops(), settings.parallelFor);
  return contact.isOk() ? why : contactNamed(contact, why, failed->at(2));
}

} // namespace detail

Status detectCollisions(const CurvedMesh& mesh, double relativeResolution)
{
  return asCollision(checkBoundary(mesh.boundary(), relativeResolution));
}

Status detectCollisionsAcross(ObjectExchange& exchange, const Boundary& loops,
  const ParallelFor& parallelFor, double relativeResolution)
{
  // Where this member's loops begin in the whole numbering.
  const std::vector<std::vector<double>> counts =
    exchange.allGather(std::vector<double>{ static_cast<double>(loops.size()) });
  std::size_t mine = 0;
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r)
  {
    if (static_cast<int>(r) == exchange.rank())
    {
      mine = total;
    }
    total += static_cast<std::size_t>(counts[r].at(0));
  }
  if (total == 0)
  {
    return asCollision(checkBoundary(Boundary(), relativeResolution));
  }
  // Each loop checked alone where it is; the first failure in the whole numbering is the
  // one reported. Sent with it: this member's control boxes (min x, min y, max x, max y).
  std::vector<Status> checked(loops.size());
  forEachIndex(parallelFor, static_cast<int>(loops.size()),
    [&](int l) { checked[l] = checkBoundaryLoop(loops[l], mine + l, relativeResolution); });
  const auto failed = std::find_if(
    checked.begin(), checked.end(), [](const Status& status) { return !status.isOk(); });
  const Status own = failed == checked.end() ? Status::ok() : *failed;
  std::vector<double> sent{ failed == checked.end()
      ? -1.0
      : static_cast<double>(mine + static_cast<std::size_t>(failed - checked.begin())) };
  for (const Eigen::AlignedBox2d& box : controlBoxes(loops))
  {
    sent.insert(sent.end(), { box.min().x(), box.min().y(), box.max().x(), box.max().y() });
  }
  const std::vector<std::vector<double>> received = exchange.allGather(sent);
  std::size_t owner = received.size();
  for (std::size_t r = 0; r < received.size(); ++r)
  {
    const double f = received[r].at(0);
    if (f >= 0.0 && (owner == received.size() || f < received[owner].at(0)))
    {
      owner = r;
    }
  }
  if (owner < received.size())
  {
    const std::vector<std::string> messages = exchange.allGather(own.message());
    return asCollision(Status::error(StatusCode::InvalidInput, messages.at(owner)));
  }
  std::vector<Eigen::AlignedBox2d> boxes;
  boxes.reserve(total);
  for (const std::vector<double>& member : received)
  {
    for (std::size_t at = 1; at + 3 < member.size(); at += 4)
    {
      boxes.emplace_back(
        Point2(member[at], member[at + 1]), Point2(member[at + 2], member[at + 3]));
    }
  }
  // The loops whose boxes meet another's: their owners send their curves to every member,
  // and every member tests the same pairs with the same curves.
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = pairsOfMeetingBoxes(boxes);
  if (pairs.empty())
  {
    return Status::ok();
  }
  std::vector<bool> needed(total, false);
  for (const auto& [l, k] : pairs)
  {
    needed[l] = true;
    needed[k] = true;
  }
  std::vector<double> curves;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    if (needed[mine + l])
    {
      appendLoop(curves, mine + l, loops[l]);
    }
  }
  std::map<std::size_t, BoundaryLoop> known;
  for (const std::vector<double>& member : exchange.allGather(curves))
  {
    readLoops(member, known);
  }
  return asCollision(checkLoopsApart(
    boxes, [&](std::size_t l) -> const BoundaryLoop& { return known.at(l); }, relativeResolution));
}

} // namespace bezmesh
