#include "core/tensor_field.h"

#include <cmath>

#include "core/error.h"

namespace ts {

TensorField TensorField::zeros(const GridGeometry& geometry,
                               std::size_t count) {
  TensorField f;
  f.grid = geometry;
  f.frames.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    f.frames[k].t11.assign(geometry.size(), 0.0f);
    f.frames[k].t12.assign(geometry.size(), 0.0f);
    f.times.push_back(static_cast<double>(k));
  }
  return f;
}

void TensorField::validate(const std::string& source) const {
  if (grid.width <= 0 || grid.height <= 0)
    throw Error(source, "tensor field grid is empty");
  if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution))
    throw Error(source, "tensor field resolution must be positive");
  if (frames.empty()) throw Error(source, "tensor field has no frames");
  if (times.size() != frames.size())
    throw Error(source, "tensor field has " + std::to_string(frames.size()) +
                            " frames but " + std::to_string(times.size()) +
                            " frame times");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].t11.size() != grid.size() ||
        frames[k].t12.size() != grid.size())
      throw Error(source, "tensor field frame " + std::to_string(k) +
                              " does not match the grid size");
    if (!std::isfinite(times[k]))
      throw Error(source, "tensor field frame time is not finite");
    if (k > 0 && times[k] < times[k - 1])
      throw Error(source, "tensor field frame times decrease");
  }
}

}  // namespace ts
