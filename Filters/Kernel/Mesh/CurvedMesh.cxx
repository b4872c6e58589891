#include "Mesh/CurvedMesh.h"
