// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BoundaryFile.h"

#include "Geometry/OutlineFit.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
constexpr long long MaxCount = 10000000;

// A problem found while reading; caught once at the top, so that no partial boundary
// escapes.
struct ParseError
{
  int line;
  std::string message;
};

// One significant line: its number and its tokens (comments and blanks removed).
struct Line
{
  int number = 0;
  std::vector<std::string> tokens;
};

std::string joined(const std::vector<std::string>& tokens)
{
  std::string text;
  for (const std::string& t : tokens)
  {
    text += (text.empty() ? "" : " ") + t;
  }
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

class LineReader
{
public:
  explicit LineReader(std::istream& input)
    : Input(input)
  {
  }

  // Next significant line, or false at the end of the input.
  bool next(Line& line)
  {
    std::string text;
    while (std::getline(this->Input, text))
    {
      ++this->Count;
      const std::size_t hash = text.find('#');
      if (hash != std::string::npos)
      {
        text.erase(hash);
      }
      line.number = this->Count;
      line.tokens.clear();
      std::size_t at = 0;
      while (at < text.size())
      {
        const std::size_t start = text.find_first_not_of(" \t\r", at);
        if (start == std::string::npos)
        {
          break;
        }
        const std::size_t end = text.find_first_of(" \t\r", start);
        line.tokens.push_back(text.substr(start, end - start));
        at = end == std::string::npos ? text.size() : end;
      }
      if (!line.tokens.empty())
      {
        return true;
      }
    }
    if (this->Input.bad())
    {
      throw ParseError{ 0, "read error after line " + std::to_string(this->Count) };
    }
    return false;
  }

  // The next significant line; at the end of the input, an error saying what was missing.
  Line require(const std::string& expected)
  {
    Line line;
    if (!this->next(line))
    {
      throw ParseError{ this->Count + 1, "unexpected end of input: expected " + expected };
    }
    return line;
  }

  int lineCount() const { return this->Count; }

private:
  std::istream& Input;
  int Count = 0;
};

double parseNumber(const std::string& token, int line, const std::string& what)
{
  double value = 0.0;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
  {
    throw ParseError{ line, what + " '" + token + "' is out of the range of double" };
  }
  if (error != std::errc() || end != last)
  {
    throw ParseError{ line, what + " '" + token + "' is not a number" };
  }
  if (!std::isfinite(value))
  {
    throw ParseError{ line, what + " '" + token + "' is not finite" };
  }
  return value;
}

long long parseCount(const std::string& token, int line, const std::string& what,
  long long minimum)
{
  long long value = 0;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last)
  {
    throw ParseError{ line, what + " '" + token + "' is not an integer" };
  }
  if (value < minimum || value > MaxCount)
  {
    throw ParseError{ line, what + " " + token + " is out of range [" +
      std::to_string(minimum) + ", " + std::to_string(MaxCount) + "]" };
  }
  return value;
}

void requireTokenCount(const Line& line, std::size_t count, const std::string& form)
{
  if (line.tokens.size() != count)
  {
    throw ParseError{ line.number, "expected '" + form + "', got '" + joined(line.tokens) + "'" };
  }
}

void readHeader(LineReader& reader)
{
  Line line;
  if (!reader.next(line))
  {
    throw ParseError{ reader.lineCount() + 1,
      "empty input: expected the header 'bezmesh-boundary 1'" };
  }
  if (line.tokens[0] != "bezmesh-boundary")
  {
    throw ParseError{ line.number,
      "expected the header 'bezmesh-boundary 1', got '" + joined(line.tokens) + "'" };
  }
  requireTokenCount(line, 2, "bezmesh-boundary 1");
  if (line.tokens[1] != "1")
  {
    throw ParseError{ line.number, "unsupported format version '" + line.tokens[1] +
      "' (this reader knows version 1)" };
  }
}

PointList readPoints(LineReader& reader, long long count, const std::string& what,
  int curveLine)
{
  PointList points;
  for (long long i = 0; i < count; ++i)
  {
    const std::string expected = "'x y' for " + what + " " + std::to_string(i + 1) + " of " +
      std::to_string(count) + " of the curve on line " + std::to_string(curveLine);
    const Line line = reader.require(expected);
    if (line.tokens.size() != 2)
    {
      throw ParseError{ line.number, "expected 2 numbers " + expected + ", got '" +
        joined(line.tokens) + "'" };
    }
    points.emplace_back(parseNumber(line.tokens[0], line.number, "x coordinate"),
      parseNumber(line.tokens[1], line.number, "y coordinate"));
  }
  return points;
}

std::vector<double> readKnots(LineReader& reader, std::size_t count, int curveLine)
{
  const std::string expected = "'knots' with " + std::to_string(count) +
    " values for the curve on line " + std::to_string(curveLine);
  const Line line = reader.require(expected);
  if (line.tokens[0] != "knots")
  {
    throw ParseError{ line.number, "expected " + expected + ", got '" + joined(line.tokens) + "'" };
  }
  if (line.tokens.size() != count + 1)
  {
    throw ParseError{ line.number, "expected " + std::to_string(count) +
      " knots for the curve on line " + std::to_string(curveLine) + ", got " +
      std::to_string(line.tokens.size() - 1) };
  }
  std::vector<double> knots;
  knots.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    knots.push_back(
      parseNumber(line.tokens[i + 1], line.number, "knot " + std::to_string(i)));
    if (i > 0 && !(knots[i] > knots[i - 1]))
    {
      throw ParseError{ line.number, "knots must increase strictly: knot " +
        std::to_string(i) + " (" + line.tokens[i + 1] + ") is not greater than knot " +
        std::to_string(i - 1) + " (" + line.tokens[i] + ")" };
    }
  }
  return knots;
}

QuadraticBSpline readCurve(LineReader& reader, long long curvesInLoop, int loopLine)
{
  const Line line = reader.require("'curve closed|open|points ...' of the loop on line " +
    std::to_string(loopLine));
  if (line.tokens[0] != "curve")
  {
    throw ParseError{ line.number, "expected 'curve closed|open|points ...' of the loop on "
      "line " + std::to_string(loopLine) + ", got '" + joined(line.tokens) + "'" };
  }
  if (line.tokens.size() < 2)
  {
    throw ParseError{ line.number, "expected 'curve closed <n>', 'curve open <n>' or "
      "'curve points <m> <N>', got 'curve'" };
  }
  const std::string& kind = line.tokens[1];
  if (kind != "closed" && kind != "open" && kind != "points")
  {
    throw ParseError{ line.number, "unknown curve kind '" + kind +
      "' (expected closed, open or points)" };
  }
  if (kind != "open" && curvesInLoop != 1)
  {
    throw ParseError{ line.number, "a '" + kind + "' curve must be alone in its loop, but "
      "the loop on line " + std::to_string(loopLine) + " has " +
      std::to_string(curvesInLoop) + " curves" };
  }
  if (kind == "points")
  {
    requireTokenCount(line, 4, "curve points <m> <N>");
    const long long samples = parseCount(line.tokens[2], line.number, "sample count", 3);
    const long long deBoor = parseCount(line.tokens[3], line.number, "control point count", 3);
    if (deBoor > samples)
    {
      throw ParseError{ line.number, "control point count " + line.tokens[3] +
        " exceeds the sample count " + line.tokens[2] };
    }
    const PointList outline = readPoints(reader, samples, "sample", line.number);
    try
    {
      OutlineFitResult fit = fitClosedOutline(outline, static_cast<int>(deBoor));
      if (!fit.status.isOk())
      {
        throw ParseError{ line.number, "the outline could not be fitted: " +
          fit.status.message() };
      }
      return std::move(*fit.spline);
    }
    catch (const InputError& e)
    {
      throw ParseError{ line.number, std::string("the outline could not be fitted: ") +
        e.what() };
    }
  }
  requireTokenCount(line, 3, "curve " + kind + " <n>");
  const long long count = parseCount(line.tokens[2], line.number, "de Boor point count", 3);
  const bool closed = kind == "closed";
  PointList points = readPoints(reader, count, "de Boor point", line.number);
  std::vector<double> knots = readKnots(
    reader, static_cast<std::size_t>(closed ? count + 1 : count - 1), line.number);
  try
  {
    return QuadraticBSpline(std::move(points), std::move(knots), closed);
  }
  catch (const InputError& e)
  {
    throw ParseError{ line.number, e.what() };
  }
}

Boundary readLoops(LineReader& reader)
{
  Boundary boundary;
  Line line;
  while (reader.next(line))
  {
    if (line.tokens[0] != "loop")
    {
      const bool known = line.tokens[0] == "curve" || line.tokens[0] == "knots" ||
        line.tokens[0] == "bezmesh-boundary";
      throw ParseError{ line.number, known
          ? "'" + line.tokens[0] + "' outside its place: expected 'loop <curveCount>' "
            "(does a loop have more curves than it declares?)"
          : "unknown keyword '" + line.tokens[0] + "': expected 'loop <curveCount>'" };
    }
    requireTokenCount(line, 2, "loop <curveCount>");
    const long long curves = parseCount(line.tokens[1], line.number, "curve count", 1);
    BoundaryLoop loop;
    for (long long c = 0; c < curves; ++c)
    {
      loop.curves.push_back(readCurve(reader, curves, line.number));
    }
    boundary.push_back(std::move(loop));
  }
  if (boundary.empty())
  {
    throw ParseError{ reader.lineCount() + 1, "no loops: expected 'loop <curveCount>'" };
  }
  return boundary;
}

std::string formatNumber(double value)
{
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return error == std::errc() ? std::string(buffer, end) : std::string("nan");
}
} // namespace

// ---------------------------------------------------------------------------------------
BoundaryReadResult readBoundary(std::istream& input)
{
  BoundaryReadResult result;
  try
  {
    LineReader reader(input);
    readHeader(reader);
    result.boundary = readLoops(reader);
    result.status = Status::ok();
  }
  catch (const ParseError& e)
  {
    result.boundary.clear();
    result.line = e.line;
    result.status = Status::error(StatusCode::InvalidInput,
      "readBoundary: " + (e.line > 0 ? "line " + std::to_string(e.line) + ": " : "") +
        e.message);
  }
  return result;
}

BoundaryReadResult readBoundaryFile(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    BoundaryReadResult result;
    result.status = Status::error(StatusCode::InvalidInput,
      "readBoundaryFile: cannot open '" + path + "'");
    return result;
  }
  BoundaryReadResult result = readBoundary(file);
  if (!result.status.isOk())
  {
    result.status = Status::error(result.status.code(),
      "readBoundaryFile: '" + path + "': " + result.status.message());
  }
  return result;
}

void writeBoundary(std::ostream& output, const Boundary& boundary)
{
  output << "bezmesh-boundary 1\n";
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const BoundaryLoop& loop = boundary[l];
    output << "# loop " << l << "\n";
    output << "loop " << loop.curves.size() << "\n";
    for (const QuadraticBSpline& curve : loop.curves)
    {
      output << "curve " << (curve.isClosed() ? "closed " : "open ")
             << curve.deBoorPointCount() << "\n";
      for (const Point2& p : curve.deBoorPoints())
      {
        output << formatNumber(p.x()) << " " << formatNumber(p.y()) << "\n";
      }
      output << "knots";
      for (double u : curve.knots())
      {
        output << " " << formatNumber(u);
      }
      output << "\n";
    }
  }
}

Status writeBoundaryFile(const std::string& path, const Boundary& boundary)
{
  std::ofstream file(path);
  if (!file)
  {
    return Status::error(StatusCode::InvalidInput,
      "writeBoundaryFile: cannot open '" + path + "' for writing");
  }
  writeBoundary(file, boundary);
  file.close();
  if (!file)
  {
    return Status::error(StatusCode::InvalidInput,
      "writeBoundaryFile: writing '" + path + "' failed");
  }
  return Status::ok();
}

} // namespace bezmesh
