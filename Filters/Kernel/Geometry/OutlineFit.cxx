#include "Geometry/OutlineFit.h"
