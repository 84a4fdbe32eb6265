#include "io/depth_image.h"
