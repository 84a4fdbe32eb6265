#include "core/vector_field.h"

#include <cmath>

#include "core/error.h"

namespace ts {

void VectorField::validate(const std::string& source) const {
  if (grid.width <= 0 || grid.height <= 0)
    throw Error(source, "vector field grid is empty");
  if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution))
    throw Error(source, "vector field resolution must be positive");
  if (vx.size() != grid.size() || vy.size() != grid.size())
    throw Error(source, "vector field channels do not match the grid size");
  if (!std::isfinite(time))
    throw Error(source, "vector field time is not finite");
}

}  // namespace ts
