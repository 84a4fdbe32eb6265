#pragma once
// A 2D vector field on the floor grid: the potential field (PF) and the
// gradient field (GF) of the paper's Fig. 2 and Fig. 13, which field-build
// --kind potential|gradient writes as a .vfield (docs/formats.md) to be
// compared with the tensor field. Unlike a tensor (line) field it has an
// arrow: (vx, vy) at the cell centres of `grid`, row-major with the lowest
// row first, in the units of the field (PF: a normalised blend of unit
// normals, dimensionless; GF: -grad phi in 1/m).

#include <string>
#include <vector>

#include "core/grid2d.h"

namespace ts {

struct VectorField {
  GridGeometry grid;
  double time = 0.0;       // seconds, as a key frame's
  std::vector<float> vx;   // row-major, grid.size() values
  std::vector<float> vy;   // row-major, grid.size() values
  std::string provenance;  // tool and parameters that made it

  // Throws ts::Error(source, ...) unless the grid is non-empty with a
  // positive resolution, both channels hold grid.size() values and the
  // time is finite.
  void validate(const std::string& source) const;
};

}  // namespace ts
