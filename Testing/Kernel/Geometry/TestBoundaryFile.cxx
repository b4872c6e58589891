// SPDX-License-Identifier: BSD-3-Clause
// Boundary files: exact round trip, the accepted syntax, every malformed case with its
// line, the files under Data/Boundaries.
#include "Geometry/BoundaryFile.h"
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace
{
using namespace bezmesh;

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Bit-for-bit equality of two boundaries (distinguishes -0 from 0).
::testing::AssertionResult identical(const Boundary& a, const Boundary& b)
{
  if (a.size() != b.size())
  {
    return ::testing::AssertionFailure() << "loop counts " << a.size() << " vs " << b.size();
  }
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l].curves.size() != b[l].curves.size())
    {
      return ::testing::AssertionFailure() << "loop " << l << " curve counts differ";
    }
    for (std::size_t c = 0; c < a[l].curves.size(); ++c)
    {
      const QuadraticBSpline& x = a[l].curves[c];
      const QuadraticBSpline& y = b[l].curves[c];
      if (x.isClosed() != y.isClosed() || x.deBoorPointCount() != y.deBoorPointCount() ||
        x.knots().size() != y.knots().size())
      {
        return ::testing::AssertionFailure() << "loop " << l << " curve " << c << " differs";
      }
      for (int i = 0; i < x.deBoorPointCount(); ++i)
      {
        if (!sameBits(x.deBoorPoint(i).x(), y.deBoorPoint(i).x()) ||
          !sameBits(x.deBoorPoint(i).y(), y.deBoorPoint(i).y()))
        {
          return ::testing::AssertionFailure() << "loop " << l << " curve " << c << " point " << i;
        }
      }
      for (std::size_t i = 0; i < x.knots().size(); ++i)
      {
        if (!sameBits(x.knot(static_cast<int>(i)), y.knot(static_cast<int>(i))))
        {
          return ::testing::AssertionFailure() << "loop " << l << " curve " << c << " knot " << i;
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

BoundaryReadResult readText(const std::string& text)
{
  std::istringstream in(text);
  return readBoundary(in);
}

std::string written(const Boundary& boundary)
{
  std::ostringstream out;
  writeBoundary(out, boundary);
  return out.str();
}

Boundary sampleBoundary()
{
  Boundary boundary;
  boundary.push_back(rectangleLoop(Point2(-20, -6), Point2(20, 6), 8, 3));
  const RedBloodCellFit cell = redBloodCell();
  boundary.push_back(BoundaryLoop{ { *cell.spline } });
  // Irregular knots and awkward values: thirds, a subnormal, -0, huge and tiny magnitudes.
  boundary.push_back(BoundaryLoop{ { QuadraticBSpline(
    { Point2(10.0 / 3.0, -0.0), Point2(1e-300, 4.9406564584124654e-324), Point2(-1e10, 0.1),
      Point2(std::nextafter(1.0, 2.0), -2.0 / 3.0) },
    { -0.1, 1.0 / 3.0, 0.7, 1e5, 1.5e5 }, true) } });
  CopyLayout layout;
  layout.columns = 2;
  layout.rotationPerCopy = 0.3;
  layout.spacing = Point2(7.0, 0.0);
  for (BoundaryLoop& loop : copyLoop(rectangleLoop(Point2(0, 0), Point2(1, 2), 1, 2), layout))
  {
    boundary.push_back(loop);
  }
  return boundary;
}

// ---------------------------------------------------------------------------------------
TEST(BoundaryFile, WriteThenReadIsExactBitForBit)
{
  const Boundary boundary = sampleBoundary();
  const std::string text = written(boundary);
  const BoundaryReadResult back = readText(text);
  ASSERT_TRUE(back.status.isOk()) << back.status.message();
  EXPECT_EQ(back.line, 0);
  EXPECT_TRUE(identical(back.boundary, boundary));
  // Writing again gives the same text.
  EXPECT_EQ(written(back.boundary), text);
  // Shortest round-trip form: 1/3 needs 17 significant digits, 0.1 only one.
  EXPECT_NE(text.find(" 0.1\n"), std::string::npos);
  EXPECT_NE(text.find("0.3333333333333333"), std::string::npos);

  const std::string path = ::testing::TempDir() + "bezmesh-roundtrip.bnd";
  ASSERT_TRUE(writeBoundaryFile(path, boundary).isOk());
  const BoundaryReadResult file = readBoundaryFile(path);
  ASSERT_TRUE(file.status.isOk()) << file.status.message();
  EXPECT_TRUE(identical(file.boundary, boundary));
  std::remove(path.c_str());
}

TEST(BoundaryFile, CommentsBlanksTabsCarriageReturnsAndFittedPoints)
{
  std::string text = "# a unit-ish triangle loop\r\n"
                     "\n"
                     "bezmesh-boundary 1   # version\r\n"
                     "loop\t1\n"
                     "  curve closed 3\n"
                     "0 0\n"
                     "1\t0   # comment after a point\n"
                     "0 1e0\n"
                     "knots 0 1 2.5 3\n"
                     "loop 1\n"
                     "curve points 40 10\n";
  const double pi = 3.14159265358979323846;
  char line[128];
  for (int k = 0; k < 40; ++k)
  {
    std::snprintf(line, sizeof(line), "%.17g %.17g\n", 5.0 + std::cos(2 * pi * k / 40),
      std::sin(2 * pi * k / 40));
    text += line;
  }
  text += "# trailing comment\n\n";
  const BoundaryReadResult r = readText(text);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  ASSERT_EQ(r.boundary.size(), 2u);
  const QuadraticBSpline& triangle = r.boundary[0].curves[0];
  EXPECT_TRUE(triangle.isClosed());
  EXPECT_EQ(triangle.deBoorPoint(1), Point2(1, 0));
  EXPECT_EQ(triangle.knot(2), 2.5);
  const QuadraticBSpline& fitted = r.boundary[1].curves[0];
  EXPECT_TRUE(fitted.isClosed());
  EXPECT_EQ(fitted.deBoorPointCount(), 10);
  // A fit of the unit circle with 10 points: within the circle construction's error
  // scale (2e-4 for N = 10) times a few, measured at the fitted samples' neighbours.
  for (int k = 0; k < 40; ++k)
  {
    const Point2 p(5.0 + std::cos(2 * pi * (k + 0.5) / 40), std::sin(2 * pi * (k + 0.5) / 40));
    EXPECT_LT(projectOntoSpline(fitted, p).distance, 2e-3);
  }
  EXPECT_TRUE(checkBoundary(r.boundary).isOk());
}

struct Malformed
{
  const char* name;
  std::string text;
  int line;
  const char* message;
};

const std::string H = "bezmesh-boundary 1\n";
const std::string Triangle = "curve closed 3\n0 0\n1 0\n0 1\nknots 0 1 2 3\n";

TEST(BoundaryFile, MalformedInputGivesTheLineAndWhatWasWrong)
{
  const Malformed cases[] = {
    { "empty", "", 1, "empty input: expected the header" },
    { "only comments", "# nothing\n\n", 3, "empty input" },
    { "no header", "loop 1\n", 1, "expected the header 'bezmesh-boundary 1', got 'loop 1'" },
    { "bad version", "bezmesh-boundary 2\n", 1, "unsupported format version '2'" },
    { "header extra", "bezmesh-boundary 1 x\n", 1, "expected 'bezmesh-boundary 1'" },
    { "no loops", H + "# none\n", 3, "no loops" },
    { "truncated points", H + "loop 1\ncurve closed 3\n0 0\n1 0\n", 6,
      "unexpected end of input: expected 'x y' for de Boor point 3 of 3 of the curve on line 3" },
    { "truncated knots", H + "loop 1\ncurve closed 3\n0 0\n1 0\n0 1\n", 7,
      "unexpected end of input: expected 'knots' with 4 values" },
    { "truncated loop", H + "loop 2\ncurve open 3\n0 0\n1 0\n1 1\nknots 0 1\n", 8,
      "unexpected end of input: expected 'curve closed|open|points ...' of the loop on line 2" },
    { "knots where a point belongs", H + "loop 1\ncurve closed 3\n0 0\n1 0\nknots 0 1 2 3\n", 6,
      "expected 2 numbers 'x y' for de Boor point 3 of 3 of the curve on line 3, got 'knots 0 1 2 3'" },
    { "too few knots", H + "loop 1\ncurve closed 3\n0 0\n1 0\n0 1\nknots 0 1 2\n", 7,
      "expected 4 knots for the curve on line 3, got 3" },
    { "too many open knots", H + "loop 1\ncurve open 3\n0 0\n1 0\n0 1\nknots 0 1 2\n", 7,
      "expected 2 knots" },
    { "more curves than declared", H + "loop 1\n" + Triangle + Triangle, 8,
      "'curve' outside its place" },
    { "non-numeric", H + "loop 1\ncurve closed 3\n0 0\n1 abc\n0 1\nknots 0 1 2 3\n", 5,
      "y coordinate 'abc' is not a number" },
    { "comma decimal", H + "loop 1\ncurve closed 3\n0 0\n1,5 0\n0 1\nknots 0 1 2 3\n", 5,
      "x coordinate '1,5' is not a number" },
    { "leading plus", H + "loop 1\ncurve closed 3\n+1 0\n1 0\n0 1\nknots 0 1 2 3\n", 4,
      "x coordinate '+1' is not a number" },
    { "nan", H + "loop 1\ncurve closed 3\nnan 0\n1 0\n0 1\nknots 0 1 2 3\n", 4,
      "x coordinate 'nan' is not finite" },
    { "inf", H + "loop 1\ncurve closed 3\n0 0\n1 -inf\n0 1\nknots 0 1 2 3\n", 5,
      "y coordinate '-inf' is not finite" },
    { "overflow", H + "loop 1\ncurve closed 3\n0 0\n1e400 0\n0 1\nknots 0 1 2 3\n", 5,
      "x coordinate '1e400' is out of the range of double" },
    { "nan knot", H + "loop 1\ncurve closed 3\n0 0\n1 0\n0 1\nknots 0 NaN 2 3\n", 7,
      "knot 1 'NaN' is not finite" },
    { "non-increasing knots", H + "loop 1\ncurve closed 3\n0 0\n1 0\n0 1\nknots 0 1 1 3\n", 7,
      "knots must increase strictly: knot 2 (1) is not greater than knot 1 (1)" },
    { "decreasing knots", H + "loop 1\ncurve open 3\n0 0\n1 0\n0 1\nknots 2 1\n", 7,
      "knot 1 (1) is not greater than knot 0 (2)" },
    { "unknown keyword", H + "polygon 3\n", 2, "unknown keyword 'polygon'" },
    { "trailing garbage", H + "loop 1\n" + Triangle + "end\n", 8, "unknown keyword 'end'" },
    { "unknown curve kind", H + "loop 1\ncurve bent 3\n", 3, "unknown curve kind 'bent'" },
    { "curve without kind", H + "loop 1\ncurve\n", 3, "got 'curve'" },
    { "not a curve", H + "loop 1\nknots 0 1\n", 3, "expected 'curve closed|open|points ...'" },
    { "too few points", H + "loop 1\ncurve closed 2\n", 3, "de Boor point count 2 is out of range [3," },
    { "huge count", H + "loop 1\ncurve open 99999999999\n", 3, "is out of range" },
    { "fractional count", H + "loop 1\ncurve open 3.5\n", 3, "de Boor point count '3.5' is not an integer" },
    { "zero loop", H + "loop 0\n", 2, "curve count 0 is out of range [1," },
    { "loop without count", H + "loop\n", 2, "expected 'loop <curveCount>'" },
    { "three numbers", H + "loop 1\ncurve closed 3\n0 0 0\n", 4, "expected 2 numbers" },
    { "closed not alone", H + "loop 2\n" + Triangle, 3, "a 'closed' curve must be alone in its loop" },
    { "points not alone", H + "loop 2\ncurve points 3 3\n", 3, "a 'points' curve must be alone" },
    { "points: N above m", H + "loop 1\ncurve points 4 5\n", 3, "control point count 5 exceeds the sample count 4" },
    { "points: too few distinct", H + "loop 1\ncurve points 4 4\n0 0\n0 0\n1 0\n0 1\n", 3,
      "the outline could not be fitted" },
    { "points: missing N", H + "loop 1\ncurve points 4\n", 3, "expected 'curve points <m> <N>'" },
  };
  for (const Malformed& c : cases)
  {
    const BoundaryReadResult r = readText(c.text);
    EXPECT_FALSE(r.status.isOk()) << c.name;
    EXPECT_EQ(r.status.code(), StatusCode::InvalidInput) << c.name;
    EXPECT_EQ(r.line, c.line) << c.name << ": " << r.status.message();
    const std::string prefix = "readBoundary: line " + std::to_string(c.line) + ": ";
    EXPECT_EQ(r.status.message().rfind(prefix, 0), 0u) << c.name << ": " << r.status.message();
    EXPECT_NE(r.status.message().find(c.message), std::string::npos)
      << c.name << ": " << r.status.message();
    EXPECT_TRUE(r.boundary.empty()) << c.name;
  }
}

TEST(BoundaryFile, ErrorAfterGoodLoopsLeavesNoPartialBoundary)
{
  const BoundaryReadResult r = readText(H + "loop 1\n" + Triangle + "loop 1\ncurve closed 3\n0 0\n");
  EXPECT_FALSE(r.status.isOk());
  EXPECT_EQ(r.line, 11);
  EXPECT_TRUE(r.boundary.empty());
}

TEST(BoundaryFile, FilesThatCannotBeOpened)
{
  const BoundaryReadResult missing = readBoundaryFile("/nonexistent/bezmesh/none.bnd");
  EXPECT_FALSE(missing.status.isOk());
  EXPECT_EQ(missing.line, 0);
  EXPECT_NE(missing.status.message().find("cannot open '/nonexistent/bezmesh/none.bnd'"),
    std::string::npos);
  // A directory opens but cannot be read as text.
  const BoundaryReadResult directory = readBoundaryFile(::testing::TempDir());
  EXPECT_FALSE(directory.status.isOk());
  EXPECT_TRUE(directory.boundary.empty());
  const Status w = writeBoundaryFile("/nonexistent/bezmesh/out.bnd", sampleBoundary());
  EXPECT_FALSE(w.isOk());
  EXPECT_NE(w.message().find("cannot open"), std::string::npos);
}

TEST(BoundaryFile, DataFilesReadAndPassCheckBoundary)
{
  namespace fs = std::filesystem;
  const fs::path data = fs::path(__FILE__).parent_path() / ".." / ".." / ".." / "Data" / "Boundaries";
  ASSERT_TRUE(fs::is_directory(data)) << data;
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(data))
  {
    if (entry.path().extension() != ".bnd")
    {
      continue;
    }
    ++files;
    const BoundaryReadResult r = readBoundaryFile(entry.path().string());
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    const Status check = checkBoundary(r.boundary);
    EXPECT_TRUE(check.isOk()) << entry.path() << ": " << check.message();
    // Each file round-trips exactly through the writer.
    EXPECT_TRUE(identical(readText(written(r.boundary)).boundary, r.boundary)) << entry.path();
  }
  EXPECT_GE(files, 3);
}
} // namespace
