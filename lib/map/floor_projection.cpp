#include "map/floor_projection.h"
