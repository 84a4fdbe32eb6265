#include "io/format_table.h"
