// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezierFlowAdvector
 * @brief   Carries a Bezmesh mesh by a flow for one time step (paper section 8).
 *
 * Input 0: a Bezmesh mesh (vtkUnstructuredGrid of VTK_QUADRATIC_TRIANGLE cells with the
 * arrays of vtkBezmeshArrays.h, as vtkQuadraticBezierTriangulator emits). Optional input 1:
 * any vtkDataSet with a point vector array, the flow of FlowType DATA_SET, interpolated
 * with each cell's own shape functions (quadratic cells quadratically, curved ones
 * isoparametrically). When its pipeline advertises TIME_STEPS (two or more: a .pvd, a file
 * series, a solver's output), the filter asks for every time step from the last one at or
 * before t to the first one at or after t + TimeStep (one upstream update each, by
 * CONTINUE_EXECUTING passes, as vtkTemporalStatistics does) and blends them linearly in
 * time (vtkBezmeshTemporalFlowInput); a step [t, t + TimeStep] outside the advertised
 * times is an error. Without TIME_STEPS the dataset is a steady field.
 *
 * Output: the mesh moved from its time t to t + TimeStep (bezmesh::advect: vertices and
 * mid-edge nodes moved by the integrator, boundary B-splines refitted with the same knots,
 * every element certified; a move that would invert an element is sub-stepped). t is the
 * input's field data array Time (0 when absent); the output's Time is t + TimeStep and its
 * Step the input's Step (0 when absent) plus one. The point array BoundaryRefitResidual
 * gives each boundary piece's refit residual per distance travelled, which a
 * vtkBezierMeshMaintenance downstream uses for its tracking splits. No maintenance is done
 * here (see vtkBezierMeshMaintenance, vtkBezierMeshSimulation).
 *
 * Point fields: every vtkDoubleArray of the input's point data that is not a Bezmesh array
 * rides with the material (each node keeps its values as it moves). Other point and cell
 * arrays are dropped.
 *
 * Errors (vtkErrorMacro with the kernel's message, and an empty output): an input that is
 * not a Bezmesh mesh, an input with a cell that is not certified valid (inverted, certified
 * invalid or undecided; the message names the first such cell by its id), TimeStep <= 0 or
 * not finite, a formula that does not parse, a dataset with a NaN or infinite vector (the
 * message names the point), a NaN or infinite velocity, a point outside the field's
 * domain (a dataset that does not cover the mesh, the inside of the cylinder), a step that
 * cannot be made valid by sub-stepping.
 */
#ifndef vtkBezierFlowAdvector_h
#define vtkBezierFlowAdvector_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkBezmeshFlowTypes.h" // For the flow and integrator values
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // For the temporal flow input
#include <string> // For the formula members

class vtkBezmeshTemporalFlowInput;
class vtkDataSet;
class vtkUnstructuredGrid;

class BEZMESHFILTERS_EXPORT vtkBezierFlowAdvector : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBezierFlowAdvector* New();
  vtkTypeMacro(vtkBezierFlowAdvector, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The dataset of the DATA_SET flow, on input port 1 (optional).
   */
  void SetFlowDataConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFlowData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /**
   * The flow (vtkBezmeshFlowTypes.h): UNIFORM, RIGID_ROTATION (default), SHEAR,
   * CYLINDER_FLOW, CHANNEL_CYLINDER_FLOW, REVERSED_VORTEX, FORMULA or DATA_SET (the point
   * vectors of the dataset on input port 1: steady, or time-dependent when that input
   * advertises time steps, see the class comment).
   */
  vtkSetClampMacro(FlowType, int, vtkBezmeshFlowTypes::UNIFORM, vtkBezmeshFlowTypes::DATA_SET);
  vtkGetMacro(FlowType, int);
  void SetFlowTypeToUniform() { this->SetFlowType(vtkBezmeshFlowTypes::UNIFORM); }
  void SetFlowTypeToRigidRotation() { this->SetFlowType(vtkBezmeshFlowTypes::RIGID_ROTATION); }
  void SetFlowTypeToShear() { this->SetFlowType(vtkBezmeshFlowTypes::SHEAR); }
  void SetFlowTypeToCylinderFlow() { this->SetFlowType(vtkBezmeshFlowTypes::CYLINDER_FLOW); }
  void SetFlowTypeToChannelCylinderFlow()
  {
    this->SetFlowType(vtkBezmeshFlowTypes::CHANNEL_CYLINDER_FLOW);
  }
  void SetFlowTypeToReversedVortex() { this->SetFlowType(vtkBezmeshFlowTypes::REVERSED_VORTEX); }
  void SetFlowTypeToFormula() { this->SetFlowType(vtkBezmeshFlowTypes::FORMULA); }
  void SetFlowTypeToDataSet() { this->SetFlowType(vtkBezmeshFlowTypes::DATA_SET); }
  ///@}

  ///@{
  /**
   * UNIFORM: the velocity (u, v). Default (1, 0).
   */
  vtkSetVector2Macro(Velocity, double);
  vtkGetVector2Macro(Velocity, double);
  ///@}

  ///@{
  /**
   * RIGID_ROTATION: angular velocity, counter-clockwise for Omega > 0 (a point turns once
   * in 2 pi / Omega). Default 1.
   */
  vtkSetMacro(Omega, double);
  vtkGetMacro(Omega, double);
  ///@}

  ///@{
  /**
   * RIGID_ROTATION, CYLINDER_FLOW, CHANNEL_CYLINDER_FLOW: the centre of the rotation, of the
   * cylinder, and the channel's centre line y = Center[1]. Default (0, 0).
   */
  vtkSetVector2Macro(Center, double);
  vtkGetVector2Macro(Center, double);
  ///@}

  ///@{
  /**
   * SHEAR: u = (ShearRate y, 0). Default 1.
   */
  vtkSetMacro(ShearRate, double);
  vtkGetMacro(ShearRate, double);
  ///@}

  ///@{
  /**
   * CYLINDER_FLOW, CHANNEL_CYLINDER_FLOW: free-stream speed U along x (default 1), radius of
   * the cylinder (default 1; > 0), half width H of the channel (default 4; > radius) and the
   * number K of image doublets on each side (default 10; -1 for the closed form of the
   * infinite row). Inside the cylinder, or outside the channel, the flow is undefined.
   */
  vtkSetMacro(FreeStreamSpeed, double);
  vtkGetMacro(FreeStreamSpeed, double);
  vtkSetMacro(CylinderRadius, double);
  vtkGetMacro(CylinderRadius, double);
  vtkSetMacro(ChannelHalfWidth, double);
  vtkGetMacro(ChannelHalfWidth, double);
  vtkSetClampMacro(NumberOfImages, int, -1, 100000);
  vtkGetMacro(NumberOfImages, int);
  ///@}

  ///@{
  /**
   * REVERSED_VORTEX: the period T (default 8; > 0). The flow map over [0, T] is the identity.
   */
  vtkSetMacro(VortexPeriod, double);
  vtkGetMacro(VortexPeriod, double);
  ///@}

  ///@{
  /**
   * FORMULA: u(x, y, t) and v(x, y, t), parsed as ParaView's Calculator does
   * (vtkExprTkFunctionParser). Defaults "-y" and "x" (a rigid rotation).
   */
  vtkSetStdStringFromCharMacro(UFormula);
  vtkGetCharFromStdStringMacro(UFormula);
  vtkSetStdStringFromCharMacro(VFormula);
  vtkGetCharFromStdStringMacro(VFormula);
  ///@}

  ///@{
  /**
   * DATA_SET: the point vector array of the dataset on input port 1 (2 or 3 components, z
   * ignored). Default empty: the active point vectors.
   */
  vtkSetStdStringFromCharMacro(VectorArrayName);
  vtkGetCharFromStdStringMacro(VectorArrayName);
  ///@}

  ///@{
  /**
   * The integrator (vtkBezmeshFlowTypes.h): RK4 (default) or ADAPTIVE (Dormand-Prince 5(4)
   * with absolute and relative tolerance AdaptiveTolerance, default 1e-8).
   */
  vtkSetClampMacro(Integrator, int, vtkBezmeshFlowTypes::RK4, vtkBezmeshFlowTypes::ADAPTIVE);
  vtkGetMacro(Integrator, int);
  void SetIntegratorToRK4() { this->SetIntegrator(vtkBezmeshFlowTypes::RK4); }
  void SetIntegratorToAdaptive() { this->SetIntegrator(vtkBezmeshFlowTypes::ADAPTIVE); }
  vtkSetClampMacro(AdaptiveTolerance, double, 1e-15, 1.0);
  vtkGetMacro(AdaptiveTolerance, double);
  ///@}

  ///@{
  /**
   * Sub-steps one step may take when the whole move would invert an element (the step is
   * cut by bisection, as Mmg does). Default 64; 1 means no sub-stepping.
   */
  vtkSetClampMacro(MaximumSubSteps, int, 1, 1000000);
  vtkGetMacro(MaximumSubSteps, int);
  ///@}

  ///@{
  /**
   * The time step dt (> 0; default 0.01). dt <= 0 is an error.
   */
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  ///@}

  /**
   * Of the last run: accepted sub-steps (1 when the whole step was valid at once), and the
   * largest distance of an advected boundary check point from its refitted B-spline,
   * relative to the curve's size (what the step added to the boundary's error).
   */
  vtkGetMacro(NumberOfSubSteps, int);
  vtkGetMacro(MaximumBoundaryResidual, double);

protected:
  vtkBezierFlowAdvector();
  ~vtkBezierFlowAdvector() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Flow properties (defaults: vtkBezmeshFlow::Parameters).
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
  double TimeStep = 0.01;

  int NumberOfSubSteps = 0;
  double MaximumBoundaryResidual = 0.0;

private:
  // The time steps of a time-dependent flow input, gathered for a step.
  std::unique_ptr<vtkBezmeshTemporalFlowInput> TemporalFlow;

  vtkBezierFlowAdvector(const vtkBezierFlowAdvector&) = delete;
  void operator=(const vtkBezierFlowAdvector&) = delete;
};

#endif
