#include "io/traj_opt_report.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ts {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kVersion = 1;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

double finite(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw Error("", "traj-opt report: " + what + " is not finite");
  return v;
}

Json sample_json(const TrajOptReportSample& s) {
  Json j;
  j["time"] = finite(s.time, "a sample time");
  j["base"] = Json::array({finite(s.base.x, "a base pose"),
                           finite(s.base.y, "a base pose"),
                           finite(s.base.yaw * kDeg, "a base pose")});
  j["candidates"] = s.candidates;
  j["excluded"] = s.excluded;
  j["chosen"] = s.chosen;
  j["position"] = Json::array({finite(s.position.x(), "a position"),
                               finite(s.position.y(), "a position"),
                               finite(s.position.z(), "a position")});
  j["yaw_deg"] = finite(s.yaw * kDeg, "a yaw");
  j["pitch_deg"] = finite(s.pitch * kDeg, "a pitch");
  j["quality"] = finite(s.quality, "a quality");
  j["best_quality"] = finite(s.best_quality, "a quality");
  j["look_at"] = s.look_at;
  return j;
}

}  // namespace

void write_traj_opt_report(std::ostream& out, const TrajOptReport& r) {
  Json top;
  top["format"] = kTrajOptReportFormatTag;
  top["version"] = kVersion;
  top["path"] = r.path;
  top["map"] = r.map;
  top["events"] = r.events.empty() ? Json() : Json(r.events);
  top["output"] = r.output;
  top["provenance"] = r.provenance;
  top["robot"] = r.robot;
  top["camera"] = r.camera;
  top["mode"] = r.mode;
  top["reason"] = r.reason;
  Json params = Json::object();
  for (const auto& [key, value] : r.parameters)
    params[key] = finite(value, key);
  top["parameters"] = params;
  top["sample_dt_s"] = finite(r.sample_dt, "sample_dt");
  Json energy;
  energy["quality_sum"] = finite(r.quality_sum, "quality_sum");
  energy["linear_m2"] = finite(r.linear, "linear");
  energy["angular_rad2"] = finite(r.angular, "angular");
  energy["energy"] = finite(r.energy, "energy");
  top["energy"] = energy;
  Json limits;
  limits["relaxed"] = r.relaxed;
  limits["relaxation"] = finite(r.relaxation, "relaxation");
  limits["max_speed_mps"] = finite(r.max_speed, "max_speed");
  limits["max_angular_speed_dps"] =
      finite(r.max_angular_speed * kDeg, "max_angular_speed");
  top["limits"] = limits;
  top["look_at_events"] = r.look_at_events;
  Json trajectory;
  trajectory["rate_hz"] = finite(r.rate, "rate");
  trajectory["frames"] = r.frames;
  trajectory["max_speed_mps"] =
      finite(r.measured_max_speed, "measured_max_speed");
  trajectory["max_angular_speed_dps"] =
      finite(r.measured_max_angular_speed * kDeg, "measured_max_angular_speed");
  trajectory["speed_violations"] = r.speed_violations;
  trajectory["reduced_position_segments"] = r.reduced_position_segments;
  trajectory["reduced_orientation_segments"] = r.reduced_orientation_segments;
  trajectory["projected_frames"] = r.projected_frames;
  trajectory["max_projection_m"] = finite(r.max_projection, "max_projection");
  top["trajectory"] = trajectory;

  // One top-level key per line, one sample per line.
  out << "{\n";
  for (auto it = top.begin(); it != top.end(); ++it)
    out << Json(it.key()).dump() << ": " << it.value().dump() << ",\n";
  out << "\"samples\": [";
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    out << (i ? ",\n  " : "\n  ") << sample_json(r.samples[i]).dump();
  out << (r.samples.empty() ? "]\n" : "\n]\n") << "}\n";
  if (!out) throw Error("", "traj-opt report: write failed");
}

void write_traj_opt_report(const std::string& path, const TrajOptReport& r) {
  write_atomic(path, [&](std::ostream& out) {
    try {
      write_traj_opt_report(out, r);
    } catch (const Error& e) {
      throw Error(path, e.what());
    }
  });
}

}  // namespace ts
