// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshVelocityFields.h"

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExprTkFunctionParser.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

// ExprTk as VTK bundles it, configured as vtkExprTkFunctionParser compiles it (the same
// definitions of the same templates; the options change the parser, not the evaluation).
// clang-format off
#if __has_include("vtk_exprtk.h") && \
  (__has_include(<vtkexprtk/exprtk.hpp>) || __has_include(<exprtk.hpp>))
// clang-format on
#define BEZMESH_HAVE_EXPRTK 1
#define exprtk_disable_string_capabilities
#define exprtk_disable_rtl_io_file
#define exprtk_disable_caseinsensitivity
#include "vtk_exprtk.h"
#else
#define BEZMESH_HAVE_EXPRTK 0
#endif

namespace
{

bezmesh::Point2 notANumber()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return bezmesh::Point2(nan, nan);
}

// The essential part of a message of vtkErrorMacro: ExprTk's "Msg: ..." when present, else
// the text after the "file, line / class (address): " prefix, on one line.
std::string essentialMessage(std::string message)
{
  const std::size_t msg = message.find("Msg: ");
  if (msg != std::string::npos)
  {
    message = message.substr(msg + 5);
  }
  else
  {
    const std::size_t prefix = message.find("): ");
    if (prefix != std::string::npos)
    {
      message = message.substr(prefix + 3);
    }
  }
  for (char& c : message)
  {
    if (c == '\n' || c == '\t' || c == '\r')
    {
      c = ' ';
    }
  }
  const std::size_t end = message.find_last_not_of(' ');
  return end == std::string::npos ? std::string() : message.substr(0, end + 1);
}

// Collects the messages the parser reports through vtkErrorMacro (instead of printing them).
void collectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string& messages = *static_cast<std::string*>(clientData);
  if (callData)
  {
    if (!messages.empty())
    {
      messages += "; ";
    }
    messages += essentialMessage(static_cast<const char*>(callData));
  }
}

// A parser for `formula` in x, y, t, or nullptr with the parser's message in `error`.
vtkSmartPointer<vtkExprTkFunctionParser> parseFormula(
  const std::string& formula, const char* which, std::string& error)
{
  auto parser = vtkSmartPointer<vtkExprTkFunctionParser>::New();
  std::string messages;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(collectError);
  observer->SetClientData(&messages);
  const unsigned long tag = parser->AddObserver(vtkCommand::ErrorEvent, observer);
  // NaN instead of an error for 1/0 and the like: sample() then reports NonFinite, and the
  // parse check below does not depend on the values x = y = t = 0 it evaluates at.
  parser->SetReplaceInvalidValues(true);
  parser->SetReplacementValue(std::numeric_limits<double>::quiet_NaN());
  parser->SetScalarVariableValue("x", 0.0);
  parser->SetScalarVariableValue("y", 0.0);
  parser->SetScalarVariableValue("t", 0.0);
  parser->SetFunction(formula.c_str());
  const bool scalar = !formula.empty() && parser->IsScalarResult() != 0;
  parser->RemoveObserver(tag);
  if (!scalar)
  {
    error = std::string("velocity formula ") + which + " = \"" + formula + "\": " +
      (messages.empty() ? std::string(formula.empty() ? "the formula is empty"
                                                      : "it does not give a scalar")
                        : messages);
    return nullptr;
  }
  return parser;
}

double evaluate(vtkExprTkFunctionParser* parser, const bezmesh::Point2& x, double t)
{
  parser->SetScalarVariableValue("x", x.x());
  parser->SetScalarVariableValue("y", x.y());
  parser->SetScalarVariableValue("t", t);
  return parser->GetScalarResult();
}

// The sample of the velocity (u, v) as the parser gives it: a NaN or infinite component is
// NaN (the parser's replacement value), and the sample NonFinite.
bezmesh::FieldSample formulaSample(double u, double v)
{
  bezmesh::FieldSample s;
  const bool uFinite = std::isfinite(u);
  const bool vFinite = std::isfinite(v);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.velocity = bezmesh::Point2(uFinite ? u : nan, vFinite ? v : nan);
  s.status = uFinite && vFinite ? bezmesh::SampleStatus::Ok : bezmesh::SampleStatus::NonFinite;
  return s;
}

} // namespace

//------------------------------------------------------------------------------
class vtkBezmeshFormulaField::Evaluator
{
public:
  virtual ~Evaluator() = default;
  // out[i] = formulaSample(u, v) at (x[i], t), i < n.
  virtual void Evaluate(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) = 0;
};

namespace
{

// The formulas evaluated by two parsers.
class ParsedFormulas final : public vtkBezmeshFormulaField::Evaluator
{
public:
  ParsedFormulas(
    vtkSmartPointer<vtkExprTkFunctionParser> u, vtkSmartPointer<vtkExprTkFunctionParser> v)
    : U(std::move(u))
    , V(std::move(v))
  {
  }

  void Evaluate(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) override
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      out[i] = formulaSample(evaluate(this->U, x[i], t), evaluate(this->V, x[i], t));
    }
  }

private:
  vtkSmartPointer<vtkExprTkFunctionParser> U;
  vtkSmartPointer<vtkExprTkFunctionParser> V;
};

#if BEZMESH_HAVE_EXPRTK

using ExprTkSettings = exprtk::parser<double>::settings_store;

// One of ExprTk's own unary functions, computed as its built-in node computes it, that
// returns its last result again when it is called again with the same argument (the same
// bits): a repeated subexpression, such as sin(pi*x) in sin(pi*x)*sin(pi*x), and one of t
// alone, such as cos(pi*t/8) over a batch at one time, are computed once. The value is the
// built-in one in every case; only the number of calls changes.
class RepeatedCallCache final : public exprtk::ifunction<double>
{
public:
  using Function = double (*)(double);

  RepeatedCallCache(Function f, bool sideEffects)
    : exprtk::ifunction<double>(1)
    , F(f)
    , Value(f(0.0))
  {
    // ExprTk folds a call of a function without side effects on constants, as it folds its
    // built-in functions; ln, a free function of the parser's, it does not fold.
    this->has_side_effects() = sideEffects;
  }

  double operator()(const double& v) override
  {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (bits != this->Argument)
    {
      this->Argument = bits;
      this->Value = this->F(v);
    }
    return this->Value;
  }

private:
  Function F;
  std::uint64_t Argument = 0; // the bits of 0.0
  double Value;
};

// The functions worth a cache (transcendental ones): ExprTk's built-in ones, disabled in
// the parser and registered under their names, and the parser's ln (std::log).
struct CachedFunction
{
  const char* Name;
  ExprTkSettings::settings_base_funcs BaseFunction; // e_bf_unknown: not one of ExprTk's
  RepeatedCallCache::Function F;
};

// clang-format off
#define BEZMESH_EXPRTK_FUNCTION(name) \
  { #name, ExprTkSettings::e_bf_##name, [](double v) { return exprtk::details::numeric::name(v); } }
// clang-format on
const CachedFunction cachedFunctions[] = { BEZMESH_EXPRTK_FUNCTION(sin),
  BEZMESH_EXPRTK_FUNCTION(cos), BEZMESH_EXPRTK_FUNCTION(tan), BEZMESH_EXPRTK_FUNCTION(cot),
  BEZMESH_EXPRTK_FUNCTION(sec), BEZMESH_EXPRTK_FUNCTION(csc), BEZMESH_EXPRTK_FUNCTION(asin),
  BEZMESH_EXPRTK_FUNCTION(acos), BEZMESH_EXPRTK_FUNCTION(atan), BEZMESH_EXPRTK_FUNCTION(sinh),
  BEZMESH_EXPRTK_FUNCTION(cosh), BEZMESH_EXPRTK_FUNCTION(tanh), BEZMESH_EXPRTK_FUNCTION(asinh),
  BEZMESH_EXPRTK_FUNCTION(acosh), BEZMESH_EXPRTK_FUNCTION(atanh), BEZMESH_EXPRTK_FUNCTION(exp),
  BEZMESH_EXPRTK_FUNCTION(expm1), BEZMESH_EXPRTK_FUNCTION(log), BEZMESH_EXPRTK_FUNCTION(log10),
  BEZMESH_EXPRTK_FUNCTION(log2), BEZMESH_EXPRTK_FUNCTION(log1p), BEZMESH_EXPRTK_FUNCTION(erf),
  BEZMESH_EXPRTK_FUNCTION(erfc), BEZMESH_EXPRTK_FUNCTION(ncdf), BEZMESH_EXPRTK_FUNCTION(sinc),
  { "ln", ExprTkSettings::e_bf_unknown, [](double v) { return std::log(v); } } };
#undef BEZMESH_EXPRTK_FUNCTION

// The formulas compiled with ExprTk over this evaluator's x, y, t. ExprTk compiles the
// string the parser compiles (the formula without white space) with the parser's
// optimisations, so that the trees and their values are the parser's.
class CompiledFormulas final : public vtkBezmeshFormulaField::Evaluator
{
public:
  // nullptr when ExprTk does not compile both formulas with these symbols (they need the
  // parser's vector additions).
  static std::unique_ptr<CompiledFormulas> Compile(const std::string& u, const std::string& v)
  {
    std::unique_ptr<CompiledFormulas> formulas(new CompiledFormulas);
    exprtk::parser<double> parser;
    exprtk::symbol_table<double>& symbols = formulas->Symbols;
    symbols.add_variable("x", formulas->X);
    symbols.add_variable("y", formulas->Y);
    symbols.add_variable("t", formulas->T);
    for (std::size_t i = 0; i < std::size(cachedFunctions); ++i)
    {
      const CachedFunction& f = cachedFunctions[i];
      const bool base = f.BaseFunction != ExprTkSettings::e_bf_unknown;
      formulas->Caches[i] = std::make_unique<RepeatedCallCache>(f.F, !base);
      if (base)
      {
        parser.settings().disable_base_function(f.BaseFunction);
      }
      if (!symbols.add_reserved_function(f.Name, *formulas->Caches[i]))
      {
        return nullptr;
      }
    }
    formulas->U.register_symbol_table(symbols);
    formulas->V.register_symbol_table(symbols);
    if (!parser.compile(withoutSpaces(u), formulas->U) ||
      !parser.compile(withoutSpaces(v), formulas->V))
    {
      return nullptr;
    }
    return formulas;
  }

  void Evaluate(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) override
  {
    this->T = t;
    for (std::size_t i = 0; i < n; ++i)
    {
      this->X = x[i].x();
      this->Y = x[i].y();
      const double u = this->U.value();
      const double v = this->V.value();
      out[i] = formulaSample(u, v);
    }
  }

private:
  CompiledFormulas() = default;

  static std::string withoutSpaces(std::string formula)
  {
    formula.erase(std::remove_if(formula.begin(), formula.end(),
                    [](unsigned char c) { return std::isspace(c) != 0; }),
      formula.end());
    return formula;
  }

  double X = 0.0;
  double Y = 0.0;
  double T = 0.0;
  std::unique_ptr<RepeatedCallCache> Caches[std::size(cachedFunctions)];
  exprtk::symbol_table<double> Symbols;
  exprtk::expression<double> U;
  exprtk::expression<double> V;
};

#endif

} // namespace

//------------------------------------------------------------------------------
vtkBezmeshFormulaField::vtkBezmeshFormulaField() = default;

std::unique_ptr<vtkBezmeshFormulaField> vtkBezmeshFormulaField::Create(
  const std::string& uFormula, const std::string& vFormula, std::string& error)
{
  vtkSmartPointer<vtkExprTkFunctionParser> u = parseFormula(uFormula, "u", error);
  if (!u)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkExprTkFunctionParser> v = parseFormula(vFormula, "v", error);
  if (!v)
  {
    return nullptr;
  }
  std::unique_ptr<vtkBezmeshFormulaField> field(new vtkBezmeshFormulaField);
  field->Steady = !u->GetScalarVariableNeeded("t") && !v->GetScalarVariableNeeded("t");
  std::unique_ptr<Evaluator> first;
#if BEZMESH_HAVE_EXPRTK
  first = CompiledFormulas::Compile(uFormula, vFormula);
  field->Compiled = first != nullptr;
#endif
  if (!first)
  {
    first = std::make_unique<ParsedFormulas>(std::move(u), std::move(v));
  }
  const bool compiled = field->Compiled;
  field->Evaluators = std::make_unique<vtkBezmeshPool<Evaluator>>(
    [uFormula, vFormula, compiled]() -> std::unique_ptr<Evaluator>
    {
#if BEZMESH_HAVE_EXPRTK
      if (compiled)
      {
        return CompiledFormulas::Compile(uFormula, vFormula);
      }
#else
      (void)compiled;
#endif
      std::string ignored; // the formulas parsed once already
      return std::make_unique<ParsedFormulas>(
        parseFormula(uFormula, "u", ignored), parseFormula(vFormula, "v", ignored));
    });
  field->Evaluators->Give(std::move(first));
  return field;
}

vtkBezmeshFormulaField::~vtkBezmeshFormulaField() = default;

void vtkBezmeshFormulaField::Evaluate(
  const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const
{
  vtkBezmeshPool<Evaluator>::Lease evaluator(*this->Evaluators);
  evaluator->Evaluate(x, n, t, out);
}

bezmesh::Point2 vtkBezmeshFormulaField::velocity(const bezmesh::Point2& x, double t) const
{
  bezmesh::FieldSample s;
  this->Evaluate(&x, 1, t, &s);
  return s.velocity;
}

void vtkBezmeshFormulaField::sampleBatch(
  const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const
{
  this->Evaluate(x, n, t, out);
}

//------------------------------------------------------------------------------
std::unique_ptr<vtkBezmeshDataSetField> vtkBezmeshDataSetField::Create(
  vtkDataSet* data, const std::string& arrayName, std::string& error)
{
  if (!data)
  {
    error = "dataset velocity field: no dataset";
    return nullptr;
  }
  if (data->GetNumberOfCells() == 0)
  {
    error = "dataset velocity field: the dataset has no cells";
    return nullptr;
  }
  vtkDataArray* vectors = arrayName.empty() ? data->GetPointData()->GetVectors()
                                            : data->GetPointData()->GetArray(arrayName.c_str());
  if (!vectors)
  {
    error = arrayName.empty()
      ? std::string("dataset velocity field: the dataset has no active point vectors")
      : "dataset velocity field: the dataset has no point array \"" + arrayName + "\"";
    return nullptr;
  }
  const int components = vectors->GetNumberOfComponents();
  if (components != 2 && components != 3)
  {
    error = "dataset velocity field: point array \"" +
      std::string(vectors->GetName() ? vectors->GetName() : "") + "\" has " +
      std::to_string(components) + " components, not 2 or 3";
    return nullptr;
  }
  // A NaN or infinite vector would fail a step only when the mesh comes near it, and then
  // as a velocity somewhere in its cells: it is refused here, named by its point.
  for (vtkIdType p = 0; p < vectors->GetNumberOfTuples(); ++p)
  {
    const double u = vectors->GetComponent(p, 0);
    const double v = vectors->GetComponent(p, 1);
    if (!std::isfinite(u) || !std::isfinite(v))
    {
      std::ostringstream message;
      message << "dataset velocity field: point " << p << " of array \""
              << (vectors->GetName() ? vectors->GetName() : "") << "\" has the vector (" << u
              << ", " << v << "), not finite";
      error = message.str();
      return nullptr;
    }
  }
  std::unique_ptr<vtkBezmeshDataSetField> field(new vtkBezmeshDataSetField);
  field->Data = data;
  field->Vectors = vectors;
  field->Location = std::make_unique<vtkBezmeshCellLocation>(data);
  const vtkBezmeshCellLocation* location = field->Location.get();
  field->Scratches = std::make_unique<vtkBezmeshPool<vtkBezmeshCellLocation::Scratch>>(
    [location]() { return location->NewScratch(); });
  double bounds[6];
  data->GetBounds(bounds);
  field->Z = 0.5 * (bounds[4] + bounds[5]);
  return field;
}

vtkBezmeshDataSetField::~vtkBezmeshDataSetField() = default;

bezmesh::FieldSample vtkBezmeshDataSetField::SampleWith(
  const bezmesh::Point2& x, vtkBezmeshCellLocation::Scratch& scratch) const
{
  bezmesh::FieldSample s;
  if (!bezmesh::isFinite(x))
  {
    s.velocity = notANumber();
    s.status = bezmesh::SampleStatus::NonFinite;
    return s;
  }
  const double position[3] = { x.x(), x.y(), this->Z };
  if (this->Location->Locate(position, scratch) < 0)
  {
    s.velocity = notANumber();
    s.status = bezmesh::SampleStatus::OutOfDomain;
    return s;
  }
  vtkIdList* ids = scratch.Cell->GetPointIds();
  bezmesh::Point2 u = bezmesh::Point2::Zero();
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    const vtkIdType p = ids->GetId(i);
    u += scratch.Weights[i] *
      bezmesh::Point2(this->Vectors->GetComponent(p, 0), this->Vectors->GetComponent(p, 1));
  }
  s.velocity = u;
  s.status = bezmesh::isFinite(u) ? bezmesh::SampleStatus::Ok : bezmesh::SampleStatus::NonFinite;
  return s;
}

bezmesh::FieldSample vtkBezmeshDataSetField::sample(const bezmesh::Point2& x, double) const
{
  vtkBezmeshPool<vtkBezmeshCellLocation::Scratch>::Lease scratch(*this->Scratches);
  return this->SampleWith(x, *scratch);
}

void vtkBezmeshDataSetField::sampleBatch(
  const bezmesh::Point2* x, std::size_t n, double, bezmesh::FieldSample* out) const
{
  vtkBezmeshPool<vtkBezmeshCellLocation::Scratch>::Lease scratch(*this->Scratches);
  for (std::size_t i = 0; i < n; ++i)
  {
    out[i] = this->SampleWith(x[i], *scratch);
  }
}

bezmesh::Point2 vtkBezmeshDataSetField::velocity(const bezmesh::Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}
