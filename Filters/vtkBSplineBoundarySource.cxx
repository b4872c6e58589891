// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBSplineBoundarySource.h"

#include "vtkBezmeshConversion.h"

#include "Geometry/BoundaryFile.h"
#include "Geometry/OutlineFit.h"
#include "Geometry/Shapes.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBSplineBoundarySource);

namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;

// Why a boundary could not be built; becomes the filter's error message.
struct BuildError
{
  std::string message;
};

bezmesh::Boundary shapeLoops(int shape, double radius, const double semiAxes[2], int controlPoints,
  bool equalErrorKnots, const double rectangleSize[2], const int piecesPerSide[2],
  const char* fileName, vtkPoints* outline)
{
  using namespace bezmesh;
  switch (shape)
  {
    case vtkBSplineBoundarySource::SHAPE_CIRCLE:
      return { BoundaryLoop{ { circleSpline(Point2::Zero(), radius, controlPoints) } } };
    case vtkBSplineBoundarySource::SHAPE_ELLIPSE:
      return { BoundaryLoop{ { ellipseSpline(
        Point2::Zero(), semiAxes[0], semiAxes[1], 0.0, controlPoints) } } };
    case vtkBSplineBoundarySource::SHAPE_RED_BLOOD_CELL:
    {
      RedBloodCellOptions options;
      options.controlPoints = controlPoints;
      options.knots =
        equalErrorKnots ? RedBloodCellKnots::EqualError : RedBloodCellKnots::UniformInPhi;
      const RedBloodCellFit cell = redBloodCell(options);
      if (!cell.status.isOk())
      {
        throw BuildError{ cell.status.message() };
      }
      return { BoundaryLoop{ { *cell.spline } } };
    }
    case vtkBSplineBoundarySource::SHAPE_RECTANGLE:
    {
      const Point2 half(0.5 * rectangleSize[0], 0.5 * rectangleSize[1]);
      return { rectangleLoop(-half, half, piecesPerSide[0], piecesPerSide[1]) };
    }
    case vtkBSplineBoundarySource::SHAPE_FILE:
    {
      if (!fileName || !*fileName)
      {
        throw BuildError{ "FileName is not set" };
      }
      BoundaryReadResult read = readBoundaryFile(fileName);
      if (!read.status.isOk())
      {
        throw BuildError{ read.status.message() };
      }
      return std::move(read.boundary);
    }
    case vtkBSplineBoundarySource::SHAPE_FITTED_POINTS:
    {
      if (!outline || outline->GetNumberOfPoints() < 3)
      {
        throw BuildError{ "FittedPoints needs OutlinePoints with at least 3 points" };
      }
      PointList samples;
      for (vtkIdType i = 0; i < outline->GetNumberOfPoints(); ++i)
      {
        double x[3];
        outline->GetPoint(i, x);
        samples.emplace_back(x[0], x[1]);
      }
      OutlineFitResult fit = fitClosedOutline(samples, controlPoints);
      if (!fit.status.isOk())
      {
        throw BuildError{ fit.status.message() };
      }
      return { BoundaryLoop{ { std::move(*fit.spline) } } };
    }
    default:
      throw BuildError{ "unknown shape " + std::to_string(shape) };
  }
}
}

//------------------------------------------------------------------------------
vtkBSplineBoundarySource::vtkBSplineBoundarySource()
{
  this->SetNumberOfInputPorts(0);
}

vtkBSplineBoundarySource::~vtkBSplineBoundarySource()
{
  this->SetFileName(nullptr);
}

const char* vtkBSplineBoundarySource::GetShapeName(int shape)
{
  switch (shape)
  {
    case SHAPE_CIRCLE:
      return "Circle";
    case SHAPE_ELLIPSE:
      return "Ellipse";
    case SHAPE_RED_BLOOD_CELL:
      return "RedBloodCell";
    case SHAPE_RECTANGLE:
      return "Rectangle";
    case SHAPE_FILE:
      return "File";
    case SHAPE_FITTED_POINTS:
      return "FittedPoints";
    default:
      return "Unknown";
  }
}

void vtkBSplineBoundarySource::SetOutlinePoints(vtkPoints* points)
{
  if (this->OutlinePoints != points)
  {
    this->OutlinePoints = points;
    this->Modified();
  }
}

vtkPoints* vtkBSplineBoundarySource::GetOutlinePoints()
{
  return this->OutlinePoints;
}

vtkMTimeType vtkBSplineBoundarySource::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->OutlinePoints)
  {
    time = std::max(time, this->OutlinePoints->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkBSplineBoundarySource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkBSplineBoundarySource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();

  bezmesh::Boundary boundary;
  try
  {
    if (!std::isfinite(this->Center[0]) || !std::isfinite(this->Center[1]) ||
      !std::isfinite(this->Rotation) || !std::isfinite(this->CopyRotation))
    {
      throw BuildError{ "Center, Rotation and CopyRotation must be finite" };
    }
    const bezmesh::Boundary shape = shapeLoops(this->Shape, this->Radius, this->SemiAxes,
      this->NumberOfControlPoints, this->EqualErrorKnots, this->RectangleSize,
      this->PiecesPerSide, this->FileName, this->OutlinePoints);
    bezmesh::Placement placement;
    placement.centre = bezmesh::Point2(this->Center[0], this->Center[1]);
    placement.rotation = this->Rotation * DegreesToRadians;
    placement.scale = this->Scale;
    bezmesh::CopyLayout layout;
    layout.columns = this->NumberOfCopies[0];
    layout.rows = this->NumberOfCopies[1];
    layout.spacing = bezmesh::Point2(this->CopySpacing[0], this->CopySpacing[1]);
    layout.rotationPerCopy = this->CopyRotation * DegreesToRadians;
    layout.pivot = placement.centre;
    if (static_cast<double>(layout.columns) * layout.rows * shape.size() > 1e6)
    {
      throw BuildError{ "more than a million loops requested" };
    }
    // copies[l][k]: copy k of loop l; the output numbers loops copy by copy.
    std::vector<bezmesh::Boundary> copies;
    for (const bezmesh::BoundaryLoop& loop : shape)
    {
      copies.push_back(bezmesh::copyLoop(bezmesh::placeLoop(loop, placement), layout));
    }
    const std::size_t copyCount = static_cast<std::size_t>(layout.columns) * layout.rows;
    for (std::size_t k = 0; k < copyCount; ++k)
    {
      for (const bezmesh::Boundary& copiesOfLoop : copies)
      {
        boundary.push_back(copiesOfLoop[k]);
      }
    }
  }
  catch (const BuildError& e)
  {
    vtkErrorMacro("Shape " << GetShapeName(this->Shape) << ": " << e.message);
    return 0;
  }
  catch (const bezmesh::InputError& e)
  {
    vtkErrorMacro("Shape " << GetShapeName(this->Shape) << ": " << e.what());
    return 0;
  }

  const bezmesh::Status check = bezmesh::checkBoundary(boundary);
  if (!check.isOk())
  {
    vtkErrorMacro("Shape " << GetShapeName(this->Shape) << ": invalid boundary: "
                           << check.message());
    return 0;
  }

  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  const std::size_t loops = boundary.size();
  std::size_t first = 0;
  std::size_t last = loops;
  if (pieces > 1 && piece >= 0 && piece < pieces)
  {
    first = loops * static_cast<std::size_t>(piece) / pieces;
    last = loops * static_cast<std::size_t>(piece + 1) / pieces;
  }
  bezmesh::Boundary share(boundary.begin() + first, boundary.begin() + last);
  std::vector<vtkIdType> ids;
  for (std::size_t l = first; l < last; ++l)
  {
    ids.push_back(static_cast<vtkIdType>(l));
  }
  output->ShallowCopy(vtkBezmeshConversion::PolyDataFromBoundary(share, ids));
  return 1;
}

//------------------------------------------------------------------------------
void vtkBSplineBoundarySource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << GetShapeName(this->Shape) << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ")\n";
  os << indent << "Rotation: " << this->Rotation << " degrees\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "SemiAxes: (" << this->SemiAxes[0] << ", " << this->SemiAxes[1] << ")\n";
  os << indent << "NumberOfControlPoints: " << this->NumberOfControlPoints << "\n";
  os << indent << "EqualErrorKnots: " << (this->EqualErrorKnots ? "on" : "off") << "\n";
  os << indent << "RectangleSize: (" << this->RectangleSize[0] << ", " << this->RectangleSize[1]
     << ")\n";
  os << indent << "PiecesPerSide: (" << this->PiecesPerSide[0] << ", " << this->PiecesPerSide[1]
     << ")\n";
  os << indent << "NumberOfCopies: (" << this->NumberOfCopies[0] << ", "
     << this->NumberOfCopies[1] << ")\n";
  os << indent << "CopySpacing: (" << this->CopySpacing[0] << ", " << this->CopySpacing[1]
     << ")\n";
  os << indent << "CopyRotation: " << this->CopyRotation << " degrees\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "OutlinePoints: ";
  if (this->OutlinePoints)
  {
    os << this->OutlinePoints->GetNumberOfPoints() << " points\n";
  }
  else
  {
    os << "(none)\n";
  }
}
