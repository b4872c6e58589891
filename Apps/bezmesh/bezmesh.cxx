// bezmesh: a Bezmesh simulation from the shell, without ParaView (issue 5, "Command line").
//
//   bezmesh --shape cell --copies 6 --rows 2 --flow cylinder --radius 6 --end-time 2 --output run
//   bezmesh --restart run/frame_000040.vtu --end-time 4
//
// A boundary (built-in shape or file, possibly copied on a grid) is triangulated with
// curved elements, then carried by a flow with maintenance at every step
// (bezmesh::MeshSimulation). Output folder: frame_<step>.vtu frames (GridFromMesh, Time
// and Step in field data), bezmesh.pvd (the series, for ParaView), stats.csv (one row per
// step) and settings.txt (every setting, one "name=value" line each). --help lists every
// option with its default.
//
// Restart: --restart DIR/frame_<step>.vtu reads DIR/settings.txt, applies the command line
// on top of it, reads the frame (mesh, Time, Step), truncates stats.csv and bezmesh.pvd to
// the steps up to the frame's and continues in DIR. The state after every step is made
// canonical (bezmesh::canonicalMesh: the mesh exactly as a frame gives it back), so the
// continuation equals an uninterrupted run bit for bit.
#include "vtkBezmeshArrays.h"
#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlow.h"

#include "Geometry/BoundaryFile.h"
#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Operations/Triangulate.h"
#include "Operations/TriangulationDemand.h"
#include "Simulation/Simulation.h"

#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <getopt.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// A failure the user can fix: printed as one line, exit status 1 (2 for usage errors).
struct Failure : std::runtime_error
{
  Failure(const std::string& message, int code = 1)
    : std::runtime_error(message)
    , Code(code)
  {
  }
  int Code;
};

// ---------------------------------------------------------------------------------------
// Options: every one takes a value and has a default; values stay strings until the
// settings are built, so that settings.txt reproduces them exactly.
struct OptionSpec
{
  const char* name;
  const char* value; // placeholder in --help
  const char* defaultValue;
  const char* help;
};

const std::vector<OptionSpec>& optionSpecs()
{
  static const std::vector<OptionSpec> specs = {
    // Boundary
    { "shape", "NAME", "cell", "boundary: circle, ellipse, cell (Evans-Fung red blood cell), rectangle, or file=PATH (a bezmesh-boundary file)" },
    { "control-points", "N", "24", "de Boor points of circle, ellipse and cell" },
    { "cell-knots", "KIND", "uniform", "cell: knots uniform in the outline's angle, or equal-error (every piece about the same error: fewer control points for an accuracy)" },
    { "circle-radius", "R", "1", "circle radius" },
    { "semi-axes", "A,B", "2,1", "ellipse semi-axes along x and y" },
    { "box", "W,H", "4,2", "rectangle width and height" },
    { "pieces", "NX,NY", "4,2", "rectangle: pieces of each side along x and y" },
    { "shape-centre", "X,Y", "0,0", "where the shape's centre goes" },
    { "shape-rotation", "DEG", "0", "rotation of the shape, degrees counter-clockwise" },
    { "shape-scale", "S", "1", "scale of the shape (> 0)" },
    { "copies", "N", "1", "number of copies of each loop, on a grid of --rows rows" },
    { "rows", "N", "1", "rows of the copy grid (must divide --copies)" },
    { "spacing", "X,Y", "10,10", "distance between neighbouring copies along x and y" },
    { "copy-rotation", "DEG", "0", "copy k is rotated by k times this about --shape-centre" },
    // Mesh
    { "max-size", "H", "0", "longest logical edge (0: no size bound), triangulation and maintenance" },
    { "min-angle", "RAD", "0.45", "smallest logical angle wanted, radians (at most 0.6)" },
    { "max-boundary-turn", "RAD", "0.25", "largest turn of a boundary piece, radians" },
    { "triangulation-insertions", "N", "1000000", "budget: vertices the first triangulation may insert (and 10 visits of a triangle each)" },
    // Flow
    { "flow", "NAME", "rotation", "uniform, rotation, shear, cylinder, channel, vortex, formula or dataset" },
    { "velocity", "U,V", "1,0", "uniform: the velocity" },
    { "omega", "W", "1", "rotation: angular velocity (counter-clockwise > 0)" },
    { "centre", "X,Y", "0,0", "rotation: centre; cylinder, channel: the cylinder's centre" },
    { "rate", "S", "1", "shear: u = (S y, 0)" },
    { "speed", "U", "1", "cylinder, channel: free-stream speed along x" },
    { "radius", "A", "1", "cylinder, channel: cylinder radius" },
    { "half-width", "H", "4", "channel: half width of the channel |y - cy| <= H" },
    { "images", "K", "10", "channel: image doublets on each side (-1: closed form)" },
    { "period", "T", "8", "vortex: period of the reversed single vortex" },
    { "u", "EXPR", "-y", "formula: u(x, y, t), ParaView Calculator syntax" },
    { "v", "EXPR", "x", "formula: v(x, y, t)" },
    { "dataset", "FILE", "", "dataset: a .vtu, .vti (any VTK XML dataset) or legacy .vtk file with point vectors" },
    { "vectors", "NAME", "", "dataset: the point vector array (empty: the active vectors)" },
    // Time
    { "end-time", "T", "1", "the run ends at this time (the last step is shortened to land on it)" },
    { "dt", "DT", "0.01", "time step" },
    { "integrator", "NAME", "rk4", "rk4 or adaptive (Dormand-Prince 5(4))" },
    { "tolerance", "TOL", "1e-8", "adaptive: absolute and relative tolerance" },
    { "max-sub-steps", "N", "64", "accepted advection sub-steps per step" },
    { "sub-step-maintenance", "on|off", "on", "flips and smoothing between the sub-steps of a step" },
    // Maintenance
    { "coarsen-every", "N", "10", "coarsen after every N-th step (0: never)" },
    { "flip", "on|off", "on", "maintenance: Delaunay flips" },
    { "smooth", "on|off", "on", "maintenance: control-point smoothing" },
    { "refine", "on|off", "on", "maintenance: refinement (circumcentres, boundary splits)" },
    { "smoothing-threshold", "X", "0.5", "smooth where max |det J / (2A) - 1| exceeds X" },
    { "smoothing-improve", "on|off", "on", "smoothing: also improve valid stars" },
    { "smoothing-evaluations", "N", "400", "smoothing: objective evaluations per NLopt run" },
    { "smoothing-tolerance", "X", "1e-9", "smoothing: relative position tolerance" },
    { "smoothing-backtracks", "N", "30", "smoothing: step halvings" },
    { "subdivision-budget", "N", "1000", "sub-triangles of a smoothing validity certificate" },
    { "max-flips", "N", "1000000", "budget: flips per maintenance call" },
    { "max-insertions", "N", "100000", "budget: insertions per maintenance call" },
    { "coarsening-scale", "X", "1", "coarsening: ball radius scale beta" },
    { "coarsening-grading", "G", "0.5", "coarsening: grading of the default spacing" },
    { "max-deletions", "N", "1000000", "budget: deletions per coarsening" },
    { "boundary-tolerance", "X", "1e-6", "boundary tolerance relative to each curve's size: refit residual per distance travelled, and coarsening (0: no tracking splits, coarsening keeps the boundary)" },
    { "collisions", "on|off", "on", "fail a step where objects collide or pinch" },
    { "check", "on|off", "on", "check every mesh invariant after each step" },
    // Output
    { "output", "DIR", "bezmesh-output", "output folder (created); ignored with --restart" },
    { "every", "N", "1", "write a frame every N steps (and the last one)" },
    { "restart", "FRAME", "", "continue from DIR/frame_<step>.vtu written by bezmesh (settings from DIR/settings.txt, overridden by the command line)" },
  };
  return specs;
}

using Values = std::map<std::string, std::string>;

void printHelp(std::ostream& os)
{
  os << "Usage: bezmesh [OPTION=VALUE | OPTION VALUE]...\n"
        "Meshes a boundary with curved (quadratic Bezier) triangles and carries it in a flow,\n"
        "writing DIR/frame_<step>.vtu, DIR/bezmesh.pvd (open it in ParaView), DIR/stats.csv\n"
        "(step,time,triangles,vertices,min_angle_deg,min_jacobian,area_<loop>...,flips,\n"
        "insertions,deletions,smoothings,sub_steps,refused_flips,refused_insertions,\n"
        "boundary_residual,markers_<loop>...) and DIR/settings.txt.\n\n"
        "Options (default in brackets):\n";
  for (const OptionSpec& spec : optionSpecs())
  {
    std::string left = std::string("  --") + spec.name + " " + spec.value;
    os << std::left << std::setw(34) << left << " " << spec.help << " [" << spec.defaultValue << "]\n";
  }
  os << std::left << std::setw(34) << "  --help" << " this text\n\n"
     << "Exit status (every failure is one line on stderr):\n"
        "  0  success\n"
        "  1  bad input: a boundary, dataset or restart frame that cannot be used (a dataset\n"
        "     with a NaN or infinite vector names the point), a failed triangulation, or a\n"
        "     failed step (the frames written so far stay)\n"
        "  2  bad command line: an unknown option or value, an --end-time before the start\n"
        "     time (0, or the frame's time with --restart), or a --max-size that needs more\n"
        "     vertex insertions than --triangulation-insertions allows (said before meshing,\n"
        "     with the fewest triangles it needs)\n";
}

// Options of argv, in order (getopt_long: --name value or --name=value).
std::vector<std::pair<std::string, std::string>> parseCommandLine(int argc, char* argv[], bool& help)
{
  std::vector<option> options;
  for (const OptionSpec& spec : optionSpecs())
  {
    options.push_back({ spec.name, required_argument, nullptr, 0 });
  }
  options.push_back({ "help", no_argument, nullptr, 'h' });
  options.push_back({ nullptr, 0, nullptr, 0 });
  std::vector<std::pair<std::string, std::string>> given;
  opterr = 0;
  optind = 1;
  int index = -1;
  help = false;
  for (int c; (c = getopt_long(argc, argv, ":h", options.data(), &index)) != -1; index = -1)
  {
    if (c == 'h')
    {
      help = true;
    }
    else if (c == 0)
    {
      given.emplace_back(options[index].name, optarg);
    }
    else if (c == ':')
    {
      throw Failure(std::string("option '") + argv[optind - 1] + "' needs a value (try --help)", 2);
    }
    else
    {
      throw Failure(std::string("unknown option '") + argv[optind - 1] + "' (try --help)", 2);
    }
  }
  if (optind < argc)
  {
    throw Failure(std::string("unexpected argument '") + argv[optind] + "' (try --help)", 2);
  }
  return given;
}

Values defaults()
{
  Values values;
  for (const OptionSpec& spec : optionSpecs())
  {
    values[spec.name] = spec.defaultValue;
  }
  return values;
}

// --- Value conversion: the whole string must be the number ------------------------------
double number(const Values& values, const std::string& name)
{
  const std::string& text = values.at(name);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw Failure("--" + name + ": '" + text + "' is not a finite number", 2);
  }
  return value;
}

long integer(const Values& values, const std::string& name)
{
  const std::string& text = values.at(name);
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
  {
    throw Failure("--" + name + ": '" + text + "' is not an integer", 2);
  }
  return value;
}

bezmesh::Point2 pair(const Values& values, const std::string& name)
{
  const std::string& text = values.at(name);
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos)
  {
    throw Failure("--" + name + ": '" + text + "' is not a pair X,Y", 2);
  }
  Values parts{ { name, text.substr(0, comma) } };
  const double x = number(parts, name);
  parts[name] = text.substr(comma + 1);
  const double y = number(parts, name);
  return bezmesh::Point2(x, y);
}

bool flag(const Values& values, const std::string& name)
{
  const std::string& text = values.at(name);
  if (text == "on" || text == "1" || text == "yes" || text == "true")
  {
    return true;
  }
  if (text == "off" || text == "0" || text == "no" || text == "false")
  {
    return false;
  }
  throw Failure("--" + name + ": '" + text + "' is not on or off", 2);
}

// --- Files ------------------------------------------------------------------------------
bool exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

// mkdir -p.
void makeDirectory(const std::string& path)
{
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1))
  {
    const std::string prefix = path.substr(0, slash);
    if (!prefix.empty() && !exists(prefix) && ::mkdir(prefix.c_str(), 0777) != 0)
    {
      throw Failure("cannot create the output folder '" + path + "'");
    }
    if (slash == std::string::npos)
    {
      return;
    }
  }
}

std::string directoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string frameName(long step)
{
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06ld.vtu", step);
  return name;
}

// Text that reads back to the same double (17 significant digits).
std::string exact(double value)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// The shortest text that reads back to the same double (0.2, not exact's
// 0.20000000000000001), for messages.
std::string readable(double value)
{
  char text[64];
  for (int digits = 1;; ++digits)
  {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (digits >= 17 || std::strtod(text, nullptr) == value)
    {
      return text;
    }
  }
}

const char* const SettingsFile = "settings.txt";

void writeSettings(const std::string& directory, const Values& values)
{
  std::ofstream out(directory + "/" + SettingsFile);
  out << "# bezmesh settings of the run in this folder; --restart reads them.\n";
  for (const auto& [name, value] : values)
  {
    if (name != "restart" && name != "output")
    {
      out << name << "=" << value << "\n";
    }
  }
  if (!out)
  {
    throw Failure("cannot write " + directory + "/" + SettingsFile);
  }
}

void readSettings(const std::string& path, Values& values)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Failure("--restart: cannot read the settings file '" + path + "'");
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    const std::size_t equals = line.find('=');
    const std::string name = line.substr(0, equals);
    if (equals == std::string::npos || values.count(name) == 0)
    {
      throw Failure(path + ": line " + std::to_string(number) + " is not a setting: '" + line + "'");
    }
    values[name] = line.substr(equals + 1);
  }
}

// --- Boundary ---------------------------------------------------------------------------
bezmesh::BoundaryLoop builtInLoop(const Values& values, const std::string& shape)
{
  const int n = static_cast<int>(integer(values, "control-points"));
  if (shape == "circle")
  {
    return bezmesh::BoundaryLoop{ { bezmesh::circleSpline(
      bezmesh::Point2::Zero(), number(values, "circle-radius"), n) } };
  }
  if (shape == "ellipse")
  {
    const bezmesh::Point2 axes = pair(values, "semi-axes");
    return bezmesh::BoundaryLoop{ { bezmesh::ellipseSpline(
      bezmesh::Point2::Zero(), axes.x(), axes.y(), 0.0, n) } };
  }
  if (shape == "cell")
  {
    bezmesh::RedBloodCellOptions options;
    options.controlPoints = n;
    const std::string& knots = values.at("cell-knots");
    if (knots != "uniform" && knots != "equal-error")
    {
      throw Failure("--cell-knots: unknown kind '" + knots + "' (uniform or equal-error)", 2);
    }
    options.knots = knots == "equal-error" ? bezmesh::RedBloodCellKnots::EqualError
                                           : bezmesh::RedBloodCellKnots::UniformInPhi;
    const bezmesh::RedBloodCellFit fit = bezmesh::redBloodCell(options);
    if (!fit.spline)
    {
      throw Failure("--shape cell: " + fit.status.message());
    }
    return bezmesh::BoundaryLoop{ { *fit.spline } };
  }
  if (shape == "rectangle")
  {
    const bezmesh::Point2 box = pair(values, "box");
    const bezmesh::Point2 pieces = pair(values, "pieces");
    if (pieces.x() != std::floor(pieces.x()) || pieces.y() != std::floor(pieces.y()))
    {
      throw Failure("--pieces: whole numbers wanted", 2);
    }
    return bezmesh::rectangleLoop(-0.5 * box, 0.5 * box, static_cast<int>(pieces.x()),
      static_cast<int>(pieces.y()));
  }
  throw Failure("--shape: unknown shape '" + shape +
      "' (circle, ellipse, cell, rectangle or file=PATH)", 2);
}

bezmesh::Boundary makeBoundary(const Values& values)
{
  const std::string shape = values.at("shape");
  bezmesh::Placement placement;
  placement.centre = pair(values, "shape-centre");
  placement.rotation = number(values, "shape-rotation") * Pi / 180.0;
  placement.scale = number(values, "shape-scale");
  bezmesh::Boundary loops;
  if (shape.rfind("file=", 0) == 0)
  {
    const std::string path = shape.substr(5);
    if (!exists(path))
    {
      throw Failure("--shape: no such file '" + path + "'");
    }
    const bezmesh::BoundaryReadResult read = bezmesh::readBoundaryFile(path);
    if (!read.status.isOk())
    {
      throw Failure(path + ": " + read.status.message());
    }
    for (const bezmesh::BoundaryLoop& loop : read.boundary)
    {
      loops.push_back(bezmesh::placeLoop(loop, placement));
    }
  }
  else
  {
    loops.push_back(bezmesh::placeLoop(builtInLoop(values, shape), placement));
  }

  const long copies = integer(values, "copies");
  const long rows = integer(values, "rows");
  if (copies < 1 || rows < 1 || copies % rows != 0)
  {
    throw Failure("--copies must be >= 1 and a multiple of --rows (>= 1)", 2);
  }
  bezmesh::CopyLayout layout;
  layout.columns = static_cast<int>(copies / rows);
  layout.rows = static_cast<int>(rows);
  layout.spacing = pair(values, "spacing");
  layout.rotationPerCopy = number(values, "copy-rotation") * Pi / 180.0;
  layout.pivot = placement.centre;
  bezmesh::Boundary boundary;
  for (const bezmesh::BoundaryLoop& loop : loops)
  {
    for (bezmesh::BoundaryLoop& copy : bezmesh::copyLoop(loop, layout))
    {
      boundary.push_back(std::move(copy));
    }
  }
  const bezmesh::Status checked = bezmesh::checkBoundary(boundary);
  if (!checked.isOk())
  {
    throw Failure("the boundary is not valid: " + checked.message());
  }
  return boundary;
}

bezmesh::TriangulationSettings triangulationSettings(const Values& values)
{
  bezmesh::TriangulationSettings settings;
  settings.refinement.minAngle = number(values, "min-angle");
  settings.refinement.maxSize = number(values, "max-size");
  settings.refinement.maxBoundaryTurn = number(values, "max-boundary-turn");
  const long insertions = integer(values, "triangulation-insertions");
  constexpr long perInsertion = bezmesh::RefinementSettings::IterationsPerInsertion;
  if (insertions < 1 || insertions > std::numeric_limits<long>::max() / perInsertion)
  {
    throw Failure("--triangulation-insertions must be >= 1", 2);
  }
  settings.refinement.setInsertionBudget(insertions);
  return settings;
}

// A size bound that needs more vertices than the first triangulation may insert is a usage
// error, found before meshing in time linear in the boundary's pieces instead of after the
// whole budget is spent. The figures are proved lower bounds
// (Operations/TriangulationDemand.h), so a triangulation that could meet the bound is never
// refused; a boundary the triangulation refuses anyway is left to it.
void requireSizeBoundWithinBudget(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings)
{
  const bezmesh::TriangulationDemand demand = bezmesh::triangulationDemand(boundary, settings);
  if (!demand.status.isOk() || !demand.exceedsInsertionBudget)
  {
    return;
  }
  char message[512];
  std::snprintf(message, sizeof message,
    "--max-size %s needs at least %.3g triangles (meshed area %.6g, at most %.3g per "
    "triangle) and %.3g vertex insertions, more than --triangulation-insertions %ld; raise "
    "--max-size or --triangulation-insertions",
    readable(settings.refinement.maxSize).c_str(), demand.fewestTriangles, demand.meshedArea,
    std::sqrt(3.0) / 4.0 * settings.refinement.maxSize * settings.refinement.maxSize,
    demand.fewestInsertions, settings.refinement.maxInsertions);
  throw Failure(message, 2);
}

bezmesh::CurvedMesh triangulateBoundary(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings)
{
  bezmesh::TriangulationResult result = bezmesh::triangulate(boundary, settings);
  const bool budgetHit = result.status.code() == bezmesh::StatusCode::BudgetExhausted;
  const std::string remedy = budgetHit ? " (raise --triangulation-insertions)" : "";
  if (result.mesh.triangleCount() == 0)
  {
    throw Failure("triangulation failed: " + result.status.message() + remedy);
  }
  if (budgetHit)
  {
    // A valid mesh, coarser than asked: the simulation can run on it, the user must know.
    std::cerr << "bezmesh: warning: " << result.status.message()
              << "; the first mesh may not meet --min-angle and --max-size everywhere" << remedy
              << "\n";
  }
  return std::move(result.mesh);
}

// A run ends at or after its start: t = 0, or the frame's time with --restart.
void requireEndNotBeforeStart(double endTime, double startTime, const std::string& restart)
{
  if (endTime >= startTime)
  {
    return;
  }
  throw Failure("--end-time " + readable(endTime) + " is before the start time " +
      readable(startTime) + (restart.empty() ? "" : " of the frame '" + restart + "'"),
    2);
}

// --- Flow -------------------------------------------------------------------------------
vtkSmartPointer<vtkDataSet> readDataSet(const std::string& path)
{
  if (path.empty())
  {
    throw Failure("--flow dataset needs --dataset FILE", 2);
  }
  if (!exists(path))
  {
    throw Failure("--dataset: no such file '" + path + "'");
  }
  vtkSmartPointer<vtkDataSet> data;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".vtk") == 0)
  {
    vtkNew<vtkDataSetReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = vtkDataSet::SafeDownCast(reader->GetOutput());
  }
  if (!data || data->GetNumberOfCells() == 0)
  {
    throw Failure("--dataset: '" + path + "' could not be read as a dataset with cells");
  }
  return data;
}

int flowType(const std::string& name)
{
  const std::map<std::string, int> types = { { "uniform", vtkBezmeshFlowTypes::UNIFORM },
    { "rotation", vtkBezmeshFlowTypes::RIGID_ROTATION }, { "shear", vtkBezmeshFlowTypes::SHEAR },
    { "cylinder", vtkBezmeshFlowTypes::CYLINDER_FLOW },
    { "channel", vtkBezmeshFlowTypes::CHANNEL_CYLINDER_FLOW },
    { "vortex", vtkBezmeshFlowTypes::REVERSED_VORTEX }, { "formula", vtkBezmeshFlowTypes::FORMULA },
    { "dataset", vtkBezmeshFlowTypes::DATA_SET } };
  const auto found = types.find(name);
  if (found == types.end())
  {
    throw Failure("--flow: unknown flow '" + name +
        "' (uniform, rotation, shear, cylinder, channel, vortex, formula, dataset)", 2);
  }
  return found->second;
}

vtkBezmeshFlow::Parameters flowParameters(const Values& values)
{
  vtkBezmeshFlow::Parameters p;
  p.FlowType = flowType(values.at("flow"));
  const bezmesh::Point2 velocity = pair(values, "velocity");
  p.Velocity[0] = velocity.x();
  p.Velocity[1] = velocity.y();
  p.Omega = number(values, "omega");
  const bezmesh::Point2 centre = pair(values, "centre");
  p.Center[0] = centre.x();
  p.Center[1] = centre.y();
  p.ShearRate = number(values, "rate");
  p.FreeStreamSpeed = number(values, "speed");
  p.CylinderRadius = number(values, "radius");
  p.ChannelHalfWidth = number(values, "half-width");
  p.NumberOfImages = static_cast<int>(integer(values, "images"));
  p.VortexPeriod = number(values, "period");
  p.UFormula = values.at("u");
  p.VFormula = values.at("v");
  p.VectorArrayName = values.at("vectors");
  const std::string integrator = values.at("integrator");
  if (integrator != "rk4" && integrator != "adaptive")
  {
    throw Failure("--integrator: '" + integrator + "' is not rk4 or adaptive", 2);
  }
  p.Integrator = integrator == "adaptive" ? vtkBezmeshFlowTypes::ADAPTIVE : vtkBezmeshFlowTypes::RK4;
  p.AdaptiveTolerance = number(values, "tolerance");
  p.MaximumSubSteps = static_cast<int>(integer(values, "max-sub-steps"));
  return p;
}

// --- Simulation settings ----------------------------------------------------------------
bezmesh::SimulationSettings simulationSettings(const Values& values, const vtkBezmeshFlow::Parameters& flow)
{
  bezmesh::SimulationSettings s;
  s.dt = number(values, "dt");
  s.advection = vtkBezmeshFlow::AdvectionOptions(flow);
  s.coarsenEvery = static_cast<int>(integer(values, "coarsen-every"));
  s.maintainBetweenSubSteps = flag(values, "sub-step-maintenance");
  s.detectCollisions = flag(values, "collisions");
  s.checkEveryStep = flag(values, "check");
  s.parallelFor = vtkBezmeshFlow::SMPParallelFor();
  bezmesh::MaintenanceSettings& m = s.maintenance;
  m.minAngle = number(values, "min-angle");
  m.maxSize = number(values, "max-size");
  m.maxBoundaryTurn = number(values, "max-boundary-turn");
  m.flip = flag(values, "flip");
  m.smooth = flag(values, "smooth");
  m.refine = flag(values, "refine");
  m.smoothing.curvatureThreshold = number(values, "smoothing-threshold");
  m.smoothing.improve = flag(values, "smoothing-improve");
  m.smoothing.maxEvaluations = static_cast<int>(integer(values, "smoothing-evaluations"));
  m.smoothing.positionTolerance = number(values, "smoothing-tolerance");
  m.smoothing.maxBacktracks = static_cast<int>(integer(values, "smoothing-backtracks"));
  m.smoothing.validity.maxSubTriangles = static_cast<int>(integer(values, "subdivision-budget"));
  m.maxFlips = integer(values, "max-flips");
  m.maxInsertions = integer(values, "max-insertions");
  m.coarsening.spacingScale = number(values, "coarsening-scale");
  m.coarsening.grading = number(values, "coarsening-grading");
  m.coarsening.maxDeletions = static_cast<int>(integer(values, "max-deletions"));
  m.boundaryTolerance = number(values, "boundary-tolerance");
  return s;
}

// --- Outputs ----------------------------------------------------------------------------
class Outputs
{
public:
  Outputs(std::string directory, int objects)
    : Directory(std::move(directory))
    , Objects(objects)
  {
  }

  // A fresh run: new CSV with its header, empty series.
  void start()
  {
    std::ofstream csv(this->csvPath(), std::ios::trunc);
    csv << "step,time,triangles,vertices,min_angle_deg,min_jacobian";
    for (int k = 0; k < this->Objects; ++k)
    {
      csv << ",area_" << k;
    }
    csv << ",flips,insertions,deletions,smoothings,sub_steps,refused_flips,refused_insertions,"
           "boundary_residual";
    for (int k = 0; k < this->Objects; ++k)
    {
      csv << ",markers_" << k;
    }
    csv << "\n";
    if (!csv)
    {
      throw Failure("cannot write " + this->csvPath());
    }
  }

  // A restart at `step`: keep the CSV rows and series entries up to that step.
  void resume(long step)
  {
    std::ifstream in(this->csvPath());
    if (!in)
    {
      throw Failure("--restart: cannot read " + this->csvPath());
    }
    std::vector<std::string> kept;
    std::string line;
    while (std::getline(in, line))
    {
      if (kept.empty() || std::strtol(line.c_str(), nullptr, 10) <= step)
      {
        kept.push_back(line);
      }
    }
    in.close();
    std::ofstream csv(this->csvPath(), std::ios::trunc);
    for (const std::string& row : kept)
    {
      csv << row << "\n";
    }
    std::ifstream pvd(this->pvdPath());
    while (std::getline(pvd, line))
    {
      const std::size_t at = line.find("file=\"frame_");
      if (at == std::string::npos)
      {
        continue;
      }
      const long frameStep = std::strtol(line.c_str() + at + 12, nullptr, 10);
      if (frameStep <= step)
      {
        this->Series.push_back(line);
      }
    }
  }

  void row(long step, double time, const bezmesh::MeshStatistics& statistics,
    const bezmesh::StepReport* report)
  {
    std::ofstream csv(this->csvPath(), std::ios::app);
    csv << step << "," << exact(time) << "," << statistics.triangles << "," << statistics.vertices
        << "," << exact(statistics.minAngle * 180.0 / Pi) << "," << exact(statistics.minJacobian);
    for (int k = 0; k < this->Objects; ++k)
    {
      const double area = k < static_cast<int>(statistics.objectAreas.size())
        ? statistics.objectAreas[k]
        : std::nan("");
      csv << "," << exact(area);
    }
    const bezmesh::MaintenanceReport none;
    const bezmesh::MaintenanceReport& m = report ? report->maintenance : none;
    csv << "," << m.flips << "," << (m.circumcentres + m.boundarySplits) << ","
        << (m.deletions + m.boundaryDeletions) << "," << m.smoothings << ","
        << (report ? report->advection.subSteps : 0) << "," << m.refusedFlips << ","
        << m.refusedInsertions << "," << exact(report ? report->advection.maxRefitResidual : 0.0);
    for (int k = 0; k < this->Objects; ++k)
    {
      const bool known = k < static_cast<int>(statistics.objectMarkers.size());
      csv << "," << (known ? statistics.objectMarkers[k] : 0);
    }
    csv << "\n";
  }

  void frame(const bezmesh::CurvedMesh& mesh, double time, long step)
  {
    vtkSmartPointer<vtkUnstructuredGrid> grid = vtkBezmeshConversion::GridFromMesh(mesh);
    vtkBezmeshFlow::SetTimeAndStep(grid, time, step);
    const std::string name = frameName(step);
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName((this->Directory + "/" + name).c_str());
    writer->SetInputData(grid);
    if (writer->Write() != 1)
    {
      throw Failure("cannot write " + this->Directory + "/" + name);
    }
    this->Series.push_back(
      "    <DataSet timestep=\"" + exact(time) + "\" part=\"0\" file=\"" + name + "\"/>");
    std::ofstream pvd(this->pvdPath(), std::ios::trunc);
    pvd << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (const std::string& entry : this->Series)
    {
      pvd << entry << "\n";
    }
    pvd << "  </Collection>\n</VTKFile>\n";
  }

private:
  std::string csvPath() const { return this->Directory + "/stats.csv"; }
  std::string pvdPath() const { return this->Directory + "/bezmesh.pvd"; }

  std::string Directory;
  int Objects;
  std::vector<std::string> Series;
};

class Progress
{
public:
  Progress(double start, double end)
    : Start(start)
    , End(end)
    , Terminal(::isatty(2) != 0)
    , Last(std::chrono::steady_clock::now())
  {
  }

  // residual: the step's largest boundary refit residual (relative); refused: its flips
  // and insertions that no certified operation could do.
  void update(long step, double time, int triangles, double residual, long refused)
  {
    const double fraction = this->End > this->Start ? (time - this->Start) / (this->End - this->Start) : 1.0;
    if (this->Terminal)
    {
      const int width = 40;
      const int filled = static_cast<int>(fraction * width + 0.5);
      std::fprintf(stderr, "\r[%s%s] %3d%%  step %ld  t = %.6g  %d triangles  residual %.1e  refused %ld ",
        std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
        static_cast<int>(100.0 * fraction + 0.5), step, time, triangles, residual, refused);
      std::fflush(stderr);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - this->Last >= std::chrono::seconds(5) || fraction >= 1.0)
    {
      std::fprintf(stderr,
        "bezmesh: step %ld, t = %.6g (%d%%), %d triangles, boundary residual %.1e, refused %ld\n",
        step, time, static_cast<int>(100.0 * fraction + 0.5), triangles, residual, refused);
      this->Last = now;
    }
  }

  void finish()
  {
    if (this->Terminal)
    {
      std::fprintf(stderr, "\n");
    }
  }

private:
  double Start;
  double End;
  bool Terminal;
  std::chrono::steady_clock::time_point Last;
};

bezmesh::CurvedMesh readFrame(const std::string& path, double& time, long& step)
{
  if (!exists(path))
  {
    throw Failure("--restart: no such frame '" + path + "'");
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  bezmesh::CurvedMesh mesh;
  std::string error;
  vtkIdType frameStep = 0;
  if (!vtkBezmeshConversion::MeshFromGrid(reader->GetOutput(), mesh, error) ||
    !vtkBezmeshFlow::GetTimeAndStep(reader->GetOutput(), time, frameStep, error))
  {
    throw Failure("--restart: '" + path + "' is not a bezmesh frame: " + error);
  }
  step = static_cast<long>(frameStep);
  return mesh;
}

int run(int argc, char* argv[])
{
  bool help = false;
  const auto given = parseCommandLine(argc, argv, help);
  if (help)
  {
    printHelp(std::cout);
    return 0;
  }
  Values values = defaults();
  std::string restart;
  for (const auto& [name, value] : given)
  {
    if (name == "restart")
    {
      restart = value;
    }
  }
  std::string directory;
  if (!restart.empty())
  {
    if (!exists(restart))
    {
      throw Failure("--restart: no such frame '" + restart + "'");
    }
    directory = directoryOf(restart);
    readSettings(directory + "/" + SettingsFile, values);
  }
  for (const auto& [name, value] : given)
  {
    values[name] = value;
  }
  if (restart.empty())
  {
    directory = values.at("output");
  }

  // Everything is checked before anything is written.
  const vtkBezmeshFlow::Parameters flow = flowParameters(values);
  const bezmesh::SimulationSettings settings = simulationSettings(values, flow);
  const double endTime = number(values, "end-time");
  const long every = integer(values, "every");
  if (every < 1)
  {
    throw Failure("--every must be >= 1", 2);
  }
  double time = 0.0;
  long step = 0;
  bezmesh::Boundary boundary;
  bezmesh::TriangulationSettings triangulation;
  bezmesh::CurvedMesh mesh;
  if (restart.empty())
  {
    requireEndNotBeforeStart(endTime, time, restart);
    boundary = makeBoundary(values);
    triangulation = triangulationSettings(values);
    requireSizeBoundWithinBudget(boundary, triangulation);
  }
  else
  {
    mesh = readFrame(restart, time, step);
    requireEndNotBeforeStart(endTime, time, restart);
  }
  vtkSmartPointer<vtkDataSet> data;
  if (flow.FlowType == vtkBezmeshFlowTypes::DATA_SET)
  {
    data = readDataSet(values.at("dataset"));
  }
  std::string error;
  const std::unique_ptr<bezmesh::VelocityField> field = vtkBezmeshFlow::CreateField(flow, data, error);
  if (!field)
  {
    const bool dataset = flow.FlowType == vtkBezmeshFlowTypes::DATA_SET;
    throw Failure(
      (dataset ? "--dataset '" + values.at("dataset") + "'" : "--flow " + values.at("flow")) +
      ": " + error);
  }

  if (restart.empty())
  {
    mesh = triangulateBoundary(boundary, triangulation);
  }
  // The same certificate budget on both paths (a frame does not carry it).
  mesh.setValidityOptions(bezmesh::SubdivisionOptions());
  std::unique_ptr<bezmesh::MeshSimulation> simulation;
  try
  {
    simulation = std::make_unique<bezmesh::MeshSimulation>(
      bezmesh::canonicalMesh(mesh), settings, time, static_cast<int>(step));
  }
  catch (const bezmesh::InputError& e)
  {
    throw Failure(std::string("bad settings: ") + e.what(), 2);
  }

  makeDirectory(directory);
  Outputs outputs(directory, simulation->mesh().loopCount());
  writeSettings(directory, values);
  if (restart.empty())
  {
    outputs.start();
    outputs.row(0, time, bezmesh::meshStatistics(simulation->mesh()), nullptr);
    outputs.frame(simulation->mesh(), time, 0);
  }
  else
  {
    outputs.resume(step);
  }

  Progress progress(time, endTime);
  while (simulation->time() < endTime)
  {
    // One step (runTo lands the last one exactly on endTime), then the canonical state.
    const bezmesh::MeshSimulation::RunReport run =
      simulation->runTo(*field, endTime, [](const bezmesh::StepReport&) { return false; });
    if (!run.status.isOk())
    {
      progress.finish();
      throw Failure(run.status.message());
    }
    simulation = std::make_unique<bezmesh::MeshSimulation>(bezmesh::canonicalMesh(simulation->mesh()),
      settings, simulation->time(), simulation->step());
    const long done = simulation->step();
    const bezmesh::MeshStatistics statistics = bezmesh::meshStatistics(simulation->mesh());
    outputs.row(done, simulation->time(), statistics, &run.last);
    if (done % every == 0 || simulation->time() >= endTime)
    {
      outputs.frame(simulation->mesh(), simulation->time(), done);
    }
    const bezmesh::MaintenanceReport& maintained = run.last.maintenance;
    progress.update(done, simulation->time(), statistics.triangles,
      run.last.advection.maxRefitResidual, maintained.refusedFlips + maintained.refusedInsertions);
  }
  progress.finish();
  return 0;
}
} // namespace

// Objects are stepped in parallel on VTK's STDThread backend unless the user chose one
// (VTK_SMP_BACKEND_IN_USE); results are the same on any backend.
void useAllCores()
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 1, 0)
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
#endif
}

int main(int argc, char* argv[])
{
  useAllCores();
  try
  {
    return run(argc, argv);
  }
  catch (const Failure& failure)
  {
    std::cerr << "bezmesh: " << failure.what() << "\n";
    return failure.Code;
  }
  catch (const bezmesh::InputError& e)
  {
    std::cerr << "bezmesh: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "bezmesh: " << e.what() << "\n";
    return 1;
  }
}
