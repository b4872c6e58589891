<ServerManagerConfiguration>
  <!-- Bezmesh: curved (quadratic Bezier) moving meshes bounded by quadratic B-splines.
       Every property carries the class's default unless its documentation says otherwise. -->
  <ProxyGroup name="sources">
    <SourceProxy name="BSplineBoundarySource" class="vtkBSplineBoundarySource" label="B-Spline Boundary Source">
      <Documentation long_help="Quadratic B-spline boundary loops (circle, ellipse, red blood cell, rectangle, file, copies)." short_help="Quadratic B-spline boundary loops (circle, ellipse, red blood cell, rectangle, file, copies).">Boundary loops of quadratic B-splines, the input of the Quadratic Bezier Triangulator: each curve's de Boor polygon as a polyline with the knots (cell data LoopId, CurveId, Closed, EndKnot; point data Knot). Every boundary is validated (closed chains, no self-intersection, no two loops crossing or touching); invalid settings give an error and an empty output.</Documentation>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Circle"/>
          <Entry value="1" text="Ellipse"/>
          <Entry value="2" text="Red Blood Cell"/>
          <Entry value="3" text="Rectangle"/>
          <Entry value="4" text="File"/>
        </EnumerationDomain>
        <Documentation>The shape: Circle (Radius), Ellipse (SemiAxes), Red Blood Cell (the Evans-Fung cross-section, micrometres), Rectangle (RectangleSize, PiecesPerSide: four open straight curves meeting at the corners) or File (FileName, any number of loops). All are counter-clockwise, built around the origin, then scaled by Scale, rotated by Rotation and moved to Center. (The class's FittedPoints shape needs a vtkPoints object and is not offered here.) Default: Circle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="2" default_values="0 0">
        <Documentation>Where the shape's origin is moved to. Default: 0, 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Rotation" command="SetRotation" number_of_elements="1" default_values="0">
        <Documentation>Rotation of the shape, in degrees counter-clockwise. Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Scale of the shape (&gt; 0). The identity placement leaves File loops bit-exact. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Circle: the radius. Default: 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SemiAxes" command="SetSemiAxes" number_of_elements="2" default_values="2 1">
        <Documentation>Ellipse: the semi-axes along x and y before rotation. Default: 2, 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfControlPoints" command="SetNumberOfControlPoints" number_of_elements="1" default_values="24">
        <IntRangeDomain name="range" min="3" max="100000"/>
        <Documentation>De Boor points of Circle, Ellipse and Red Blood Cell (&gt;= 3). A circle's radial error is about R pi^4 / (16 N^4). Default: 24.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EqualErrorKnots" command="SetEqualErrorKnots" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Red Blood Cell: knots that give every piece of the fit about the same error, so that fewer control points reach an accuracy (within 1e-3 of the diameter: 18 instead of 22; within 1e-4: 34 instead of 45). Default: off (knots uniform in the outline's angle).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RectangleSize" command="SetRectangleSize" number_of_elements="2" default_values="4 2">
        <Documentation>Rectangle: width and height, centred on the origin before placement. Default: 4, 2.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="3"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="PiecesPerSide" command="SetPiecesPerSide" number_of_elements="2" default_values="4 2">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Rectangle: the pieces of each side along x and along y (&gt;= 1). Default: 4, 2.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="3"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfCopies" command="SetNumberOfCopies" number_of_elements="2" default_values="1 1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Copies of the shape's loops: columns and rows (&gt;= 1). Loops are numbered copy by copy; with several ranks each rank gets whole loops (piece p of n gets loops [p L / n, (p + 1) L / n)). Default: 1, 1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CopySpacing" command="SetCopySpacing" number_of_elements="2" default_values="10 10">
        <Documentation>Copies: the spacing between neighbouring copies along x and y. Default: 10, 10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CopyRotation" command="SetCopyRotation" number_of_elements="1" default_values="0">
        <Documentation>Copies: copy k is turned by k CopyRotation degrees about Center. Default: 0.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>File: the boundary file (format: Data/Boundaries/README.md). Default: "" (none).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="4"/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="QuadraticBezierTriangulator" class="vtkQuadraticBezierTriangulator" label="Quadratic Bezier Triangulator">
      <Documentation long_help="Curved quadratic triangle mesh of B-spline loops." short_help="Curved quadratic triangle mesh of B-spline loops.">Meshes the inside of quadratic B-spline loops with curved quadratic triangles: boundary edges are exactly the B-splines' Bezier pieces, interior edges straight, every cell certified valid (det J &gt; 0 everywhere), the logical mesh Delaunay with its smallest angle at least MinimumAngle away from small input angles. Bad input gives an error and an empty output.</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Boundary loops of quadratic B-splines as the B-Spline Boundary Source writes them (each de Boor polygon a polyline, with LoopId, CurveId, Closed, EndKnot and Knot).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="0.45">
        <DoubleRangeDomain name="range" min="0" max="0.6"/>
        <Documentation>Smallest angle of the logical (straight) mesh, in radians (the paper's 0.45 = 25.8 degrees; smooth inputs reach 0.5236 = 30 degrees). Values above 0.6 are refused: refinement would not terminate. Default: 0.45.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSize" command="SetMaximumSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Longest logical edge allowed, in input units (0: no bound; the size follows from the boundary and the angle bound). Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryTurn" command="SetMaximumBoundaryTurn" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.01" max="0.7853981633974483"/>
        <Documentation>Largest angle, in radians, between a boundary piece's chord and its end tangents; pieces that turn more are split by knot insertion (the curve does not change). At most pi/4. Default: 0.25.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RegionRule" command="SetRegionRule" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nesting Parity"/>
          <Entry value="1" text="All Enclosed"/>
        </EnumerationDomain>
        <Documentation>Which regions are meshed: Nesting Parity (regions inside an odd number of loops; holes stay empty) or All Enclosed (every region inside some loop: a channel and the cells in it). Default: Nesting Parity.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumInsertions" command="SetMaximumInsertions" number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <Documentation>Most vertices refinement may insert (and 10 visits of a queued triangle each). When reached, the output is a valid mesh that may not meet MinimumAngle or MaximumSize everywhere (with a warning). Default: 1000000.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="ComputeQuality" command="SetComputeQuality" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also compute the per-cell quality arrays of the Bezier Mesh Quality filter (MinJacobian, Valid, ...). Default: off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AchievedMinimumAngleInfo" command="GetAchievedMinimumAngle" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Of the last run: the smallest logical angle, in radians.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CertifiedMinimumJacobianInfo" command="GetCertifiedMinimumJacobian" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Of the last run: the certified lower bound of the smallest det J.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfBoundarySplitsInfo" command="GetNumberOfBoundarySplits" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Of the last run: boundary knot insertions.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfInteriorInsertionsInfo" command="GetNumberOfInteriorInsertions" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Of the last run: interior insertions.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
        <Representation view="RenderView" type="BezmeshCurvedRepresentation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="BezierMeshQuality" class="vtkBezierMeshQuality" label="Bezier Mesh Quality">
      <Documentation long_help="Certified validity and quality of quadratic triangles." short_help="Certified validity and quality of quadratic triangles.">Certified validity and curvature quality of quadratic triangles, per cell: MinJacobian, MinJacobianLocation, MinJacobianRatio, MaxJacobianRatio, LogicalTau, ControlNetTau, MinAngleDegrees and Valid (1 certified valid, 0 certified invalid, -1 undecided).</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>Any vtkUnstructuredGrid; cells that are not VTK_QUADRATIC_TRIANGLE get NaN values and Valid = -1, with one warning.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SubdivisionBudget" command="SetSubdivisionBudget" number_of_elements="1" default_values="1000">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Most sub-triangles the validity certificate may examine per cell before it answers undecided (Valid = -1); at least 1. Default: 1000.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfInvalidCellsInfo" command="GetNumberOfInvalidCells" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Of the last run: cells certified invalid.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfUndecidedCellsInfo" command="GetNumberOfUndecidedCells" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Of the last run: cells left undecided within SubdivisionBudget.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
        <Representation view="RenderView" type="BezmeshCurvedRepresentation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="BezierFlowAdvector" class="vtkBezierFlowAdvector" label="Bezier Flow Advector">
      <Documentation long_help="One advection step of a curved mesh." short_help="One advection step of a curved mesh.">Carries a Bezmesh mesh by a flow for one time step (paper section 8): vertices and mid-edge nodes moved by the integrator, boundary B-splines refitted with the same knots, every element certified; a move that would invert an element is sub-stepped. The output's Time is the input's plus TimeStep, its Step one more. No maintenance.</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A Bezmesh mesh (VTK_QUADRATIC_TRIANGLE cells with the Bezmesh arrays), as the Quadratic Bezier Triangulator emits; its field data Time (0 when absent) is the start of the step.</Documentation>
      </InputProperty>
      <InputProperty name="FlowData" command="SetInputConnection" port_index="1" null_on_empty="1" label="Flow Data">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional second input: any dataset with a point vector array, the flow of the Flow Type Data Set (VectorArrayName, or the active point vectors), interpolated with each cell's own shape functions (quadratic cells quadratically). When it has time steps (a .pvd or a file series, a solver's output) the flow follows them, linear in time between steps; a run outside its times is an error. Default: none.</Documentation>
      </InputProperty>
      <IntVectorProperty name="FlowType" command="SetFlowType" number_of_elements="1" default_values="1" label="Flow Type">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Rigid Rotation"/>
          <Entry value="2" text="Shear"/>
          <Entry value="3" text="Cylinder Flow"/>
          <Entry value="4" text="Channel Cylinder Flow"/>
          <Entry value="5" text="Reversed Vortex"/>
          <Entry value="6" text="Formula"/>
          <Entry value="7" text="Data Set"/>
        </EnumerationDomain>
        <Documentation>The flow: Uniform, Rigid Rotation, Shear, Cylinder Flow, Channel Cylinder Flow, Reversed Vortex, Formula, or Data Set (the point vectors of the Flow Data input; blended in time when that input advertises time steps, else steady). Default: Rigid Rotation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Velocity" command="SetVelocity" number_of_elements="2" default_values="1 0">
        <Documentation>Uniform: the velocity (u, v). Default: 1, 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Omega" command="SetOmega" number_of_elements="1" default_values="1">
        <Documentation>Rigid Rotation: the angular velocity, counter-clockwise for Omega &gt; 0 (a point turns once in 2 pi / Omega). Default: 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="2" default_values="0 0">
        <Documentation>Rigid Rotation, Cylinder Flow, Channel Cylinder Flow: the centre of the rotation, of the cylinder, and the channel's centre line y = Center[1]. Default: 0, 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShearRate" command="SetShearRate" number_of_elements="1" default_values="1">
        <Documentation>Shear: u = (ShearRate y, 0). Default: 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FreeStreamSpeed" command="SetFreeStreamSpeed" number_of_elements="1" default_values="1">
        <Documentation>Cylinder Flow, Channel Cylinder Flow: the free-stream speed U along x. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CylinderRadius" command="SetCylinderRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cylinder Flow, Channel Cylinder Flow: the radius of the cylinder (&gt; 0). Inside the cylinder the flow is undefined. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ChannelHalfWidth" command="SetChannelHalfWidth" number_of_elements="1" default_values="4">
        <Documentation>Channel Cylinder Flow: the half width H of the channel |y - Center[1]| &lt;= H (&gt; CylinderRadius). Outside the channel the flow is undefined. Default: 4.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="4"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfImages" command="SetNumberOfImages" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="100000"/>
        <Documentation>Channel Cylinder Flow: the number K of image doublets on each side of the cylinder; -1 for the closed form of the infinite row. Default: 10.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="4"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="VortexPeriod" command="SetVortexPeriod" number_of_elements="1" default_values="8">
        <Documentation>Reversed Vortex: the period T (&gt; 0); the flow map over [0, T] is the identity. Default: 8.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="5"/>
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="UFormula" command="SetUFormula" number_of_elements="1" default_values="-y">
        <Documentation>Formula: u(x, y, t), parsed as the Calculator does (vtkExprTkFunctionParser). Default: "-y".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="6"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="VFormula" command="SetVFormula" number_of_elements="1" default_values="x">
        <Documentation>Formula: v(x, y, t), parsed as the Calculator does (vtkExprTkFunctionParser). Default: "x".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="6"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="VectorArrayName" command="SetVectorArrayName" number_of_elements="1" default_values="">
        <Documentation>Data Set: the point vector array of the Flow Data input (2 or 3 components, z ignored); empty: the active point vectors. Default: "".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="7"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Integrator" command="SetIntegrator" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="RK4"/>
          <Entry value="1" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>The integrator: RK4 (one classical Runge-Kutta step per step or sub-step, the paper's choice) or Adaptive (Dormand-Prince 5(4) with error control). Default: RK4.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AdaptiveTolerance" command="SetAdaptiveTolerance" number_of_elements="1" default_values="1e-08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-15" max="1"/>
        <Documentation>Adaptive: the absolute and relative tolerance of the error control, in [1e-15, 1]. Default: 1e-08.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSubSteps" command="SetMaximumSubSteps" number_of_elements="1" default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Sub-steps one step may take when the whole move would invert an element (the step is cut by bisection, as Mmg does); 1 means no sub-stepping. Default: 64.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1" default_values="0.01" label="Time Step">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The time step dt (&gt; 0): the output is the mesh at Time + dt. Default: 0.01.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSubStepsInfo" command="GetNumberOfSubSteps" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Of the last run: accepted sub-steps (1 when the whole step was valid at once).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryResidualInfo" command="GetMaximumBoundaryResidual" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Of the last run: the largest distance of an advected boundary check point from its refitted B-spline, relative to the curve's size (what the step added to the boundary's error).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
        <Representation view="RenderView" type="BezmeshCurvedRepresentation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="BezierMeshMaintenance" class="vtkBezierMeshMaintenance" label="Bezier Mesh Maintenance">
      <Documentation long_help="Flips, smoothing, refinement and coarsening of a curved mesh." short_help="Flips, smoothing, refinement and coarsening of a curved mesh.">Repairs a Bezmesh mesh that a flow has spoiled (paper sections 5.2, 6, 7): certified curved flips back to Delaunay, smoothing of badly curved edges, refinement to MinimumAngle, optionally coarsening first. The counts of the maintenance are added as field data.</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A Bezmesh mesh (VTK_QUADRATIC_TRIANGLE cells with the Bezmesh arrays); its Time and Step field data are passed on.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="0.45">
        <DoubleRangeDomain name="range" min="0" max="0.6"/>
        <Documentation>Smallest logical angle wanted, in radians (the paper's 0.45 = 25.8 degrees; in (0, 0.6]). Triangles with a smaller angle get their circumcentre inserted. Default: 0.45.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSize" command="SetMaximumSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Longest logical edge allowed (0: no size bound; &gt;= 0). Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundaryTolerance" command="SetBoundaryTolerance" number_of_elements="1" default_values="1e-06" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The boundary tolerance, relative to each curve's size: coarsening changes the boundary by at most that much (0: it keeps the boundary). The splits that keep a moving boundary within it need the advection's refit residuals, which Bezier Mesh Simulation passes on and this filter does not have. Default: 1e-6.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryTurn" command="SetMaximumBoundaryTurn" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="0.7853981633974483"/>
        <Documentation>Largest angle, in radians, between a boundary piece's chord and its end tangents (in (0, pi/4]); a piece that turns more is split by knot insertion. Default: 0.25.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Flip" command="SetFlip" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Lawson flips of the logical mesh back to Delaunay (curved flips, each certified). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smooth" command="SetSmooth" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Control-point smoothing of edges where det J / (2 A) strays more than SmoothingThreshold from 1. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Refine" command="SetRefine" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refinement: circumcentre insertion and boundary knot insertion until every logical angle is at least MinimumAngle (away from small input angles). Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingThreshold" command="SetSmoothingThreshold" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: the curvature deviation max |det J / (2 A) - 1| above which a triangle's edges are smoothed (&gt; 0). Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingImprove" command="SetSmoothingImprove" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Smoothing: whether a valid star is improved further. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingMaximumEvaluations" command="SetSmoothingMaximumEvaluations" number_of_elements="1" default_values="400" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Smoothing: objective evaluations per NLopt run (&gt;= 1). Default: 400.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingTolerance" command="SetSmoothingTolerance" number_of_elements="1" default_values="1e-09" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: convergence tolerance relative to the star's size (&gt; 0). Default: 1e-09.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingMaximumBacktracks" command="SetSmoothingMaximumBacktracks" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: step halvings when a candidate fails (&gt;= 0). Default: 30.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubdivisionBudget" command="SetSubdivisionBudget" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Sub-triangles a validity certificate may examine during smoothing (&gt;= 1). Default: 1000.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumFlips" command="SetMaximumFlips" number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <Documentation>Budget of one maintenance: flips (&gt;= 0). Reaching it ends the maintenance with a valid mesh and a warning. Default: 1000000.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="MaximumInsertions" command="SetMaximumInsertions" number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <Documentation>Budget of one maintenance: inserted vertices (&gt;= 0). Reaching it ends the maintenance with a valid mesh and a warning. Default: 100000.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="CoarseningScale" command="SetCoarseningScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the ball scale beta (&gt; 0); vertices whose balls of radius beta f(p) / 2 do not meet are kept, the others deleted. With a MaximumSize h, f is at most h / 2, so that coarsening does not delete vertices the refinement would put back. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoarseningGrading" command="SetCoarseningGrading" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the grading g of the default spacing f(p) = max(mean edge length at p, g * distance to the nearest boundary vertex) (&gt;= 0). Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumDeletions" command="SetMaximumDeletions" number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the most deletions attempted (&gt;= 0). Default: 1000000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Coarsen" command="SetCoarsen" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Coarsen first (function-based coarsening, then the maintenance). Default: off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AchievedMinimumAngleInfo" command="GetAchievedMinimumAngle" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Of the last run: the smallest logical angle of the output, in radians.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BudgetExhaustedInfo" command="GetBudgetExhausted" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Of the last run: 1 when a budget ended the maintenance early.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
        <Representation view="RenderView" type="BezmeshCurvedRepresentation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="BezierMeshSimulation" class="vtkBezierMeshSimulation" label="Bezier Mesh Simulation">
      <Documentation long_help="Curved mesh moved by a flow over time (Play)." short_help="Curved mesh moved by a flow over time (Play).">A Bezmesh mesh carried by a flow over time, for Play (paper section 8): advection and maintenance step after step. The output advertises the times StartTime + i (EndTime - StartTime) / NumberOfTimeSteps and gives the mesh at the requested time, with field data Time, Step, the mesh statistics and the last step's report. Results equal a fresh run bit for bit whatever the order of requests.</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The initial mesh (a Bezmesh mesh, e.g. from the Quadratic Bezier Triangulator), at time StartTime. It is not asked for a time step.</Documentation>
      </InputProperty>
      <InputProperty name="FlowData" command="SetInputConnection" port_index="1" null_on_empty="1" label="Flow Data">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional second input: any dataset with a point vector array, the flow of the Flow Type Data Set (VectorArrayName, or the active point vectors), interpolated with each cell's own shape functions (quadratic cells quadratically). When it has time steps (a .pvd or a file series, a solver's output) the flow follows them, linear in time between steps; a run outside its times is an error. Default: none.</Documentation>
      </InputProperty>
      <IntVectorProperty name="FlowType" command="SetFlowType" number_of_elements="1" default_values="2" label="Flow Type">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Rigid Rotation"/>
          <Entry value="2" text="Shear"/>
          <Entry value="3" text="Cylinder Flow"/>
          <Entry value="4" text="Channel Cylinder Flow"/>
          <Entry value="5" text="Reversed Vortex"/>
          <Entry value="6" text="Formula"/>
          <Entry value="7" text="Data Set"/>
        </EnumerationDomain>
        <Documentation>The flow: Uniform, Rigid Rotation, Shear, Cylinder Flow, Channel Cylinder Flow, Reversed Vortex, Formula, or Data Set (the point vectors of the Flow Data input, steady). The plugin's default is Shear, so that the default circle visibly deforms over the default times (the class's own default, Rigid Rotation about the origin, turns the default circle into itself). Default: Shear.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Velocity" command="SetVelocity" number_of_elements="2" default_values="1 0">
        <Documentation>Uniform: the velocity (u, v). Default: 1, 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Omega" command="SetOmega" number_of_elements="1" default_values="1">
        <Documentation>Rigid Rotation: the angular velocity, counter-clockwise for Omega &gt; 0 (a point turns once in 2 pi / Omega). Default: 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="2" default_values="0 0">
        <Documentation>Rigid Rotation, Cylinder Flow, Channel Cylinder Flow: the centre of the rotation, of the cylinder, and the channel's centre line y = Center[1]. Default: 0, 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShearRate" command="SetShearRate" number_of_elements="1" default_values="1">
        <Documentation>Shear: u = (ShearRate y, 0). Default: 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FreeStreamSpeed" command="SetFreeStreamSpeed" number_of_elements="1" default_values="1">
        <Documentation>Cylinder Flow, Channel Cylinder Flow: the free-stream speed U along x. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CylinderRadius" command="SetCylinderRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cylinder Flow, Channel Cylinder Flow: the radius of the cylinder (&gt; 0). Inside the cylinder the flow is undefined. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ChannelHalfWidth" command="SetChannelHalfWidth" number_of_elements="1" default_values="4">
        <Documentation>Channel Cylinder Flow: the half width H of the channel |y - Center[1]| &lt;= H (&gt; CylinderRadius). Outside the channel the flow is undefined. Default: 4.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="4"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfImages" command="SetNumberOfImages" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="100000"/>
        <Documentation>Channel Cylinder Flow: the number K of image doublets on each side of the cylinder; -1 for the closed form of the infinite row. Default: 10.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="4"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="VortexPeriod" command="SetVortexPeriod" number_of_elements="1" default_values="8">
        <Documentation>Reversed Vortex: the period T (&gt; 0); the flow map over [0, T] is the identity. Default: 8.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="5"/>
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="UFormula" command="SetUFormula" number_of_elements="1" default_values="-y">
        <Documentation>Formula: u(x, y, t), parsed as the Calculator does (vtkExprTkFunctionParser). Default: "-y".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="6"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="VFormula" command="SetVFormula" number_of_elements="1" default_values="x">
        <Documentation>Formula: v(x, y, t), parsed as the Calculator does (vtkExprTkFunctionParser). Default: "x".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="6"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="VectorArrayName" command="SetVectorArrayName" number_of_elements="1" default_values="">
        <Documentation>Data Set: the point vector array of the Flow Data input (2 or 3 components, z ignored); empty: the active point vectors. Default: "".</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" value="7"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Integrator" command="SetIntegrator" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="RK4"/>
          <Entry value="1" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>The integrator: RK4 (one classical Runge-Kutta step per step or sub-step, the paper's choice) or Adaptive (Dormand-Prince 5(4) with error control). Default: RK4.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AdaptiveTolerance" command="SetAdaptiveTolerance" number_of_elements="1" default_values="1e-08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-15" max="1"/>
        <Documentation>Adaptive: the absolute and relative tolerance of the error control, in [1e-15, 1]. Default: 1e-08.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSubSteps" command="SetMaximumSubSteps" number_of_elements="1" default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Sub-steps one step may take when the whole move would invert an element (the step is cut by bisection, as Mmg does); 1 means no sub-stepping. Default: 64.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1" default_values="0.01" label="Time Step">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The time step dt of the simulation (&gt; 0). It advances on the grid StartTime + k dt; a requested time off the grid is reached by a last partial step on a copy. Default: 0.01.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StartTime" command="SetStartTime" number_of_elements="1" default_values="0">
        <Documentation>The time of the input mesh; earlier requested times give the input mesh. Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndTime" command="SetEndTime" number_of_elements="1" default_values="1">
        <Documentation>The last advertised time (&gt; StartTime). Default: 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>The number of advertised intervals between StartTime and EndTime (&gt;= 1): the animation's time steps. Default: 100.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="0.45">
        <DoubleRangeDomain name="range" min="0" max="0.6"/>
        <Documentation>Smallest logical angle wanted, in radians (the paper's 0.45 = 25.8 degrees; in (0, 0.6]). Triangles with a smaller angle get their circumcentre inserted. Default: 0.45.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSize" command="SetMaximumSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Longest logical edge allowed (0: no size bound; &gt;= 0). Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundaryTolerance" command="SetBoundaryTolerance" number_of_elements="1" default_values="1e-06" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The boundary tolerance, relative to each curve's size: boundary pieces are split where a step's refit residual, per distance travelled, is above it, and coarsening changes the boundary by at most that much (0: no tracking splits; coarsening keeps the boundary). Default: 1e-6.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryTurn" command="SetMaximumBoundaryTurn" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="0.7853981633974483"/>
        <Documentation>Largest angle, in radians, between a boundary piece's chord and its end tangents (in (0, pi/4]); a piece that turns more is split by knot insertion. Default: 0.25.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Flip" command="SetFlip" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Lawson flips of the logical mesh back to Delaunay (curved flips, each certified). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smooth" command="SetSmooth" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Control-point smoothing of edges where det J / (2 A) strays more than SmoothingThreshold from 1. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Refine" command="SetRefine" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refinement: circumcentre insertion and boundary knot insertion until every logical angle is at least MinimumAngle (away from small input angles). Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingThreshold" command="SetSmoothingThreshold" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: the curvature deviation max |det J / (2 A) - 1| above which a triangle's edges are smoothed (&gt; 0). Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingImprove" command="SetSmoothingImprove" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Smoothing: whether a valid star is improved further. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingMaximumEvaluations" command="SetSmoothingMaximumEvaluations" number_of_elements="1" default_values="400" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Smoothing: objective evaluations per NLopt run (&gt;= 1). Default: 400.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingTolerance" command="SetSmoothingTolerance" number_of_elements="1" default_values="1e-09" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: convergence tolerance relative to the star's size (&gt; 0). Default: 1e-09.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingMaximumBacktracks" command="SetSmoothingMaximumBacktracks" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Smoothing: step halvings when a candidate fails (&gt;= 0). Default: 30.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubdivisionBudget" command="SetSubdivisionBudget" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Sub-triangles a validity certificate may examine during smoothing (&gt;= 1). Default: 1000.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumFlips" command="SetMaximumFlips" number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <Documentation>Budget of one maintenance: flips (&gt;= 0). Reaching it ends the maintenance with a valid mesh and a warning. Default: 1000000.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="MaximumInsertions" command="SetMaximumInsertions" number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <Documentation>Budget of one maintenance: inserted vertices (&gt;= 0). Reaching it ends the maintenance with a valid mesh and a warning. Default: 100000.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="CoarseningScale" command="SetCoarseningScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the ball scale beta (&gt; 0); vertices whose balls of radius beta f(p) / 2 do not meet are kept, the others deleted. With a MaximumSize h, f is at most h / 2, so that coarsening does not delete vertices the refinement would put back. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoarseningGrading" command="SetCoarseningGrading" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the grading g of the default spacing f(p) = max(mean edge length at p, g * distance to the nearest boundary vertex) (&gt;= 0). Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumDeletions" command="SetMaximumDeletions" number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Coarsening: the most deletions attempted (&gt;= 0). Default: 1000000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoarsenEvery" command="SetCoarsenEvery" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Coarsen after every CoarsenEvery-th step (the paper's experiment uses 20; 0: never). Default: 10.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaintainBetweenSubSteps" command="SetMaintainBetweenSubSteps" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Flips and smoothing between the sub-steps of a step. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DetectCollisions" command="SetDetectCollisions" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>The collision and pinch check after every step (objects that meet fail the step). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CheckEveryStep" command="SetCheckEveryStep" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>The full mesh check (every invariant) after every step. Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The advertised times StartTime + i (EndTime - StartTime) / NumberOfTimeSteps, i = 0..NumberOfTimeSteps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
        <Documentation>The advertised time range [StartTime, EndTime].</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfStepsTakenInfo" command="GetNumberOfStepsTaken" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Of the last execution: the steps advanced (grid steps plus a partial one).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestartedInfo" command="GetRestarted" number_of_elements="1" default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Of the last execution: 1 when it restarted from the input rather than stepping on from the cache.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Bezmesh"/>
        <Representation view="RenderView" type="BezmeshCurvedRepresentation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <!-- Curved cells drawn curved: ParaView's Surface representation with a Nonlinear
         Subdivision Level of 3 (each curved edge drawn as 8 segments; ParaView's default is 1,
         2 segments). The filters above ask for it by their Representation hint. -->
    <RepresentationProxy name="BezmeshCurvedSurfaceRepresentation" class="vtkGeometryRepresentationWithFaces" processes="client|renderserver|dataserver" base_proxygroup="representations" base_proxyname="SurfaceRepresentation">
      <IntVectorProperty name="NonlinearSubdivisionLevel" command="SetNonlinearSubdivisionLevel" number_of_elements="1" default_values="3" override="1">
        <IntRangeDomain name="range" min="0" max="4"/>
        <Documentation>Subdivisions of quadratic cells when drawn (each level halves the segments of a curved edge). Default for Bezmesh outputs: 3.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>
    <PVRepresentationProxy name="BezmeshCurvedRepresentation" class="vtkPVCompositeRepresentation" processes="client|renderserver|dataserver" base_proxygroup="representations" base_proxyname="UnstructuredGridRepresentation">
      <Documentation>ParaView's unstructured grid representation whose surface draws quadratic cells with Nonlinear Subdivision Level 3.</Documentation>
      <SubProxy>
        <Proxy name="SurfaceRepresentation" proxygroup="representations" proxyname="BezmeshCurvedSurfaceRepresentation" override="1"/>
        <ExposedProperties>
          <PropertyGroup panel_visibility="default" panel_widget="ColorEditor" label="Coloring">
            <Property name="AmbientColor"/>
            <Property name="ColorArrayName"/>
            <Property name="DiffuseColor"/>
            <Property name="LookupTable"/>
            <Property name="UseSeparateColorMap"/>
          </PropertyGroup>
          <PropertyGroup label="Scalar Coloring">
            <Property name="MapScalars" panel_visibility="advanced"/>
            <Property name="MultiComponentsMapping" panel_visibility="advanced"/>
            <Property name="InterpolateScalarsBeforeMapping" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Styling">
            <Property name="Opacity" panel_visibility="default"/>
            <Property name="PointSize" panel_visibility="advanced" panel_visibility_default_for_representation="points"/>
            <Property name="LineWidth" panel_visibility="advanced" panel_visibility_default_for_representation="wireframe"/>
            <Property name="RenderLinesAsTubes" panel_visibility="advanced" panel_visibility_default_for_representation="wireframe"/>
            <Property name="RenderPointsAsSpheres" panel_visibility="advanced" panel_visibility_default_for_representation="points"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Volume" inverse="1"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Lighting">
            <Property name="Interpolation" panel_visibility="advanced"/>
            <Property name="Specular" panel_visibility="default"/>
            <Property name="SpecularColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="InteractiveSelectionColor" panel_visibility="never"/>
            <Property name="SpecularPower" panel_visibility="advanced"/>
            <Property name="Luminosity" panel_visibility="advanced"/>
            <Property name="Ambient" panel_visibility="advanced"/>
            <Property name="Diffuse" panel_visibility="advanced"/>
            <Property name="Roughness" panel_visibility="advanced"/>
            <Property name="Metallic" panel_visibility="advanced"/>
            <Property name="EdgeTint" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="Anisotropy" panel_visibility="advanced"/>
            <Property name="AnisotropyRotation" panel_visibility="advanced"/>
            <Property name="BaseIOR" panel_visibility="advanced"/>
            <Property name="CoatStrength" panel_visibility="advanced"/>
            <Property name="CoatIOR" panel_visibility="advanced"/>
            <Property name="CoatRoughness" panel_visibility="advanced"/>
            <Property name="CoatColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="SelectTCoordArray" panel_visibility="advanced"/>
            <Property name="SelectNormalArray" panel_visibility="advanced"/>
            <Property name="SelectTangentArray" panel_visibility="advanced"/>
            <Property name="Texture" panel_visibility="advanced"/>
            <Property name="RepeatTextures" panel_visibility="advanced"/>
            <Property name="InterpolateTextures" panel_visibility="advanced"/>
            <Property name="SeamlessU" panel_visibility="advanced"/>
            <Property name="SeamlessV" panel_visibility="advanced"/>
            <Property name="UseMipmapTextures" panel_visibility="advanced"/>
            <Property name="ShowTexturesOnBackface" panel_visibility="advanced"/>
            <Property name="BaseColorTexture" panel_visibility="advanced"/>
            <Property name="NormalTexture" panel_visibility="advanced"/>
            <Property name="NormalScale" panel_visibility="advanced"/>
            <Property name="CoatNormalTexture" panel_visibility="advanced"/>
            <Property name="CoatNormalScale" panel_visibility="advanced"/>
            <Property name="MaterialTexture" panel_visibility="advanced"/>
            <Property name="OcclusionStrength" panel_visibility="advanced"/>
            <Property name="AnisotropyTexture" panel_visibility="advanced"/>
            <Property name="EmissiveTexture" panel_visibility="advanced"/>
            <Property name="EmissiveFactor" panel_visibility="advanced"/>
            <Property name="FlipTextures" panel_visibility="advanced"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Volume" inverse="1"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Edge Styling">
            <Property name="EdgeColor" panel_widget="color_selector_with_palette" panel_visibility="advanced" panel_visibility_default_for_representation="Surface With Edges"/>
          </PropertyGroup>
          <PropertyGroup label="Backface Styling">
            <Property name="BackfaceRepresentation" panel_visibility="advanced"/>
            <Property name="BackfaceAmbientColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="BackfaceDiffuseColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="BackfaceOpacity" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Transforming">
            <Property name="Position" panel_visibility="advanced"/>
            <Property name="Scale" panel_visibility="advanced"/>
            <Property name="Orientation" panel_visibility="advanced"/>
            <Property name="Origin" panel_visibility="advanced"/>
            <Property name="CoordinateShiftScaleMethod" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Miscellaneous">
            <Property name="Pickable" panel_visibility="advanced"/>
            <Property name="StaticMode" panel_visibility="never"/>
            <Property name="SuppressLOD" panel_visibility="never"/>
            <Property name="UserTransform" panel_visibility="never"/>
            <Property name="Triangulate" panel_visibility="advanced"/>
            <Property name="UseShaderReplacements" panel_visibility="advanced"/>
            <Property name="ShaderReplacements" panel_visibility="advanced"/>
            <Property name="NonlinearSubdivisionLevel" panel_visibility="advanced"/>
            <Property name="BlockColorsDistinctValues" panel_visibility="advanced"/>
            <Property name="UseDataPartitions" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup panel_visibility="advanced" label="Ray Tracing">
            <Property name="OSPRayUseScaleArray"/>
            <Property name="OSPRayScaleArray"/>
            <Property name="OSPRayScaleFunction"/>
            <Property name="OSPRayMaterial"/>
          </PropertyGroup>
          <PropertyGroup label="Blocks" panel_widget="DataAssemblyEditor" panel_visibility="multiblock_inspector">
            <Property name="BlockSelectors" function="Selectors"/>
            <Property name="BlockColors" function="Colors"/>
            <Property name="BlockOpacities" function="Opacities"/>
            <Hints>
              <DataAssemblyPropertyWidget use_inputname_as_header="1" link_active_selection="1"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </PVRepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
