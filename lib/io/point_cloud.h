#pragma once
// Point clouds: PCD (ascii / binary, fields x y z as float or double) and
// PLY (ascii / binary_little_endian, vertex x y z). Points in metres.

#include <Eigen/Core>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace ts {

using PointList = std::vector<Eigen::Vector3f>;

PointList read_pcd(std::istream& in, const std::string& source);
PointList read_ply(std::istream& in, const std::string& source);
// Chooses PCD or PLY by extension.
PointList read_point_cloud(const std::string& path);

void write_pcd(std::ostream& out, const PointList& points);  // binary PCD
void write_ply(std::ostream& out, const PointList& points);  // binary PLY
void write_point_cloud(const std::string& path, const PointList& points);

}  // namespace ts
