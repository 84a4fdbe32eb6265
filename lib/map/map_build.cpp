#include "map/map_build.h"
