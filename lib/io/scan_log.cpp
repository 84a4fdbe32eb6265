#include "io/scan_log.h"
