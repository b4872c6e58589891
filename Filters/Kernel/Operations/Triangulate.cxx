#include "Operations/Triangulate.h"
