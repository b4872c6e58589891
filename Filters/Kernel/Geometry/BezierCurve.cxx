#include "Geometry/BezierCurve.h"
