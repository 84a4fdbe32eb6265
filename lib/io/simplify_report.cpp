#include "io/simplify_report.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ts {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kVersion = 1;
constexpr int kIndent = 2;  // the stdout summary

double finite(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw Error("", "simplify report: " + what + " is not finite");
  return v;
}

Json point_json(const Eigen::Vector2d& p, const std::string& what) {
  return Json::array({finite(p.x(), what), finite(p.y(), what)});
}

Json counts_json(const SimplifyCounts& c) {
  Json j;
  j["points"] = c.points;
  j["wedges"] = c.wedges;
  j["trisectors"] = c.trisectors;
  j["higher_order"] = c.higher_order;
  j["nodes"] = c.nodes;
  return j;
}

Json numbers_json(const std::vector<std::pair<std::string, double>>& numbers) {
  Json j = Json::object();
  for (const auto& [key, value] : numbers) j[key] = finite(value, key);
  return j;
}

Json entry_json(const SimplifyReportEntry& e) {
  Json j;
  j["round"] = e.round;
  j["rule"] = e.rule;
  j["status"] = e.done ? "done" : "refused";
  j["reason"] = e.reason;
  Json points = Json::array();
  for (const SimplifyReportPoint& p : e.points) {
    Json q;
    q["id"] = p.id;
    q["type"] = p.type;
    q["position"] = point_json(p.position, "a point position");
    q["lfs_m"] = finite(p.lfs, "lfs");
    points.push_back(q);
  }
  j["points"] = points;
  j["numbers"] = numbers_json(e.numbers);
  j["target"] = e.has_target ? point_json(e.target, "a target") : Json();
  j["landed"] = e.has_landed ? point_json(e.landed, "a landing") : Json();
  if (e.iterations > 0) {
    Json r;
    r["box"] = Json::array({e.i0, e.j0, e.i1, e.j1});
    r["cells"] = e.region_cells;
    r["iterations"] = e.iterations;
    j["region"] = r;
  } else {
    j["region"] = Json();
  }
  return j;
}

Json rule_counts(const SimplifyReport& r) {
  Json j = Json::object();
  for (const auto& rule : r.rules) {
    Json c;
    c["done"] = r.done_count(rule.first);
    c["refused"] = r.refused_count(rule.first);
    j[rule.first] = c;
  }
  return j;
}

}  // namespace

int SimplifyReport::done_count(const std::string& rule) const {
  int n = 0;
  for (const SimplifyReportEntry& e : operations) n += e.rule == rule && e.done;
  return n;
}

int SimplifyReport::refused_count(const std::string& rule) const {
  int n = 0;
  for (const SimplifyReportEntry& e : operations)
    n += e.rule == rule && !e.done;
  return n;
}

void write_simplify_report(std::ostream& out, const SimplifyReport& report) {
  Json j;
  j["format"] = kSimplifyReportFormatTag;
  j["version"] = kVersion;
  j["input"] = report.input;
  j["map"] = report.map;
  j["gain"] = report.gain.empty() ? Json() : Json(report.gain);
  j["output"] = report.output;
  j["provenance"] = report.provenance;
  Json rules = Json::object();
  for (const auto& [rule, state] : report.rules) rules[rule] = state;
  j["rules"] = rules;
  j["parameters"] = numbers_json(report.parameters);
  j["before"] = counts_json(report.before);
  j["after"] = counts_json(report.after);
  j["rounds"] = report.rounds;
  j["operation_counts"] = rule_counts(report);
  // One top-level key per line and one operation per line, so that grep
  // and diff work on reports.
  out << "{\n";
  for (auto it = j.begin(); it != j.end(); ++it)
    out << Json(it.key()).dump() << ": " << it.value().dump() << ",\n";
  out << "\"operations\": [";
  for (std::size_t k = 0; k < report.operations.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << entry_json(report.operations[k]).dump();
  out << (report.operations.empty() ? "]\n}\n" : "\n]\n}\n");
}

void write_simplify_report(const std::string& path,
                           const SimplifyReport& report) {
  write_atomic(path,
               [&](std::ostream& out) { write_simplify_report(out, report); });
}

std::string simplify_summary(const SimplifyReport& report,
                             const std::string& report_path) {
  Json j;
  j["path"] = report.output;
  j["format"] = "tensor_field";
  j["content"] = "simplified key frame";
  j["before"] = counts_json(report.before);
  j["after"] = counts_json(report.after);
  j["rounds"] = report.rounds;
  j["operations"] = rule_counts(report);
  j["rules"] = Json::object();
  for (const auto& [rule, state] : report.rules) j["rules"][rule] = state;
  j["report"] = report_path.empty() ? Json() : Json(report_path);
  return j.dump(kIndent);
}

}  // namespace ts
