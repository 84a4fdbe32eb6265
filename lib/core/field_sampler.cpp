#include "core/field_sampler.h"

namespace ts {

FieldSampler::FieldSampler(const TensorField& field, const std::string& source)
    : field_(&field) {
  field.validate(source);
  const GridGeometry& g = field.grid;
  ox_ = g.origin.x();
  oy_ = g.origin.y();
  inv_res_ = 1.0 / g.resolution;
  max_x_ = g.width - 1;
  max_y_ = g.height - 1;
  last_i_ = g.width >= 2 ? g.width - 2 : 0;
  last_j_ = g.height >= 2 ? g.height - 2 : 0;
  width_ = static_cast<std::size_t>(g.width);
  step_x_ = g.width >= 2 ? 1 : 0;
  step_y_ = g.height >= 2 ? width_ : 0;
}

}  // namespace ts
