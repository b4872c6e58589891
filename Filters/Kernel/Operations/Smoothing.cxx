#include "Operations/Smoothing.h"
