// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshFlow.h"

#include "vtkBezmeshVelocityFields.h"

#include "vtkDataSet.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace
{
bezmesh::Point2 centerOf(const vtkBezmeshFlow::Parameters& p)
{
  return bezmesh::Point2(p.Center[0], p.Center[1]);
}

std::unique_ptr<bezmesh::VelocityField> builtInField(const vtkBezmeshFlow::Parameters& p)
{
  switch (p.FlowType)
  {
    case vtkBezmeshFlowTypes::UNIFORM:
      return std::make_unique<bezmesh::UniformField>(bezmesh::Point2(p.Velocity[0], p.Velocity[1]));
    case vtkBezmeshFlowTypes::RIGID_ROTATION:
      return std::make_unique<bezmesh::RigidRotationField>(p.Omega, centerOf(p));
    case vtkBezmeshFlowTypes::SHEAR:
      return std::make_unique<bezmesh::ShearField>(p.ShearRate);
    case vtkBezmeshFlowTypes::CYLINDER_FLOW:
      return std::make_unique<bezmesh::CylinderFlowField>(
        p.FreeStreamSpeed, p.CylinderRadius, centerOf(p));
    case vtkBezmeshFlowTypes::CHANNEL_CYLINDER_FLOW:
      return std::make_unique<bezmesh::ChannelCylinderFlowField>(
        p.FreeStreamSpeed, p.CylinderRadius, p.ChannelHalfWidth, p.NumberOfImages, centerOf(p));
    case vtkBezmeshFlowTypes::REVERSED_VORTEX:
      return std::make_unique<bezmesh::ReversedVortexField>(p.VortexPeriod);
    default:
      return nullptr;
  }
}

bool finiteParameters(const vtkBezmeshFlow::Parameters& p)
{
  for (double v : { p.Velocity[0], p.Velocity[1], p.Omega, p.Center[0], p.Center[1], p.ShearRate,
         p.FreeStreamSpeed, p.CylinderRadius, p.ChannelHalfWidth, p.VortexPeriod })
  {
    if (!std::isfinite(v))
    {
      return false;
    }
  }
  return true;
}
}

std::unique_ptr<bezmesh::VelocityField> vtkBezmeshFlow::CreateField(
  const Parameters& parameters, vtkDataSet* flowData, std::string& error)
{
  if (!finiteParameters(parameters))
  {
    error = "a flow parameter is NaN or infinite";
    return nullptr;
  }
  if (parameters.FlowType == vtkBezmeshFlowTypes::FORMULA)
  {
    std::unique_ptr<bezmesh::VelocityField> field =
      vtkBezmeshFormulaField::Create(parameters.UFormula, parameters.VFormula, error);
    if (!field)
    {
      error = "bad formula (u = \"" + parameters.UFormula + "\", v = \"" + parameters.VFormula +
        "\"): " + error;
    }
    return field;
  }
  if (parameters.FlowType == vtkBezmeshFlowTypes::DATA_SET)
  {
    if (!flowData)
    {
      error = "the DataSet flow needs a dataset with a point vector array on input port 1";
      return nullptr;
    }
    return vtkBezmeshDataSetField::Create(flowData, parameters.VectorArrayName, error);
  }
  try
  {
    std::unique_ptr<bezmesh::VelocityField> field = builtInField(parameters);
    if (!field)
    {
      error = "unknown flow type " + std::to_string(parameters.FlowType);
    }
    return field;
  }
  catch (const bezmesh::InputError& e)
  {
    error = e.what();
    return nullptr;
  }
}

bezmesh::AdvectionOptions vtkBezmeshFlow::AdvectionOptions(const Parameters& parameters)
{
  bezmesh::AdvectionOptions options;
  options.integrator = parameters.Integrator == vtkBezmeshFlowTypes::ADAPTIVE
    ? bezmesh::AdvectionIntegrator::Adaptive
    : bezmesh::AdvectionIntegrator::RK4;
  options.adaptive.absoluteTolerance = parameters.AdaptiveTolerance;
  options.adaptive.relativeTolerance = parameters.AdaptiveTolerance;
  options.maxSubSteps = parameters.MaximumSubSteps;
  return options;
}

const char* vtkBezmeshFlow::FlowTypeName(int flowType)
{
  switch (flowType)
  {
    case vtkBezmeshFlowTypes::UNIFORM:
      return "Uniform";
    case vtkBezmeshFlowTypes::RIGID_ROTATION:
      return "RigidRotation";
    case vtkBezmeshFlowTypes::SHEAR:
      return "Shear";
    case vtkBezmeshFlowTypes::CYLINDER_FLOW:
      return "CylinderFlow";
    case vtkBezmeshFlowTypes::CHANNEL_CYLINDER_FLOW:
      return "ChannelCylinderFlow";
    case vtkBezmeshFlowTypes::REVERSED_VORTEX:
      return "ReversedVortex";
    case vtkBezmeshFlowTypes::FORMULA:
      return "Formula";
    case vtkBezmeshFlowTypes::DATA_SET:
      return "DataSet";
    default:
      return "Unknown";
  }
}

void vtkBezmeshFlow::Print(const Parameters& p, std::ostream& os, vtkIndent indent)
{
  os << indent << "FlowType: " << p.FlowType << " (" << FlowTypeName(p.FlowType) << ")\n";
  os << indent << "Velocity: (" << p.Velocity[0] << ", " << p.Velocity[1] << ")\n";
  os << indent << "Omega: " << p.Omega << "\n";
  os << indent << "Center: (" << p.Center[0] << ", " << p.Center[1] << ")\n";
  os << indent << "ShearRate: " << p.ShearRate << "\n";
  os << indent << "FreeStreamSpeed: " << p.FreeStreamSpeed << "\n";
  os << indent << "CylinderRadius: " << p.CylinderRadius << "\n";
  os << indent << "ChannelHalfWidth: " << p.ChannelHalfWidth << "\n";
  os << indent << "NumberOfImages: " << p.NumberOfImages << "\n";
  os << indent << "VortexPeriod: " << p.VortexPeriod << "\n";
  os << indent << "UFormula: " << p.UFormula << "\n";
  os << indent << "VFormula: " << p.VFormula << "\n";
  os << indent << "VectorArrayName: " << (p.VectorArrayName.empty() ? "(active vectors)" : p.VectorArrayName) << "\n";
  os << indent << "Integrator: " << (p.Integrator == vtkBezmeshFlowTypes::ADAPTIVE ? "Adaptive" : "RK4") << "\n";
  os << indent << "AdaptiveTolerance: " << p.AdaptiveTolerance << "\n";
  os << indent << "MaximumSubSteps: " << p.MaximumSubSteps << "\n";
}

bezmesh::ParallelFor vtkBezmeshFlow::SMPParallelFor()
{
  return [](int count, const std::function<void(int)>& body)
  {
    vtkSMPTools::For(0, count, 1,
      [&body](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          body(static_cast<int>(i));
        }
      });
  };
}
