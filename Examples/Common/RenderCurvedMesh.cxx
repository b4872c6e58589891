// SPDX-License-Identifier: BSD-3-Clause
#include "RenderCurvedMesh.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkIdList.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <iostream>
#include <set>
#include <utility>

namespace bezmesh_examples
{
namespace
{
// Quadratic Lagrange interpolation through corner a (t = 0), mid node m (t = 1/2), corner b.
void quadraticPoint(const double a[3], const double m[3], const double b[3], double t, double x[3])
{
  const double la = (1 - t) * (1 - 2 * t), lm = 4 * t * (1 - t), lb = t * (2 * t - 1);
  for (int k = 0; k < 3; ++k)
  {
    x[k] = la * a[k] + lm * m[k] + lb * b[k];
  }
}

vtkNew<vtkActor> lineActor(vtkPolyData* lines, const std::array<double, 3>& color,
  double width, double pointSize)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  if (pointSize > 0)
  {
    actor->GetProperty()->SetPointSize(static_cast<float>(pointSize));
    actor->GetProperty()->SetRenderPointsAsSpheres(true);
  }
  return actor;
}
}

void curvedEdges(vtkUnstructuredGrid* grid, int samplesPerEdge, vtkPolyData* edges)
{
  static const int edgeNodes[3][3] = { { 0, 3, 1 }, { 1, 4, 2 }, { 2, 5, 0 } };
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::set<std::pair<vtkIdType, vtkIdType>> done;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_QUADRATIC_TRIANGLE)
    {
      continue;
    }
    grid->GetCellPoints(c, ids);
    for (const auto& e : edgeNodes)
    {
      const vtkIdType a = ids->GetId(e[0]), m = ids->GetId(e[1]), b = ids->GetId(e[2]);
      if (!done.insert({ std::min(a, b), std::max(a, b) }).second)
      {
        continue;
      }
      double pa[3], pm[3], pb[3], x[3];
      grid->GetPoint(a, pa);
      grid->GetPoint(m, pm);
      grid->GetPoint(b, pb);
      lines->InsertNextCell(samplesPerEdge + 1);
      for (int s = 0; s <= samplesPerEdge; ++s)
      {
        quadraticPoint(pa, pm, pb, static_cast<double>(s) / samplesPerEdge, x);
        lines->InsertCellPoint(points->InsertNextPoint(x));
      }
    }
  }
  edges->SetPoints(points);
  edges->SetLines(lines);
}

void addMeshScene(vtkRenderer* renderer, vtkUnstructuredGrid* grid,
  const std::vector<Overlay>& overlays, const PictureOptions& options)
{
  renderer->SetBackground(1.0, 1.0, 1.0);
  // Fill: the surface filter tessellates the quadratic cells, so the fill follows the curves.
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  surface->SetNonlinearSubdivisionLevel(4);
  surface->Update();
  vtkNew<vtkPolyDataMapper> fillMapper;
  fillMapper->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkActor> fill;
  fill->SetMapper(fillMapper);
  vtkDataArray* colors =
    options.colorArray.empty() ? nullptr : grid->GetCellData()->GetArray(options.colorArray.c_str());
  if (colors)
  {
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);
    lut->Build();
    fillMapper->SetLookupTable(lut);
    fillMapper->SetScalarModeToUseCellFieldData();
    fillMapper->SelectColorArray(options.colorArray.c_str());
    fillMapper->SetScalarRange(colors->GetRange(0));
    fillMapper->ScalarVisibilityOn();
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(lut);
    bar->SetTitle(options.colorArray.c_str());
    bar->SetNumberOfLabels(5);
    bar->GetTitleTextProperty()->SetColor(0, 0, 0);
    bar->GetLabelTextProperty()->SetColor(0, 0, 0);
    bar->SetWidth(0.08);
    bar->SetHeight(0.6);
    bar->SetPosition(0.9, 0.2);
    renderer->AddActor2D(bar);
  }
  else
  {
    fillMapper->ScalarVisibilityOff();
    fill->GetProperty()->SetColor(0.80, 0.86, 0.95);
  }
  renderer->AddActor(fill);

  vtkNew<vtkPolyData> edges;
  curvedEdges(grid, 16, edges);
  renderer->AddActor(lineActor(edges, { { 0.1, 0.1, 0.1 } }, 1.5, 0.0));
  for (const Overlay& overlay : overlays)
  {
    renderer->AddActor(lineActor(overlay.lines, overlay.color, overlay.lineWidth, overlay.pointSize));
  }

  if (!options.title.empty())
  {
    vtkNew<vtkTextActor> title;
    title->SetInput(options.title.c_str());
    title->GetTextProperty()->SetColor(0, 0, 0);
    title->GetTextProperty()->SetFontSize(22);
    title->SetDisplayPosition(20, options.height - 40);
    renderer->AddActor2D(title);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  const std::array<double, 4>& view = options.view;
  if (view[0] < view[1])
  {
    // Parallel scale is half the height shown; widen it when the region is wider than
    // the picture's aspect.
    const double aspect = static_cast<double>(options.width) / options.height;
    const double cx = 0.5 * (view[0] + view[1]);
    const double cy = 0.5 * (view[2] + view[3]);
    camera->SetFocalPoint(cx, cy, 0.0);
    camera->SetPosition(cx, cy, 1.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(0.5 * std::max(view[3] - view[2], (view[1] - view[0]) / aspect));
    renderer->ResetCameraClippingRange();
    return;
  }
  renderer->ResetCamera();
  camera->Zoom(1.1);
}

void setUpMeshWindow(vtkRenderWindow* window, vtkUnstructuredGrid* grid,
  const std::vector<Overlay>& overlays, const PictureOptions& options)
{
  vtkNew<vtkRenderer> renderer;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);
  addMeshScene(renderer, grid, overlays, options);
}

bool writeMeshPicture(vtkUnstructuredGrid* grid, const std::vector<Overlay>& overlays,
  const PictureOptions& options, const std::string& pngPath)
{
  vtkNew<vtkRenderWindow> window;
  setUpMeshWindow(window, grid, overlays, options);
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(pngPath.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "could not write " << pngPath << "\n";
    return false;
  }
  return true;
}

}
