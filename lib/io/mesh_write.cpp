#include "io/mesh.h"
