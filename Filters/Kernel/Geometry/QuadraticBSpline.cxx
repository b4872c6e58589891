#include "Geometry/QuadraticBSpline.h"
