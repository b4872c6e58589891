#include "Predicates/TriangleValidity.h"
