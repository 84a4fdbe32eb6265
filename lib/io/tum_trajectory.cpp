#include "io/tum_trajectory.h"
