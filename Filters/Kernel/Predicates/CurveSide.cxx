#include "Predicates/CurveSide.h"
