#include "io/octomap_io.h"
