#include "Operations/Refinement.h"
