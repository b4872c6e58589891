// SPDX-License-Identifier: BSD-3-Clause
// The VTK velocity fields: formulas parsed like ParaView's Calculator, and a field sampled
// from a dataset (exact on a linear field). Quadratic cells and time series:
// TestBezmeshFlowSeries.
#include "vtkBezmeshVelocityFields.h"

#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Operations/Triangulate.h"
#include "Simulation/Integrators.h"
#include "Simulation/Simulation.h"

#include "vtkDoubleArray.h"
#include "vtkExprTkFunctionParser.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <thread>

namespace
{
bool check(bool condition, const char* what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

const bezmesh::PointList samplePoints = { bezmesh::Point2(0.3, 0.7), bezmesh::Point2(-0.45, 0.35),
  bezmesh::Point2(0.123, 1.01), bezmesh::Point2(0.49, 1.29), bezmesh::Point2(-0.2, 0.9) };

bezmesh::Point2 linearField(const bezmesh::Point2& x)
{
  return bezmesh::Point2(2 * x.x() - x.y() + 1, 0.5 * x.x() + 3 * x.y() - 2);
}

// 11 x 6 points on [-0.5, 0.5] x [0.3, 1.3], carrying the linear field in array "V".
vtkSmartPointer<vtkImageData> linearImage(bool active)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(11, 6, 1);
  image->SetOrigin(-0.5, 0.3, 0.0);
  image->SetSpacing(0.1, 0.2, 1.0);
  vtkNew<vtkDoubleArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const bezmesh::Point2 u = linearField(bezmesh::Point2(x[0], x[1]));
    v->SetTuple3(p, u.x(), u.y(), 7.0);
  }
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("S");
  scalar->SetNumberOfTuples(image->GetNumberOfPoints());
  scalar->Fill(1.0);
  image->GetPointData()->AddArray(scalar);
  if (active)
  {
    image->GetPointData()->SetVectors(v);
  }
  else
  {
    image->GetPointData()->AddArray(v);
  }
  return image;
}

bool testFormulaField()
{
  bool ok = true;
  std::string error;
  auto rotation = vtkBezmeshFormulaField::Create("-y", "x", error);
  if (!check(rotation != nullptr, "formula -y, x parses"))
  {
    std::cerr << error << "\n";
    return false;
  }
  const bezmesh::RigidRotationField exact(1.0);
  for (const bezmesh::Point2& x : samplePoints)
  {
    ok &= check(rotation->velocity(x, 0.3) == exact.velocity(x, 0.3), "-y, x is the rigid rotation");
  }
  ok &= check(rotation->isSteady(), "-y, x is steady");
  // Through the integrator: the same RK4 step, bit for bit.
  const bezmesh::Point2 start(1.0, 0.25);
  ok &= check(bezmesh::rk4Step(*rotation, start, 0.0, 0.1).position ==
      bezmesh::rk4Step(exact, start, 0.0, 0.1).position,
    "RK4 on the formula rotation equals RK4 on the built-in one");

  auto timed = vtkBezmeshFormulaField::Create("x*t", "cos(t) + y^2", error);
  ok &= check(timed != nullptr, "formula x*t, cos(t) + y^2 parses");
  if (timed)
  {
    ok &= check(!timed->isSteady(), "a formula in t is unsteady");
    const bezmesh::Point2 u = timed->velocity(bezmesh::Point2(2.0, 3.0), 0.5);
    ok &= check(std::abs(u.x() - 1.0) < 1e-15 && std::abs(u.y() - (std::cos(0.5) + 9.0)) < 1e-14,
      "x*t, cos(t) + y^2 at (2, 3), t = 0.5");
  }

  auto reversed = vtkBezmeshFormulaField::Create("sin(3.141592653589793*x)^2*sin(2*3.141592653589793*y)*cos(3.141592653589793*t/8)",
    "-sin(2*3.141592653589793*x)*sin(3.141592653589793*y)^2*cos(3.141592653589793*t/8)", error);
  ok &= check(reversed != nullptr, "the reversed vortex as formulas parses");
  if (reversed)
  {
    const bezmesh::ReversedVortexField vortex(8.0);
    for (const bezmesh::Point2& x : samplePoints)
    {
      // Same formula, different evaluation order: agreement to a few ulps.
      ok &= check((reversed->velocity(x, 1.7) - vortex.velocity(x, 1.7)).norm() < 1e-14,
        "the formula vortex equals the built-in one");
    }
  }

  // Bad formulas: nullptr and the parser's message.
  for (const char* bad : { "x +* y", "sin(", "z + 1", "" })
  {
    error.clear();
    auto field = vtkBezmeshFormulaField::Create(bad, "x", error);
    ok &= check(field == nullptr, "a bad u formula is refused");
    ok &= check(error.find("velocity formula u") != std::string::npos, "the error names u");
    ok &= check(error.find("ERROR: In") == std::string::npos, "the message is the parser's own");
    std::cout << "bad formula \"" << bad << "\": " << error << "\n";
  }
  error.clear();
  ok &= check(vtkBezmeshFormulaField::Create("x", "y )", error) == nullptr &&
      error.find("velocity formula v") != std::string::npos,
    "a bad v formula is refused and named");
  // A vector formula is not a component.
  error.clear();
  ok &= check(vtkBezmeshFormulaField::Create("x*iHat", "y", error) == nullptr, "a vector u is refused");

  // A division by zero gives an infinite velocity, reported as such.
  auto singular = vtkBezmeshFormulaField::Create("1/x", "0", error);
  if (!check(singular != nullptr, "1/x parses"))
  {
    std::cerr << error << "\n";
  }
  if (singular)
  {
    const bezmesh::FieldSample s = singular->sample(bezmesh::Point2(0.0, 1.0), 0.0);
    ok &= check(s.status == bezmesh::SampleStatus::NonFinite, "1/x at x = 0 is non-finite");
    const bezmesh::PointAdvance r = bezmesh::rk4Step(*singular, bezmesh::Point2(0.0, 1.0), 0.0, 0.1);
    ok &= check(r.status.message().find("NaN or infinite velocity") != std::string::npos,
      "RK4 reports the infinite velocity");
  }
  return ok;
}

// Equal bits, or both NaN (the parser's replacement value).
bool sameValue(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

// The reversed vortex as formulas in the built-in's order of operations (BenchmarkStep's).
std::unique_ptr<vtkBezmeshFormulaField> vortexFormulas(std::string& error)
{
  const std::string pi = "3.141592653589793";
  const std::string c = "cos(" + pi + "*t/8)";
  return vtkBezmeshFormulaField::Create(
    "sin(" + pi + "*x)*sin(" + pi + "*x)*sin(2*" + pi + "*y)*" + c,
    "-sin(2*" + pi + "*x)*sin(" + pi + "*y)*sin(" + pi + "*y)*" + c, error);
}

// The formula vortex equals the built-in one bit for bit at 1e6 random points of the unit
// square over [0, 8], sampled point by point and in batches of 1000 points at one time.
bool testFormulaVortexIsBuiltIn()
{
  std::string error;
  auto formulas = vortexFormulas(error);
  if (!check(formulas != nullptr, "the vortex formulas parse"))
  {
    std::cerr << error << "\n";
    return false;
  }
  bool ok = check(formulas->IsCompiled(), "the vortex formulas are compiled");
  const bezmesh::ReversedVortexField vortex(8.0);
  std::mt19937_64 random(22);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t batch = 1000;
  bezmesh::PointList points(batch);
  std::vector<bezmesh::FieldSample> samples(batch);
  long long differences = 0;
  for (int b = 0; b < 1000; ++b)
  {
    const double t = 8.0 * unit(random);
    for (bezmesh::Point2& x : points)
    {
      x = bezmesh::Point2(unit(random), unit(random));
    }
    formulas->sampleBatch(points.data(), batch, t, samples.data());
    for (std::size_t i = 0; i < batch; ++i)
    {
      const bezmesh::Point2 exact = vortex.velocity(points[i], t);
      differences += !(samples[i].status == bezmesh::SampleStatus::Ok &&
        samples[i].velocity == exact && formulas->velocity(points[i], t) == exact);
    }
  }
  std::cout << "formula vortex: " << differences << " of 1e6 samples differ from the built-in\n";
  ok &= check(differences == 0, "the formula vortex is the built-in one, bit for bit");
  return ok;
}

// u(x, y, t) by the parser itself, the reference that the compiled formulas must match.
double parserValue(vtkExprTkFunctionParser* parser, double x, double y, double t)
{
  parser->SetScalarVariableValue("x", x);
  parser->SetScalarVariableValue("y", y);
  parser->SetScalarVariableValue("t", t);
  return parser->GetScalarResult();
}

// A random formula in x, y, t: numbers, + - * / ^, unary minus, parentheses and functions,
// the cached ones among them.
std::string randomFormula(std::mt19937_64& random, int depth = 0)
{
  static const char* const variables[] = { "x", "y", "t" };
  static const char* const numbers[] = { "2", "0.5", "3", "1e-3", "3.141592653589793", "0.1", "7",
    "1.25", "1/3", "10" };
  static const char* const functions[] = { "sin", "cos", "tan", "exp", "log", "ln", "atan", "sqrt",
    "abs", "tanh", "sinh", "erf", "asin", "log10", "floor", "expm1", "log1p", "sinc", "cot", "ncdf",
    "max", "min", "pow", "atan2", "hypot" };
  static const char* const operators[] = { "+", "-", "*", "/", "^" };
  auto pick = [&](auto& list) { return std::string(list[random() % std::size(list)]); };
  switch (random() % (depth > 3 ? 3 : 9))
  {
    case 0:
    case 1:
      return pick(variables);
    case 2:
      return pick(numbers);
    case 3:
    case 4:
    case 5:
    {
      const std::string op = pick(operators);
      if (op == "^")
      {
        return "(" + randomFormula(random, depth + 1) + ")^" + pick(numbers);
      }
      return randomFormula(random, depth + 1) + " " + op + " " + randomFormula(random, depth + 1);
    }
    case 6:
      return "-" + randomFormula(random, depth + 1);
    case 7:
      return "(" + randomFormula(random, depth + 1) + ")";
    default:
    {
      const std::string f = pick(functions);
      const bool binary = f == "max" || f == "min" || f == "pow" || f == "atan2" || f == "hypot";
      return f + "(" + randomFormula(random, depth + 1) +
        (binary ? ", " + randomFormula(random, depth + 1) : std::string()) + ")";
    }
  }
}

// The compiled formulas give the parser's values, bit for bit (NaN where the parser
// replaces NaN or inf), for fixed and random formulas at random points; formulas that use
// the parser's vector additions are evaluated by parsers, with the same values.
bool testCompiledFormulasAreTheParsers()
{
  bool ok = true;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::vector<std::string> formulas = { "-y", "x + 0.1*sin(t)", "x*2*3", "2*x*3*y", "x/2/3",
    "sin(2)*x*3", "ln(2)*x*3", "x^3 + y^-2 - t^0.5", "-sin(x)*-cos(y)", "exp(-x*x - y*y)*(1 + t)",
    "x - -y", "1/(x - x)", "sqrt(-1) + x", "sign(x)*y", "mag(iHat)*x", "dot(iHat, jHat) + y",
    "x > 0 ? sin(y) : cos(t)", "if(x < y, x, y)" };
  for (int i = 0; i < 400; ++i)
  {
    formulas.push_back(randomFormula(random));
  }
  int compiled = 0;
  int compared = 0;
  for (const std::string& formula : formulas)
  {
    std::string error;
    auto field = vtkBezmeshFormulaField::Create(formula, "0", error);
    if (!field)
    {
      continue; // refused by the parser too (e.g. the result is not a scalar)
    }
    compiled += field->IsCompiled();
    vtkNew<vtkExprTkFunctionParser> parser;
    parser->SetReplaceInvalidValues(true);
    parser->SetReplacementValue(std::numeric_limits<double>::quiet_NaN());
    for (const char* variable : { "x", "y", "t" })
    {
      parser->SetScalarVariableValue(variable, 0.0);
    }
    parser->SetFunction(formula.c_str());
    bezmesh::PointList points;
    for (int k = 0; k < 40; ++k)
    {
      const double x = coordinate(random);
      points.emplace_back(x, k % 5 == 0 ? x : coordinate(random)); // x = y now and then
    }
    std::vector<bezmesh::FieldSample> samples(points.size());
    for (const double t : { 0.25, coordinate(random) })
    {
      field->sampleBatch(points.data(), points.size(), t, samples.data());
      for (std::size_t k = 0; k < points.size(); ++k)
      {
        const double expected = parserValue(parser, points[k].x(), points[k].y(), t);
        ++compared;
        if (!sameValue(samples[k].velocity.x(), expected) ||
          !sameValue(field->velocity(points[k], t).x(), expected) ||
          (samples[k].status == bezmesh::SampleStatus::Ok) != std::isfinite(expected))
        {
          std::cerr << "FAILED: \"" << formula << "\" at (" << points[k].x() << ", "
                    << points[k].y() << "), t = " << t << ": " << samples[k].velocity.x()
                    << " against the parser's " << expected << "\n";
          ok = false;
          break;
        }
      }
    }
    if (formula == "mag(iHat)*x" || formula == "dot(iHat, jHat) + y")
    {
      ok &= check(!field->IsCompiled(), "a formula with the parser's vectors is parsed");
    }
    if (formula == "ln(2)*x*3" || formula == "x > 0 ? sin(y) : cos(t)")
    {
      ok &= check(field->IsCompiled(), "ln and conditionals are compiled");
    }
  }
  std::cout << "compiled formulas: " << compiled << " of " << formulas.size() << " compiled, "
            << compared << " values compared with the parser's\n";
  ok &= check(compiled >= 300, "most formulas are compiled");
  return ok;
}

// Two threads sampling one field at once get what one thread gets.
bool testFormulaFieldOnThreads()
{
  std::string error;
  auto field = vortexFormulas(error);
  if (!field)
  {
    return check(false, "the vortex formulas parse");
  }
  bezmesh::PointList points;
  for (int i = 0; i < 5000; ++i)
  {
    points.emplace_back(std::fmod(0.618034 * i, 1.0), std::fmod(0.414214 * i, 1.0));
  }
  std::vector<bezmesh::FieldSample> expected(points.size());
  field->sampleBatch(points.data(), points.size(), 1.5, expected.data());
  bool same[2] = { true, true };
  auto work = [&](int thread)
  {
    std::vector<bezmesh::FieldSample> samples(points.size());
    for (int round = 0; round < 20; ++round)
    {
      for (std::size_t first = 0; first < points.size(); first += 100)
      {
        field->sampleBatch(points.data() + first, 100, 1.5, samples.data() + first);
      }
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        same[thread] = same[thread] && samples[i].velocity == expected[i].velocity &&
          field->velocity(points[i], 1.5) == expected[i].velocity;
      }
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  bool ok = check(field->isThreadSafe(), "the formula field is thread safe");
  ok &= check(same[0] && same[1], "two threads sample what one samples");
  return ok;
}

// Two discs in the formula rotation, their objects stepped on two threads, take the steps
// of the built-in rotation on one, record for record.
bool testFormulaFlowSteppedOnThreads()
{
  std::string error;
  auto rotation = vtkBezmeshFormulaField::Create("-y", "x", error);
  if (!rotation)
  {
    return check(false, "the rotation formulas parse");
  }
  bezmesh::TriangulationSettings triangulation;
  triangulation.refinement.maxSize = 0.3;
  const bezmesh::TriangulationResult discs = bezmesh::triangulate(
    bezmesh::Boundary{
      bezmesh::BoundaryLoop{ { bezmesh::circleSpline(bezmesh::Point2(-2.0, 0.0), 1.0, 12) } },
      bezmesh::BoundaryLoop{ { bezmesh::circleSpline(bezmesh::Point2(2.0, 0.0), 1.0, 12) } } },
    triangulation);
  if (!check(discs.status.isOk(), "two discs meshed"))
  {
    return false;
  }
  bezmesh::SimulationSettings settings;
  settings.dt = 0.1;
  bezmesh::MeshSimulation serial(discs.mesh, settings);
  settings.parallelFor = bezmesh::threadedFor(2);
  bezmesh::MeshSimulation parallel(discs.mesh, settings);
  const bezmesh::RigidRotationField exact(1.0);
  bool ok = true;
  for (int step = 0; step < 5 && ok; ++step)
  {
    ok &= check(serial.advance(exact).status.isOk(), "a step in the built-in rotation");
    ok &= check(parallel.advance(*rotation).status.isOk(), "a step in the formula rotation");
    std::string why;
    ok &= check(bezmesh::identicalRecords(serial.mesh(), parallel.mesh(), &why),
      "the formula flow on two threads steps as the built-in one on one");
    if (!why.empty())
    {
      std::cerr << why << "\n";
    }
  }
  return ok;
}

bool testDataSetField()
{
  bool ok = true;
  std::string error;
  for (bool active : { false, true })
  {
    auto image = linearImage(active);
    auto field = vtkBezmeshDataSetField::Create(image, active ? "" : "V", error);
    if (!check(field != nullptr, "dataset field from the image"))
    {
      std::cerr << error << "\n";
      return false;
    }
    ok &= check(field->isSteady(), "a dataset field is steady");
    double worst = 0.0;
    for (const bezmesh::Point2& x : samplePoints)
    {
      const bezmesh::FieldSample s = field->sample(x, 0.0);
      ok &= check(s.status == bezmesh::SampleStatus::Ok, "inside the image");
      worst = std::max(worst, (s.velocity - linearField(x)).norm());
    }
    // Bilinear interpolation reproduces a linear field; only rounding is left (|u| ~ 5).
    std::cout << "dataset field: max error on the linear field " << worst << "\n";
    ok &= check(worst < 1e-13, "the linear field is reproduced exactly");
    // Grid points and the image's corners are inside too.
    ok &= check((field->velocity(bezmesh::Point2(0.5, 1.3), 0.0) - linearField(bezmesh::Point2(0.5, 1.3))).norm() < 1e-13,
      "the far corner is inside");
    ok &= check((field->velocity(bezmesh::Point2(-0.5, 0.3), 0.0) - linearField(bezmesh::Point2(-0.5, 0.3))).norm() < 1e-13,
      "the origin corner is inside");
    for (const bezmesh::Point2& out : { bezmesh::Point2(0.6, 0.5), bezmesh::Point2(0.0, 0.2),
           bezmesh::Point2(-0.51, 1.0), bezmesh::Point2(0.0, 1.31), bezmesh::Point2(10.0, 10.0) })
    {
      const bezmesh::FieldSample s = field->sample(out, 0.0);
      ok &= check(s.status == bezmesh::SampleStatus::OutOfDomain, "outside the image is out of domain");
      ok &= check(!bezmesh::isFinite(field->velocity(out, 0.0)), "velocity() is NaN outside");
    }
    // An integration that leaves the image reports it and keeps the start point.
    const bezmesh::PointAdvance r = bezmesh::rk4Step(*field, bezmesh::Point2(0.45, 0.5), 0.0, 0.5);
    ok &= check(r.fieldStatus == bezmesh::SampleStatus::OutOfDomain, "RK4 leaving the image");
    ok &= check(r.status.message().find("outside the domain") != std::string::npos, "message says outside");
    ok &= check(r.position == bezmesh::Point2(0.45, 0.5), "the point is kept");
    // One RK4 step inside: the same as on the exact linear field (to rounding).
    auto formula = vtkBezmeshFormulaField::Create("2*x - y + 1", "0.5*x + 3*y - 2", error);
    const bezmesh::Point2 start(0.0, 0.8);
    const bezmesh::PointAdvance a = bezmesh::rk4Step(*field, start, 0.0, 0.01);
    const bezmesh::PointAdvance b = bezmesh::rk4Step(*formula, start, 0.0, 0.01);
    ok &= check(a.status.isOk() && (a.position - b.position).norm() < 1e-14,
      "RK4 in the dataset field equals RK4 in the formula");
  }
  auto image = linearImage(false);
  ok &= check(vtkBezmeshDataSetField::Create(image, "W", error) == nullptr &&
      error.find("\"W\"") != std::string::npos, "a missing array is named");
  ok &= check(vtkBezmeshDataSetField::Create(image, "", error) == nullptr &&
      error.find("active") != std::string::npos, "no active vectors");
  ok &= check(vtkBezmeshDataSetField::Create(image, "S", error) == nullptr &&
      error.find("1 components") != std::string::npos, "a scalar array is refused");
  ok &= check(vtkBezmeshDataSetField::Create(nullptr, "V", error) == nullptr, "no dataset");
  // A NaN or infinite x or y is refused, the first such point named; the third component
  // is ignored, whatever it holds.
  vtkDataArray* vectors = image->GetPointData()->GetArray("V");
  vectors->SetComponent(40, 2, std::numeric_limits<double>::quiet_NaN());
  ok &= check(vtkBezmeshDataSetField::Create(image, "V", error) != nullptr,
    "a NaN third component is ignored");
  vectors->SetComponent(23, 1, -std::numeric_limits<double>::infinity());
  vectors->SetComponent(17, 0, std::numeric_limits<double>::quiet_NaN());
  error.clear();
  ok &= check(vtkBezmeshDataSetField::Create(image, "V", error) == nullptr &&
      error.find("point 17 of array \"V\" has the vector (nan, ") != std::string::npos,
    "a NaN vector is refused, its point named");
  std::cout << "NaN vector: " << error << "\n";
  vectors->SetComponent(17, 0, 1.0);
  ok &= check(vtkBezmeshDataSetField::Create(image, "V", error) == nullptr &&
      error.find("point 23 of array \"V\" has the vector (") != std::string::npos &&
      error.find(", -inf)") != std::string::npos,
    "an infinite vector is refused, its point named");
  vtkNew<vtkImageData> empty;
  ok &= check(vtkBezmeshDataSetField::Create(empty, "V", error) == nullptr, "no cells");
  return ok;
}

} // namespace

int TestBezmeshVelocityFields(int, char*[])
{
  bool ok = testFormulaField();
  ok &= testFormulaVortexIsBuiltIn();
  ok &= testCompiledFormulasAreTheParsers();
  ok &= testFormulaFieldOnThreads();
  ok &= testFormulaFlowSteppedOnThreads();
  ok &= testDataSetField();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
