#include "io/tfield.h"
