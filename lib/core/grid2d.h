#pragma once
// A regular 2D grid on the floor plane (the x-y plane of the floor frame).
//
// Conventions, shared by every module and file format:
//  - cell (i, j): column i in [0, width), row j in [0, height); row 0 is the
//    LOWEST row (smallest y), as in ROS map_server's OccupancyGrid;
//  - storage is row-major: index = j * width + i;
//  - cell (i, j) covers [origin.x + i*res, origin.x + (i+1)*res) x
//    [origin.y + j*res, origin.y + (j+1)*res); its centre is at
//    origin + (i + 0.5, j + 0.5) * res. Units: metres.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ts {

// The geometry of a grid without its values.
struct GridGeometry {
  int width = 0;             // cells along x
  int height = 0;            // cells along y
  double resolution = 0.05;  // metres per cell
  Eigen::Vector2d origin =
      Eigen::Vector2d::Zero();  // metres, lower-left corner

  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  bool inside(int i, int j) const {
    return i >= 0 && j >= 0 && i < width && j < height;
  }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
  // Centre of cell (i, j) in metres.
  Eigen::Vector2d cell_center(int i, int j) const {
    return origin + Eigen::Vector2d(i + 0.5, j + 0.5) * resolution;
  }
  // Continuous cell coordinates of a world point: cell (i, j) spans
  // [i, i+1) x [j, j+1); the centre is at (i + 0.5, j + 0.5).
  Eigen::Vector2d world_to_grid(const Eigen::Vector2d& p) const {
    return (p - origin) / resolution;
  }
  // The cell containing world point p (may be outside the grid).
  Eigen::Vector2i world_to_cell(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d g = world_to_grid(p);
    return {static_cast<int>(std::floor(g.x())),
            static_cast<int>(std::floor(g.y()))};
  }
  // Metric extent: upper-right corner in metres.
  Eigen::Vector2d max_corner() const {
    return origin + Eigen::Vector2d(width, height) * resolution;
  }
  // The grid of lattice cells [i0, i1) x [j0, j1) (whole numbers, cell i
  // spanning [i, i+1) * resolution from the world origin), so that grids
  // built this way at one resolution share one lattice. The origin
  // i0 * resolution carries binary noise (-151 * 0.05 =
  // -7.550000000000001); it is rounded to the nanometre, which keeps map
  // files readable and is the same value for every grid of the lattice.
  static GridGeometry from_lattice(double i0, double j0, double i1, double j1,
                                   double resolution) {
    const auto nanometres = [](double v) { return std::round(v * 1e9) / 1e9; };
    GridGeometry g;
    g.width = static_cast<int>(i1 - i0);
    g.height = static_cast<int>(j1 - j0);
    g.resolution = resolution;
    g.origin = Eigen::Vector2d(nanometres(i0 * resolution),
                               nanometres(j0 * resolution));
    return g;
  }
  bool same_as(const GridGeometry& o) const {
    return width == o.width && height == o.height &&
           resolution == o.resolution && origin == o.origin;
  }
};

// A grid with one value of type T per cell.
template <typename T>
class Grid2D {
 public:
  Grid2D() = default;
  explicit Grid2D(const GridGeometry& geometry, const T& fill = T())
      : geometry_(geometry), data_(geometry.size(), fill) {}
  Grid2D(int width, int height, double resolution,
         const Eigen::Vector2d& origin, const T& fill = T())
      : Grid2D(GridGeometry{width, height, resolution, origin}, fill) {}

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  double resolution() const { return geometry_.resolution; }
  const Eigen::Vector2d& origin() const { return geometry_.origin; }
  std::size_t size() const { return data_.size(); }
  bool inside(int i, int j) const { return geometry_.inside(i, j); }

  T& at(int i, int j) { return data_[geometry_.index(i, j)]; }
  const T& at(int i, int j) const { return data_[geometry_.index(i, j)]; }
  T& operator[](std::size_t k) { return data_[k]; }
  const T& operator[](std::size_t k) const { return data_[k]; }

  Eigen::Vector2d cell_center(int i, int j) const {
    return geometry_.cell_center(i, j);
  }
  Eigen::Vector2i world_to_cell(const Eigen::Vector2d& p) const {
    return geometry_.world_to_cell(p);
  }

  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

 private:
  GridGeometry geometry_;
  std::vector<T> data_;
};

}  // namespace ts
