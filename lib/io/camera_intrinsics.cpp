#include "io/camera_intrinsics.h"
