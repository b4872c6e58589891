// SPDX-License-Identifier: BSD-3-Clause
// Image baseline of the paper's experiment (Examples/RedBloodCells): the cells wrapped around the obstacle (t = 24).
#include "ExperimentImageTest.h"

int TestRedBloodCellsLate(int argc, char* argv[])
{
  return compareExperimentFrame(24.0, argc, argv);
}
