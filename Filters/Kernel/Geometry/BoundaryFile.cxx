#include "Geometry/BoundaryFile.h"
