#include "io/timeline_csv.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/open_input.h"

namespace ts {

namespace {

constexpr const char* kOldHeader =
    "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,"
    "trisectors,field_ms,path_ms,trajectory_ms,other_ms";
constexpr const char* kMotionHeader =
    "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,"
    "trisectors,field_ms,path_ms,trajectory_ms,other_ms,coverage_normal,"
    "field_sub,field_m,routed_sub,routed_m,skeleton_sub,skeleton_m,"
    "geodesic_sub,geodesic_m,frontier_sub,frontier_m,wait_sub,turn_s,wait_s";
constexpr std::size_t kOldColumns = 12;
constexpr std::size_t kMotionColumns = 26;

// The current header: the motion layout and the parts' columns.
const std::string& header() {
  static const std::string h = [] {
    std::string s = kMotionHeader;
    for (const StepPartColumn& c : step_part_columns())
      s += std::string(",") + c.name;
    return s;
  }();
  return h;
}
std::size_t columns() { return kMotionColumns + step_part_columns().size(); }
constexpr MotionMode kModes[] = {MotionMode::kField, MotionMode::kRouted,
                                 MotionMode::kSkeleton, MotionMode::kGeodesic,
                                 MotionMode::kFrontier};
constexpr const char* kProvenance = "# provenance: ";

// The checks shared by the writer and the reader; `where` names the row.
void check_row(const TimelineRow& r, int expected_step, double previous_time,
               const std::string& source, const std::string& where) {
  auto fail = [&](const std::string& what) {
    throw Error(source, where + ": " + what);
  };
  if (r.step != expected_step)
    fail("step must be " + std::to_string(expected_step) + ", got " +
         std::to_string(r.step));
  for (double v : {r.time_s, r.coverage, r.entropy_bits, r.travel_m, r.field_ms,
                   r.path_ms, r.trajectory_ms, r.other_ms})
    if (!std::isfinite(v)) fail("values must be finite");
  if (r.time_s < previous_time)
    fail("time_s " + format_double(r.time_s) +
         " is before the previous row's " + format_double(previous_time));
  if (r.coverage < 0.0 || r.coverage > 1.0)
    fail("coverage must lie in [0, 1], got " + format_double(r.coverage));
  if (r.entropy_bits < 0.0 || r.travel_m < 0.0)
    fail("entropy_bits and travel_m must be >= 0");
  if (r.degenerate_points < 0 || r.wedges < 0 || r.trisectors < 0)
    fail("counts must be >= 0");
  if (r.field_ms < 0.0 || r.path_ms < 0.0 || r.trajectory_ms < 0.0 ||
      r.other_ms < 0.0)
    fail("compute times must be >= 0");
  for (const StepPartColumn& c : step_part_columns()) {
    const double v = r.parts.*c.member;
    if (!std::isfinite(v) || v < 0.0)
      fail(std::string(c.name) + " must be a finite time >= 0");
  }
  if (!std::isfinite(r.coverage_normal) ||
      (r.coverage_normal != -1.0 &&
       (r.coverage_normal < 0.0 || r.coverage_normal > 1.0)))
    fail("coverage_normal must lie in [0, 1] (or be -1)");
  const MotionTally& m = r.motion;
  for (MotionMode mode : kModes)
    if (m[mode].sub_steps < 0 || !(m[mode].metres >= 0.0) ||
        !std::isfinite(m[mode].metres))
      fail("motion sub-steps and metres must be >= 0");
  if (m.wait.sub_steps < 0 || !(m.turn_s >= 0.0) || !(m.wait_s >= 0.0) ||
      !std::isfinite(m.turn_s) || !std::isfinite(m.wait_s))
    fail("wait_sub, turn_s and wait_s must be >= 0");
}

void write_to(std::ostream& out, const std::vector<TimelineRow>& rows,
              const std::string& provenance, const std::string& source) {
  if (provenance.find('\n') != std::string::npos)
    throw Error(source, "provenance must be one line");
  if (!provenance.empty()) out << kProvenance << provenance << '\n';
  out << header() << '\n';
  double previous = -1e300;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TimelineRow& r = rows[i];
    check_row(r, static_cast<int>(i), previous, source,
              "row " + std::to_string(i));
    previous = r.time_s;
    out << r.step << ',' << format_double(r.time_s) << ','
        << format_double(r.coverage) << ',' << format_double(r.entropy_bits)
        << ',' << format_double(r.travel_m) << ',' << r.degenerate_points << ','
        << r.wedges << ',' << r.trisectors << ',' << format_double(r.field_ms)
        << ',' << format_double(r.path_ms) << ','
        << format_double(r.trajectory_ms) << ',' << format_double(r.other_ms)
        << ',' << format_double(r.coverage_normal);
    for (MotionMode mode : kModes)
      out << ',' << r.motion[mode].sub_steps << ','
          << format_double(r.motion[mode].metres);
    out << ',' << r.motion.wait.sub_steps << ','
        << format_double(r.motion.turn_s) << ','
        << format_double(r.motion.wait_s);
    for (const StepPartColumn& c : step_part_columns())
      out << ',' << format_double(r.parts.*c.member);
    out << '\n';
  }
  if (!out) throw Error(source, "write failed");
}

// Splits a row on commas (no quoting: every field is a number).
std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

int parse_count(const std::string& text, const std::string& source,
                const std::string& what) {
  const long v = parse_int(text, source, what);
  if (v < 0 || v > 1000000000L)
    throw Error(source, what + " must be in [0, 1e9], got " + text);
  return static_cast<int>(v);
}

}  // namespace

const std::vector<StepPartColumn>& step_part_columns() {
  static const std::vector<StepPartColumn> c = {
      {"floor_ms", &StepParts::floor_ms},
      {"key_ms", &StepParts::key_ms},
      {"topology_ms", &StepParts::topology_ms},
      {"contact_ms", &StepParts::contact_ms},
      {"gain_ms", &StepParts::gain_ms},
      {"routing_ms", &StepParts::routing_ms},
      {"frontier_ms", &StepParts::frontier_ms},
      {"views_ms", &StepParts::views_ms},
      {"motion_ms", &StepParts::motion_ms},
      {"volumes_ms", &StepParts::volumes_ms},
      {"render_ms", &StepParts::render_ms},
      {"octomap_ms", &StepParts::octomap_ms},
      {"tsdf_ms", &StepParts::tsdf_ms},
      {"coverage_ms", &StepParts::coverage_ms},
      {"output_ms", &StepParts::output_ms}};
  return c;
}

const char* timeline_header() { return header().c_str(); }

void write_timeline(std::ostream& out, const std::vector<TimelineRow>& rows,
                    const std::string& provenance) {
  write_to(out, rows, provenance, "");
}

void write_timeline(const std::string& path,
                    const std::vector<TimelineRow>& rows,
                    const std::string& provenance) {
  write_atomic(
      path, [&](std::ostream& out) { write_to(out, rows, provenance, path); });
}

Timeline read_timeline(std::istream& in, const std::string& source) {
  Timeline timeline;
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  std::size_t layout = columns();
  double previous = -1e300;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = "line " + std::to_string(number);
    if (!have_header) {
      if (!line.empty() && line[0] == '#') {
        if (line.rfind(kProvenance, 0) == 0)
          timeline.provenance = line.substr(std::string(kProvenance).size());
        continue;
      }
      if (line == kOldHeader) {
        layout = kOldColumns;
      } else if (line == kMotionHeader) {
        layout = kMotionColumns;
      } else if (line != header()) {
        throw Error(source, where + ": expected the header '" + header() +
                                "', got '" + line.substr(0, 80) + "'");
      }
      have_header = true;
      continue;
    }
    if (trim(line).empty()) throw Error(source, where + ": blank line");
    const std::vector<std::string> f = split_commas(line);
    if (f.size() != layout)
      throw Error(source, where + ": expected " + std::to_string(layout) +
                              " comma-separated fields, got " +
                              std::to_string(f.size()));
    TimelineRow r;
    r.step = parse_count(f[0], source, where + ": step");
    r.time_s = parse_double(f[1], source, where + ": time_s");
    r.coverage = parse_double(f[2], source, where + ": coverage");
    r.entropy_bits = parse_double(f[3], source, where + ": entropy_bits");
    r.travel_m = parse_double(f[4], source, where + ": travel_m");
    r.degenerate_points =
        parse_count(f[5], source, where + ": degenerate_points");
    r.wedges = parse_count(f[6], source, where + ": wedges");
    r.trisectors = parse_count(f[7], source, where + ": trisectors");
    r.field_ms = parse_double(f[8], source, where + ": field_ms");
    r.path_ms = parse_double(f[9], source, where + ": path_ms");
    r.trajectory_ms = parse_double(f[10], source, where + ": trajectory_ms");
    r.other_ms = parse_double(f[11], source, where + ": other_ms");
    if (layout >= kMotionColumns) {
      r.coverage_normal =
          parse_double(f[12], source, where + ": coverage_normal");
      std::size_t c = 13;
      for (MotionMode mode : kModes) {
        const std::string name = to_string(mode);
        r.motion[mode].sub_steps =
            parse_count(f[c++], source, where + ": " + name + "_sub");
        r.motion[mode].metres =
            parse_double(f[c++], source, where + ": " + name + "_m");
      }
      r.motion.wait.sub_steps =
          parse_count(f[c++], source, where + ": wait_sub");
      r.motion.turn_s = parse_double(f[c++], source, where + ": turn_s");
      r.motion.wait_s = parse_double(f[c++], source, where + ": wait_s");
    }
    r.parts_timed = layout == columns();
    if (r.parts_timed) {
      std::size_t c = kMotionColumns;
      for (const StepPartColumn& p : step_part_columns())
        r.parts.*p.member = parse_double(f[c++], source, where + ": " + p.name);
    }
    check_row(r, static_cast<int>(timeline.rows.size()), previous, source,
              where);
    previous = r.time_s;
    timeline.rows.push_back(r);
  }
  if (!have_header) throw Error(source, "no header line '" + header() + "'");
  return timeline;
}

Timeline read_timeline(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_timeline(in, path);
}

}  // namespace ts
