#pragma once
// events.json: the events of path-advect (core/plan_types.h PathEvents),
// one JSON object with "format": "tensorscan-path-events"
// (docs/formats.md). traj-opt and explore read it.

#include <istream>
#include <ostream>
#include <string>

#include "core/plan_types.h"

namespace ts {

void write_path_events_json(std::ostream& out, const PathEvents& events);
void write_path_events_json(const std::string& path,
                            const PathEvents& events);  // atomic

// Throws ts::Error(source, ...) naming the key on a missing or invalid field.
PathEvents read_path_events_json(std::istream& in, const std::string& source);
PathEvents read_path_events_json(const std::string& path);

}  // namespace ts
