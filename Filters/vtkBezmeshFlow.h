// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshFlow
 * @brief   The flow selection shared by vtkBezierFlowAdvector and vtkBezierMeshSimulation.
 *
 * Private to the module (it speaks the kernel's types). The filters keep their flow
 * properties as members (so that ParaView's proxies see them); each gathers them into a
 * vtkBezmeshFlow::Parameters, and everything else is done here, once: the velocity field
 * (built-in, formula or dataset), the advection options and the printout of the settings
 * (the Time / Step field data of a grid: vtkBezmeshGridTime).
 */
#ifndef vtkBezmeshFlow_h
#define vtkBezmeshFlow_h

#include "vtkBezmeshFlowTypes.h"

#include "Simulation/Advection.h"
#include "Simulation/Simulation.h"
#include "Simulation/VelocityField.h"

#include "vtkIndent.h"
#include "vtkType.h"

#include <memory>
#include <ostream>
#include <string>

class vtkDataObject;
class vtkDataSet;

class vtkBezmeshFlow
{
public:
  // The flow properties of a filter; the defaults are the filters' documented defaults.
  struct Parameters
  {
    int FlowType = vtkBezmeshFlowTypes::RIGID_ROTATION;
    double Velocity[2] = { 1.0, 0.0 };
    double Omega = 1.0;
    double Center[2] = { 0.0, 0.0 };
    double ShearRate = 1.0;
    double FreeStreamSpeed = 1.0;
    double CylinderRadius = 1.0;
    double ChannelHalfWidth = 4.0;
    int NumberOfImages = 10;
    double VortexPeriod = 8.0;
    std::string UFormula = "-y";
    std::string VFormula = "x";
    std::string VectorArrayName;
    int Integrator = vtkBezmeshFlowTypes::RK4;
    double AdaptiveTolerance = 1e-8;
    int MaximumSubSteps = 64;
  };

  /**
   * The parameters of a filter that has the flow properties (same names and getters as
   * vtkBezierFlowAdvector's).
   */
  template <typename Filter>
  static Parameters ParametersOf(Filter* f)
  {
    Parameters p;
    p.FlowType = f->GetFlowType();
    f->GetVelocity(p.Velocity);
    p.Omega = f->GetOmega();
    f->GetCenter(p.Center);
    p.ShearRate = f->GetShearRate();
    p.FreeStreamSpeed = f->GetFreeStreamSpeed();
    p.CylinderRadius = f->GetCylinderRadius();
    p.ChannelHalfWidth = f->GetChannelHalfWidth();
    p.NumberOfImages = f->GetNumberOfImages();
    p.VortexPeriod = f->GetVortexPeriod();
    p.UFormula = f->GetUFormula();
    p.VFormula = f->GetVFormula();
    p.VectorArrayName = f->GetVectorArrayName();
    p.Integrator = f->GetIntegrator();
    p.AdaptiveTolerance = f->GetAdaptiveTolerance();
    p.MaximumSubSteps = f->GetMaximumSubSteps();
    return p;
  }

  /**
   * The velocity field the parameters select. `flowData` is the dataset of input port 1
   * (used by DATA_SET only, as a steady field; a time-dependent one is a
   * vtkBezmeshFlowSeries, see vtkBezmeshTemporalFlowInput). Returns nullptr with a message in `error`
   * for parameters the field refuses (a radius <= 0, a formula that does not parse, a
   * DATA_SET flow without a dataset or without its vector array, ...).
   */
  static std::unique_ptr<bezmesh::VelocityField> CreateField(
    const Parameters& parameters, vtkDataSet* flowData, std::string& error);

  // The kernel's advection options for the parameters (integrator, tolerance, sub-steps).
  static bezmesh::AdvectionOptions AdvectionOptions(const Parameters& parameters);

  // Name of a FlowType value ("RigidRotation", ...), "Unknown" otherwise.
  static const char* FlowTypeName(int flowType);

  // Prints every parameter, one per line, as PrintSelf does.
  static void Print(const Parameters& parameters, std::ostream& os, vtkIndent indent);

  /**
   * The simulation's objects stepped through vtkSMPTools::For, one object per task: in
   * parallel on the SMP backend in use (VTK_SMP_BACKEND_IN_USE=STDThread, say; ParaView's
   * VTK defaults to Sequential) and as many threads as it is given.
   */
  static bezmesh::ParallelFor SMPParallelFor();
};

#endif
