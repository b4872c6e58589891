// SPDX-License-Identifier: BSD-3-Clause
// Plain-text boundary files: reading and writing loops of quadratic B-splines.
//
// Format, version 1 (also in Data/Boundaries/README.md):
//
//   # A comment runs from '#' to the end of the line; blank lines are ignored.
//   bezmesh-boundary 1            first significant line: magic word and version
//   loop <curveCount>             a loop of curveCount >= 1 curves, then its curves
//   curve closed <n>              a closed spline of n >= 3 de Boor points:
//   <x> <y>                         n lines, one de Boor point each
//   knots <u_0> ... <u_n>           n + 1 strictly increasing knots on one line
//   curve open <n>                an open (clamped) spline of n >= 3 de Boor points:
//   <x> <y>                         n lines
//   knots <u_0> ... <u_{n-2}>       n - 1 strictly increasing knots on one line
//   curve points <m> <N>          an ordered sampled closed outline of m points, fitted
//   <x> <y>                         by fitClosedOutline with N >= 3 de Boor points
//                                   (m lines; m >= N; no knots line)
//
// The curves of a loop follow the conventions of Geometry/BoundaryLoop.h and
// Geometry/QuadraticBSpline.h: a loop is one closed curve ("closed" or "points", alone in
// its loop) or a cyclic chain of open curves, each starting where the previous one ends.
// A file holds at least one loop; after the last loop only comments and blank lines may
// follow. Tokens are separated by spaces or tabs (a trailing CR is ignored); keywords are
// lower case. Numbers are decimal or scientific ("-1.5", "2e-3"; no leading '+', no hex),
// parsed exactly as std::from_chars does, and must be finite; counts are decimal integers
// (n, m <= 10^7). The reader checks the syntax, the counts and the spline rules (knots
// strictly increasing); the geometry (chains closed, no intersections) is checked by
// checkBoundary (Geometry/Shapes.h), which every consumer runs before meshing.
//
// writeBoundary prints each number in its shortest form that reads back to the same
// double (std::to_chars), so write -> read is exact bit for bit. Example:
//
//   bezmesh-boundary 1
//   loop 1
//   curve closed 3
//   0 0
//   1 0
//   0 1
//   knots 0 1 2 3
#ifndef bezmesh_BoundaryFile_h
#define bezmesh_BoundaryFile_h

#include "Geometry/BoundaryLoop.h"
#include "Status.h"

#include <iosfwd>
#include <string>

namespace bezmesh
{

struct BoundaryReadResult
{
  bezmesh::Status status; // InvalidInput with "line L: ..." on any error
  Boundary boundary;      // empty unless Status is Ok: never a partial boundary
  // Line of the error (1-based; one past the last line when the input ends too early;
  // 0 when the file cannot be opened or read), 0 when Ok.
  int line = 0;
};

// Never throws for malformed text: every problem is a Status naming the line and what
// was wrong (e.g. "line 7: expected 2 numbers 'x y' for de Boor point 3 of 4 of the curve
// on line 4, got 'knots 0 1'").
BoundaryReadResult readBoundary(std::istream& input);
BoundaryReadResult readBoundaryFile(const std::string& path);

// Writes every curve as "closed" or "open" with its de Boor points and knots.
void writeBoundary(std::ostream& output, const Boundary& boundary);
// InvalidInput if the file cannot be opened or written.
Status writeBoundaryFile(const std::string& path, const Boundary& boundary);

} // namespace bezmesh

#endif
