#include "Simulation/Collisions.h"

#include "Geometry/Shapes.h"
#include "Simulation/SimulationInternal.h"

#include <algorithm>
#include <map>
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
  if (advection.status.isOk() || moved.code() != StatusCode::Degenerate ||
    !settings.detectCollisions)
  {
    return moved;
  }
  const Status contact = detectCollisions(lastValid);
  if (contact.isOk())
  {
    return moved;
  }
  return Status::error(contact.code(),
    contact.message() + " (at t = " + std::to_string(advection.timeReached) +
      ", where the step could not be continued: " + moved.message() + ")");
}

} // namespace detail

Status detectCollisions(const CurvedMesh& mesh, double relativeResolution)
{
  return asCollision(checkBoundary(mesh.boundary(), relativeResolution));
}

} // namespace bezmesh
