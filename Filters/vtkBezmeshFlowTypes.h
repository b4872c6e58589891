// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkBezmeshFlowTypes.h
 * @brief  The flows and integrators a Bezmesh flow filter offers (vtkBezierFlowAdvector,
 *         vtkBezierMeshSimulation): the values of their FlowType and Integrator properties.
 */
#ifndef vtkBezmeshFlowTypes_h
#define vtkBezmeshFlowTypes_h

namespace vtkBezmeshFlowTypes
{
enum FlowType
{
  UNIFORM = 0,               // u = Velocity
  RIGID_ROTATION = 1,        // u = Omega (-(y - cy), x - cx) about Center
  SHEAR = 2,                 // u = (ShearRate y, 0)
  CYLINDER_FLOW = 3,         // potential flow past a cylinder (Center, CylinderRadius,
                             // FreeStreamSpeed)
  CHANNEL_CYLINDER_FLOW = 4, // the same in the channel |y - cy| <= ChannelHalfWidth
  REVERSED_VORTEX = 5,       // the reversed single vortex of period VortexPeriod
  FORMULA = 6,               // u = UFormula(x, y, t), v = VFormula(x, y, t)
  DATA_SET = 7               // point vectors of the dataset on input port 1
};

enum Integrator
{
  RK4 = 0,     // one classical Runge-Kutta step per (sub-)step, the paper's choice
  ADAPTIVE = 1 // Dormand-Prince 5(4) with error control (AdaptiveTolerance)
};
}

#endif
