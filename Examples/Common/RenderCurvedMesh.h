// SPDX-License-Identifier: BSD-3-Clause
// Pictures of curved meshes for the examples: cells filled (optionally coloured by a
// cell array), every curved edge drawn as the quadratic curve it is, optional overlays.
#ifndef RenderCurvedMesh_h
#define RenderCurvedMesh_h

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkUnstructuredGrid;

namespace bezmesh_examples
{

struct Overlay
{
  vtkPolyData* lines = nullptr; // lines and/or vertices, drawn on top of the mesh
  std::array<double, 3> color{ { 0.8, 0.1, 0.1 } };
  double lineWidth = 2.0;
  double pointSize = 0.0; // > 0 also draws the points
};

struct PictureOptions
{
  int width = 1200;
  int height = 900;
  std::string colorArray; // cell array to colour by; empty: one colour
  std::string title;
  // Region shown (xmin, xmax, ymin, ymax), the same for every frame of a series; when
  // empty (xmin >= xmax) the camera frames the scene.
  std::array<double, 4> view{ { 0.0, 0.0, 0.0, 0.0 } };
};

// Curved edges of a grid of VTK_QUADRATIC_TRIANGLE cells as polylines, each shared edge
// once, sampled at `samplesPerEdge` + 1 points of its quadratic curve.
void curvedEdges(vtkUnstructuredGrid* grid, int samplesPerEdge, vtkPolyData* edges);

// Adds the mesh picture's actors to `renderer` and frames the camera on them.
void addMeshScene(vtkRenderer* renderer, vtkUnstructuredGrid* grid,
  const std::vector<Overlay>& overlays, const PictureOptions& options);

// An off-screen window of options' size holding one renderer with the mesh picture
// (needs an X display, e.g. under xvfb-run). Image tests compare it with a baseline.
void setUpMeshWindow(vtkRenderWindow* window, vtkUnstructuredGrid* grid,
  const std::vector<Overlay>& overlays, const PictureOptions& options);

// Renders off screen (needs an X display, e.g. under xvfb-run) and writes a PNG.
// Returns false, with a message on stderr, when the picture could not be written.
bool writeMeshPicture(vtkUnstructuredGrid* grid, const std::vector<Overlay>& overlays,
  const PictureOptions& options, const std::string& pngPath);

}

#endif
