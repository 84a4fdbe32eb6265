#include "io/floor_map.h"
