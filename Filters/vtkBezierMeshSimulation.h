// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezierMeshSimulation
 * @brief   A Bezmesh mesh carried by a flow over time, for ParaView's Play (paper section
 *          8): advection and maintenance step after step (bezmesh::MeshSimulation).
 *
 * Input 0: the initial mesh (a Bezmesh vtkUnstructuredGrid, e.g. from
 * vtkQuadraticBezierTriangulator), at time StartTime; its Step field data (0 when absent)
 * numbers the first step. Optional input 1: the dataset of the DATA_SET flow, interpolated
 * with each cell's own shape functions (quadratic cells quadratically, curved ones
 * isoparametrically). When input 1 advertises TIME_STEPS (two or more: a .pvd, a file
 * series, a solver's output) the flow depends on time: to advance from the state it steps
 * from to t, the filter asks input 1 for its time steps from the last at or before that
 * state's time to the first at or after t (one upstream update each, by
 * CONTINUE_EXECUTING passes), keeps them for the run and blends them linearly in time
 * (vtkBezmeshTemporalFlowInput); a run that leaves the advertised times is an error. A
 * change upstream of input 1 (its pipeline MTime) restarts the simulation; the new
 * dataset of each time step does not. Without TIME_STEPS the dataset is steady, whatever
 * time the pipeline delivers it for. The mesh input is not asked for a time step.
 *
 * Time: the output advertises TIME_STEPS StartTime + i (EndTime - StartTime) /
 * NumberOfTimeSteps, i = 0..NumberOfTimeSteps, and that TIME_RANGE. For an UPDATE_TIME_STEP
 * t (StartTime when none is requested; times before StartTime give the initial mesh) the
 * output is the mesh at t, with DATA_TIME_STEP = t. The simulation advances by steps of
 * TimeStep on the grid StartTime + k TimeStep (each step landing exactly on its grid time);
 * when t is not on the grid, a last partial step from the grid state before t is taken on a
 * copy. Each step: advection (sub-stepped with flips and smoothing in between if an element
 * would invert), flips, smoothing, refinement, coarsening every CoarsenEvery steps,
 * collision check.
 *
 * Cache (the pattern of vtkParticleTracerBase): the grid state reached last is kept. A
 * request for t at or after it steps on from it; a request before it, or after any change
 * of a property or of an input (MTime), restarts from the input. Results do not depend on
 * the order of requests: they equal those of a fresh run, bit for bit.
 *
 * Output: the mesh at t, with field data Time and Step, the statistics of the mesh
 * (NumberOfTriangles, NumberOfVertices, MinimumAngle, MinimumJacobian, MeshArea,
 * ObjectAreas) and the report of the last step (SubSteps, Coarsened and the maintenance
 * counts; see vtkBezmeshArrays.h). Point fields: every vtkDoubleArray of the input's point
 * data that is not a Bezmesh array rides with the material and is carried through every
 * maintenance operation by interpolation.
 *
 * Progress: UpdateProgress after every step; the step loop stops when AbortExecute is set
 * (the output is then empty, the cache kept at the last step). A step that fails (NaN
 * velocity, the flow's domain left, a collision, a step that cannot be made valid): a
 * vtkErrorMacro with the kernel's message, an empty output, and the cache kept at the last
 * valid state.
 *
 * Parallel (Controller with several processes, e.g. pvbatch or pvserver under mpirun): each
 * process steps the objects of its piece of the input (vtkBSplineBoundarySource gives
 * process p of n whole loops, [p L / n, (p + 1) L / n)), and the processes step together,
 * as one simulation of every object would (bezmesh::SimulationSettings::exchange, through
 * the controller): the loops are numbered process after process (the source's global
 * numbering), and after every step the processes agree on its outcome. Collisions across
 * processes are detected: the control boxes of every process's loops are gathered by all
 * (AllGatherV), then the curves of the loops whose boxes meet, and the curves are tested
 * exactly where boxes meet, so boxes that overlap fail nothing unless the curves meet. A
 * step that fails on one process (a collision, or a failure of its own objects: then that
 * of the lowest such process) fails on every process, with the same message; the cache
 * stays at the last valid state everywhere. A process whose piece holds no object steps
 * with the others without objects (an empty output). The processes also agree on whether
 * to restart from the input and on AbortExecute, so that they take the same steps; an input
 * or a setting that one process cannot use fails every process. Every process must execute
 * the filter for every request (as ParaView's data-parallel pipelines do). A time-dependent
 * flow input must advertise the same TIME_STEPS on every process (the processes gather its
 * steps in the same passes); a step one process cannot gather fails every process.
 */
#ifndef vtkBezierMeshSimulation_h
#define vtkBezierMeshSimulation_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkBezmeshFlowTypes.h" // For the flow and integrator values
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // For the cached state
#include <string> // For the formula members

class vtkMultiProcessController;

class BEZMESHFILTERS_EXPORT vtkBezierMeshSimulation : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBezierMeshSimulation* New();
  vtkTypeMacro(vtkBezierMeshSimulation, vtkUnstructuredGridAlgorithm);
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
   * The time step dt of the simulation (default 0.01; > 0).
   */
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  ///@}

  ///@{
  /**
   * The time of the input mesh (default 0), the last advertised time (default 1; >
   * StartTime) and the number of advertised intervals (default 100; >= 1).
   */
  vtkSetMacro(StartTime, double);
  vtkGetMacro(StartTime, double);
  vtkSetMacro(EndTime, double);
  vtkGetMacro(EndTime, double);
  vtkSetClampMacro(NumberOfTimeSteps, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /**
   * Smallest logical angle wanted, in radians (default 0.45, the paper's 25.8 degrees; in
   * (0, 0.6]). Triangles with a smaller angle get their circumcentre inserted.
   */
  vtkSetMacro(MinimumAngle, double);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Longest logical edge allowed (default 0: no size bound; >= 0).
   */
  vtkSetMacro(MaximumSize, double);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /**
   * The boundary tolerance, relative to each boundary curve's size (default 1e-6; >= 0):
   * boundary pieces are split where a step's refit residual, per distance travelled, is
   * above it, and coarsening changes the boundary by at most that much. 0: no splits for
   * tracking, and coarsening keeps every boundary vertex.
   */
  vtkSetClampMacro(BoundaryTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BoundaryTolerance, double);
  ///@}

  ///@{
  /**
   * Largest angle between a boundary piece's chord and its end tangents, radians (default
   * 0.25; in (0, pi/4]); a piece that turns more is split by knot insertion.
   */
  vtkSetMacro(MaximumBoundaryTurn, double);
  vtkGetMacro(MaximumBoundaryTurn, double);
  ///@}

  ///@{
  /**
   * The three passes of the maintenance (each on by default): Lawson flips of the logical
   * mesh (curved, certified), control-point smoothing where det J / (2 A) strays, and
   * refinement (circumcentres, boundary splits).
   */
  vtkSetMacro(Flip, bool);
  vtkGetMacro(Flip, bool);
  vtkBooleanMacro(Flip, bool);
  vtkSetMacro(Smooth, bool);
  vtkGetMacro(Smooth, bool);
  vtkBooleanMacro(Smooth, bool);
  vtkSetMacro(Refine, bool);
  vtkGetMacro(Refine, bool);
  vtkBooleanMacro(Refine, bool);
  ///@}

  ///@{
  /**
   * Smoothing: curvature deviation max |det J / (2 A) - 1| above which a triangle's edges
   * are smoothed (default 0.5; > 0); whether a valid star is improved further (default on);
   * objective evaluations per NLopt run (default 400; >= 1); convergence tolerance relative
   * to the star's size (default 1e-9; > 0); step halvings when a candidate fails (default
   * 30; >= 0).
   */
  vtkSetMacro(SmoothingThreshold, double);
  vtkGetMacro(SmoothingThreshold, double);
  vtkSetMacro(SmoothingImprove, bool);
  vtkGetMacro(SmoothingImprove, bool);
  vtkBooleanMacro(SmoothingImprove, bool);
  vtkSetMacro(SmoothingMaximumEvaluations, int);
  vtkGetMacro(SmoothingMaximumEvaluations, int);
  vtkSetMacro(SmoothingTolerance, double);
  vtkGetMacro(SmoothingTolerance, double);
  vtkSetMacro(SmoothingMaximumBacktracks, int);
  vtkGetMacro(SmoothingMaximumBacktracks, int);
  ///@}

  ///@{
  /**
   * Sub-triangles a validity certificate may examine during smoothing (default 1000; >= 1).
   */
  vtkSetMacro(SubdivisionBudget, int);
  vtkGetMacro(SubdivisionBudget, int);
  ///@}

  ///@{
  /**
   * Budgets of one maintenance: flips (default 1000000) and inserted vertices (default
   * 100000); >= 0. Reaching one ends the maintenance with a valid mesh and a warning.
   */
  vtkSetMacro(MaximumFlips, vtkIdType);
  vtkGetMacro(MaximumFlips, vtkIdType);
  vtkSetMacro(MaximumInsertions, vtkIdType);
  vtkGetMacro(MaximumInsertions, vtkIdType);
  ///@}

  ///@{
  /**
   * Coarsening (function-based: the vertices whose balls of radius CoarseningScale f(p) / 2
   * do not meet are kept, the others deleted; Douglas-Peucker on the boundary): the ball
   * scale beta (default 1; > 0), the grading g of the default spacing f(p) = max(mean edge
   * length at p, g * distance to the nearest boundary vertex) (default 0.5; >= 0) and the
   * most deletions attempted (default 1000000; >= 0). With a MaximumSize h, f is at most
   * h / 2, so that coarsening does not delete vertices the refinement would put back.
   */
  vtkSetMacro(CoarseningScale, double);
  vtkGetMacro(CoarseningScale, double);
  vtkSetMacro(CoarseningGrading, double);
  vtkGetMacro(CoarseningGrading, double);
  vtkSetMacro(MaximumDeletions, int);
  vtkGetMacro(MaximumDeletions, int);
  ///@}

  ///@{
  /**
   * Coarsen after every CoarsenEvery-th step (default 10; the paper's experiment uses 20;
   * 0: never).
   */
  vtkSetClampMacro(CoarsenEvery, int, 0, VTK_INT_MAX);
  vtkGetMacro(CoarsenEvery, int);
  ///@}

  ///@{
  /**
   * Flips and smoothing between the sub-steps of a step (default on); the collision and
   * pinch check after every step (default on; objects that meet fail the step); the full
   * mesh check (every invariant) after every step (default on).
   */
  vtkSetMacro(MaintainBetweenSubSteps, bool);
  vtkGetMacro(MaintainBetweenSubSteps, bool);
  vtkBooleanMacro(MaintainBetweenSubSteps, bool);
  vtkSetMacro(DetectCollisions, bool);
  vtkGetMacro(DetectCollisions, bool);
  vtkBooleanMacro(DetectCollisions, bool);
  vtkSetMacro(CheckEveryStep, bool);
  vtkGetMacro(CheckEveryStep, bool);
  vtkBooleanMacro(CheckEveryStep, bool);
  ///@}

  ///@{
  /**
   * The processes that step the objects between them (see the class comment). Default: the
   * global controller; none, or one of a single process: this process steps alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /**
   * Of the last execution: the steps advanced (grid steps plus a partial one), and whether
   * it restarted from the input (rather than stepping on from the cache).
   */
  vtkGetMacro(NumberOfStepsTaken, int);
  vtkGetMacro(Restarted, bool);

protected:
  vtkBezierMeshSimulation();
  ~vtkBezierMeshSimulation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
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
  double StartTime = 0.0;
  double EndTime = 1.0;
  int NumberOfTimeSteps = 100;
  // Maintenance properties (defaults: bezmesh::MaintenanceSettings).
  double MinimumAngle = 0.45;
  double MaximumSize = 0.0;
  double BoundaryTolerance = 1e-6;
  double MaximumBoundaryTurn = 0.25;
  bool Flip = true;
  bool Smooth = true;
  bool Refine = true;
  double SmoothingThreshold = 0.5;
  bool SmoothingImprove = true;
  int SmoothingMaximumEvaluations = 400;
  double SmoothingTolerance = 1e-9;
  int SmoothingMaximumBacktracks = 30;
  int SubdivisionBudget = 1000;
  vtkIdType MaximumFlips = 1000000;
  vtkIdType MaximumInsertions = 100000;
  double CoarseningScale = 1.0;
  double CoarseningGrading = 0.5;
  int MaximumDeletions = 1000000;
  int CoarsenEvery = 10;
  bool MaintainBetweenSubSteps = true;
  bool DetectCollisions = true;
  bool CheckEveryStep = true;

  int NumberOfStepsTaken = 0;
  bool Restarted = false;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkBezierMeshSimulation(const vtkBezierMeshSimulation&) = delete;
  void operator=(const vtkBezierMeshSimulation&) = delete;

  // `mine` and that of every other process of the Controller (an AllReduce); `mine` alone
  // without one.
  bool EveryProcess(bool mine);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
