#pragma once
// The one classification of floor-map cell values into free, occupied and
// unknown, shared by field-build (lib/field: which cells are the boundary)
// and the topology stages (lib/topo: free space, lfs, obstacles), so that
// they agree on every map, also on "scale" maps whose cells hold
// occupancies between 0 and 100.
//
// A cell value v is -1 (unknown) or an occupancy in percent 0..100 (what a
// ROS map_server map decodes to). With the map's own thresholds (fractions,
// free_thresh < occupied_thresh, as in its YAML): free for 0 <= v <= 100
// free_thresh, occupied for 100 occupied_thresh <= v <= 100, unknown
// otherwise (-1 and the undecided values in between). In trinary maps the
// values are exactly 0, 100 or -1, and this is the identity.

#include <cstdint>

namespace ts {

enum class SpaceClass : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

inline SpaceClass classify_occupancy(int v, double free_thresh,
                                     double occupied_thresh) {
  if (v >= 0 && v <= 100.0 * free_thresh) return SpaceClass::kFree;
  if (v >= 100.0 * occupied_thresh && v <= 100) return SpaceClass::kOccupied;
  return SpaceClass::kUnknown;
}

}  // namespace ts
