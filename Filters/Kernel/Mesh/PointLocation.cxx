#include "Mesh/PointLocation.h"
