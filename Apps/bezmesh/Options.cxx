// SPDX-License-Identifier: BSD-3-Clause
#include "Options.h"

#include "Failure.h"
#include "Files.h"

#include <getopt.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace bezmesh_cli
{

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
    { "dataset", "FILE", "", "dataset: point vectors from a .vtu, .vti (any VTK XML dataset) or legacy .vtk file (steady), or a time series, linear in time between its steps and refused outside them: a .pvd or a pattern such as flow_%04d.vtu (files from 0 or 1 to the first gap); quadratic cells use their own shape functions" },
    { "dataset-times", "T0,DT", "", "dataset: the times of a file pattern's steps, T0 + k DT (empty: each file's TimeValue)" },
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
    { "restart", "DIR|FRAME", "", "continue the run in folder DIR from its last complete frame, or from its frame DIR/frame_<step>.vtu (settings from DIR/settings.txt, overridden by the command line; see Restart below)" },
  };
  return specs;
}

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
     << "Outputs (in DIR): each file is written aside and renamed into place, so a run killed\n"
        "at any instant leaves only whole files, and they agree:\n"
        "  frame_<step>.vtu  the mesh after the step, with Time and Step in its field data\n"
        "  bezmesh.pvd       the frames on disk, with their times; each entry records the\n"
        "                    frame's size and checksum, bytes=\"N\" checksum=\"fnv1a64:H\" (H:\n"
        "                    the 16 hex digits of the 64-bit FNV-1a hash of its bytes)\n"
        "  stats.csv         one row per step, rewritten with each frame: up to the last\n"
        "                    frame's row (the next frame's, if the run was killed between\n"
        "                    writing the frame and listing it)\n"
        "  settings.txt      every setting but --output and --restart, name=value\n"
        "Restart:\n"
        "  --restart DIR     continues from the last frame bezmesh.pvd lists; one that is\n"
        "                    missing or incomplete is passed over for the one before it,\n"
        "                    with a line on stderr\n"
        "  --restart FRAME   continues from that frame, which bezmesh.pvd must list\n"
        "  A frame whose size or checksum differs from its entry (incomplete or edited) is\n"
        "  refused with a message naming it. stats.csv and bezmesh.pvd are cut at the frame;\n"
        "  with the same settings the continuation equals the uninterrupted run bit for bit.\n\n"
     << "Exit status (every failure is one line on stderr):\n"
        "  0  success\n"
        "  1  bad input: a boundary, dataset or restart frame that cannot be used (a dataset\n"
        "     with a NaN or infinite vector names the point; a frame that is not listed,\n"
        "     incomplete or edited is named), a failed triangulation, an output that cannot\n"
        "     be written, or a failed step (the outputs end with the last good step's frame)\n"
        "  2  bad command line: an unknown option or value, an --end-time before the start\n"
        "     time (0, or the frame's time with --restart), or a --max-size that needs more\n"
        "     vertex insertions than --triangulation-insertions allows (said before meshing,\n"
        "     with the fewest triangles it needs)\n";
}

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
  std::ostringstream out;
  out << "# bezmesh settings of the run in this folder; --restart reads them.\n";
  for (const auto& [name, value] : values)
  {
    if (name != "restart" && name != "output")
    {
      out << name << "=" << value << "\n";
    }
  }
  bezmesh_outputs::writeFileAtomically(directory + "/" + SettingsFile, out.str());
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

} // namespace bezmesh_cli
