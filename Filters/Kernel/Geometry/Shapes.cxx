#include "Geometry/Shapes.h"
