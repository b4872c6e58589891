// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshControllerExchange
 * @brief   The communication of a set of simulations (bezmesh::ObjectExchange) over the
 *          processes of a vtkMultiProcessController, one member per process.
 *
 * Private to the module (it speaks the kernel's types). Each gather is an AllGather of the
 * lengths, then an AllGatherV of the values, on every process of the controller.
 */
#ifndef vtkBezmeshControllerExchange_h
#define vtkBezmeshControllerExchange_h

#include "Simulation/Collisions.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkMultiProcessController;

class vtkBezmeshControllerExchange : public bezmesh::ObjectExchange
{
public:
  explicit vtkBezmeshControllerExchange(vtkMultiProcessController* controller);
  ~vtkBezmeshControllerExchange() override;

  int rank() const override;
  std::vector<std::vector<double>> allGather(const std::vector<double>& mine) override;
  std::vector<std::string> allGather(const std::string& mine) override;

private:
  vtkSmartPointer<vtkMultiProcessController> Controller;
};

#endif
