#include "Predicates/PointInCurvedTriangle.h"
