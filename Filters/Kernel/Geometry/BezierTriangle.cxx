#include "Geometry/BezierTriangle.h"
