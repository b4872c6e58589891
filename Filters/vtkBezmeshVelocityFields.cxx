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
#include "vtkStaticCellLocator.h"

#include <cmath>
#include <limits>
#include <sstream>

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

} // namespace

//------------------------------------------------------------------------------
std::unique_ptr<vtkBezmeshFormulaField> vtkBezmeshFormulaField::Create(
  const std::string& uFormula, const std::string& vFormula, std::string& error)
{
  std::unique_ptr<vtkBezmeshFormulaField> field(new vtkBezmeshFormulaField);
  field->U = parseFormula(uFormula, "u", error);
  if (!field->U)
  {
    return nullptr;
  }
  field->V = parseFormula(vFormula, "v", error);
  if (!field->V)
  {
    return nullptr;
  }
  field->Steady =
    !field->U->GetScalarVariableNeeded("t") && !field->V->GetScalarVariableNeeded("t");
  return field;
}

vtkBezmeshFormulaField::~vtkBezmeshFormulaField() = default;

bezmesh::Point2 vtkBezmeshFormulaField::velocity(const bezmesh::Point2& x, double t) const
{
  return bezmesh::Point2(evaluate(this->U, x, t), evaluate(this->V, x, t));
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
  field->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  field->Locator->SetDataSet(data);
  field->Locator->BuildLocator();
  field->Cell = vtkSmartPointer<vtkGenericCell>::New();
  field->Weights.resize(std::max(1, data->GetMaxCellSize()));
  double bounds[6];
  data->GetBounds(bounds);
  field->Z = 0.5 * (bounds[4] + bounds[5]);
  return field;
}

vtkBezmeshDataSetField::~vtkBezmeshDataSetField() = default;

bezmesh::FieldSample vtkBezmeshDataSetField::sample(const bezmesh::Point2& x, double) const
{
  bezmesh::FieldSample s;
  if (!bezmesh::isFinite(x))
  {
    s.velocity = notANumber();
    s.status = bezmesh::SampleStatus::NonFinite;
    return s;
  }
  double position[3] = { x.x(), x.y(), this->Z };
  double pcoords[3];
  int subId = 0;
  const vtkIdType cellId =
    this->Locator->FindCell(position, 0.0, this->Cell, subId, pcoords, this->Weights.data());
  if (cellId < 0)
  {
    s.velocity = notANumber();
    s.status = bezmesh::SampleStatus::OutOfDomain;
    return s;
  }
  vtkIdList* ids = this->Cell->GetPointIds();
  bezmesh::Point2 u = bezmesh::Point2::Zero();
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    const vtkIdType p = ids->GetId(i);
    u += this->Weights[i] *
      bezmesh::Point2(this->Vectors->GetComponent(p, 0), this->Vectors->GetComponent(p, 1));
  }
  s.velocity = u;
  s.status = bezmesh::isFinite(u) ? bezmesh::SampleStatus::Ok : bezmesh::SampleStatus::NonFinite;
  return s;
}

bezmesh::Point2 vtkBezmeshDataSetField::velocity(const bezmesh::Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}

//------------------------------------------------------------------------------
std::unique_ptr<vtkBezmeshTimeInterpolatedField> vtkBezmeshTimeInterpolatedField::Create(
  std::unique_ptr<bezmesh::VelocityField> at0, double t0,
  std::unique_ptr<bezmesh::VelocityField> at1, double t1, std::string& error)
{
  if (!at0 || !at1)
  {
    error = "time-interpolated velocity field: a field is missing";
    return nullptr;
  }
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1))
  {
    error = "time-interpolated velocity field: needs finite times t0 < t1";
    return nullptr;
  }
  if (!at0->isSteady() || !at1->isSteady())
  {
    error = "time-interpolated velocity field: both fields must be steady";
    return nullptr;
  }
  std::unique_ptr<vtkBezmeshTimeInterpolatedField> field(new vtkBezmeshTimeInterpolatedField);
  field->At0 = std::move(at0);
  field->At1 = std::move(at1);
  field->T0 = t0;
  field->T1 = t1;
  return field;
}

bezmesh::FieldSample vtkBezmeshTimeInterpolatedField::sample(
  const bezmesh::Point2& x, double t) const
{
  bezmesh::FieldSample s;
  if (!(t >= this->T0 && t <= this->T1))
  {
    s.velocity = notANumber();
    s.status = std::isfinite(t) ? bezmesh::SampleStatus::OutOfDomain
                                : bezmesh::SampleStatus::NonFinite;
    return s;
  }
  const bezmesh::FieldSample s0 = this->At0->sample(x, this->T0);
  if (s0.status != bezmesh::SampleStatus::Ok)
  {
    return s0;
  }
  const bezmesh::FieldSample s1 = this->At1->sample(x, this->T1);
  if (s1.status != bezmesh::SampleStatus::Ok)
  {
    return s1;
  }
  const double w = (t - this->T0) / (this->T1 - this->T0);
  s.velocity = (1.0 - w) * s0.velocity + w * s1.velocity;
  return s;
}

bezmesh::Point2 vtkBezmeshTimeInterpolatedField::velocity(const bezmesh::Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}
