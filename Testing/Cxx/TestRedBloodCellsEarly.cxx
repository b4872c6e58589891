// SPDX-License-Identifier: BSD-3-Clause
// Image baseline of the paper's experiment (Examples/RedBloodCells): the cells reaching the obstacle (t = 10).
#include "ExperimentImageTest.h"

int TestRedBloodCellsEarly(int argc, char* argv[])
{
  return compareExperimentFrame(10.0, argc, argv);
}
