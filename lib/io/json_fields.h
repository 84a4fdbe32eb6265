#pragma once
// Typed, strict access to the keys of a JSON object for the JSON readers
// of lib/io. Internal to lib/io's .cpp files: it exposes nlohmann-json, so
// no public header may include it.
//
// Errors are ts::Error(source, ...) naming the key with its dotted path
// ("noise.a", "workspace.radius"), e.g. "missing required key 'noise.a'".

#include <cmath>
#include <initializer_list>
#include <istream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"

namespace ts {

// Parses a whole stream as one JSON object; `what` says what it should hold.
// JsonT: nlohmann::json, or nlohmann::ordered_json for readers that keep key
// order.
template <typename JsonT = nlohmann::json>
JsonT parse_json_object(std::istream& in, const std::string& source,
                        const std::string& what) {
  JsonT doc;
  try {
    doc = JsonT::parse(in);
  } catch (const typename JsonT::exception& e) {
    throw Error(source, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object())
    throw Error(source, "expected a JSON object with " + what);
  return doc;
}

class JsonFields {
 public:
  // `object` must outlive this view; `prefix` is "" or "outer." for nested
  // objects.
  JsonFields(const nlohmann::json& object, std::string source,
             std::string prefix = "")
      : object_(object),
        source_(std::move(source)),
        prefix_(std::move(prefix)) {}

  bool has(const char* key) const { return object_.contains(key); }
  std::string name(const char* key) const { return prefix_ + key; }

  // The value under a required key.
  const nlohmann::json& at(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end())
      throw Error(source_, "missing required key '" + name(key) + "'");
    return *it;
  }

  // A required finite number within [min, max].
  double number(const char* key, double min = -1e300,
                double max = 1e300) const {
    const nlohmann::json& v = at(key);
    if (!v.is_number())
      throw Error(source_,
                  "key '" + name(key) + "' must be a number, got " + v.dump());
    return checked(v.get<double>(), key, min, max);
  }

  // A required JSON integer (no fraction, no exponent form).
  int integer(const char* key) const {
    const nlohmann::json& v = at(key);
    if (!v.is_number_integer())
      throw Error(source_, name(key) + ": must be an integer, got " + v.dump());
    return v.get<int>();
  }

  // A required non-empty string.
  std::string string(const char* key) const {
    const nlohmann::json& v = at(key);
    if (!v.is_string() || v.get<std::string>().empty())
      throw Error(source_, "key '" + name(key) +
                               "' must be a non-empty string, got " + v.dump());
    return v.get<std::string>();
  }

  // A required array of exactly `count` finite numbers within [min, max].
  std::vector<double> numbers(const char* key, std::size_t count,
                              double min = -1e300, double max = 1e300) const {
    const nlohmann::json& v = at(key);
    if (!v.is_array() || v.size() != count)
      throw Error(source_, "key '" + name(key) + "' must be an array of " +
                               std::to_string(count) + " numbers, got " +
                               v.dump());
    std::vector<double> out;
    for (const nlohmann::json& e : v) {
      if (!e.is_number())
        throw Error(source_, "key '" + name(key) +
                                 "' must hold numbers only, got " + v.dump());
      out.push_back(checked(e.get<double>(), key, min, max));
    }
    return out;
  }

  // A required nested object, viewed with the prefix "<prefix><key>.".
  JsonFields object(const char* key) const {
    const nlohmann::json& v = at(key);
    if (!v.is_object())
      throw Error(source_, "key '" + name(key) +
                               "' must be a JSON object, got " + v.dump());
    return JsonFields(v, source_, name(key) + ".");
  }

  // Throws on the first key that is not in `known` (catches misspelt keys
  // whose default would otherwise be used silently).
  void reject_unknown(std::initializer_list<const char*> known) const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool found = false;
      for (const char* k : known) found = found || it.key() == k;
      if (!found)
        throw Error(source_, "unknown key '" + prefix_ + it.key() + "'");
    }
  }

  const std::string& source() const { return source_; }

 private:
  double checked(double v, const char* key, double min, double max) const {
    if (!std::isfinite(v))
      throw Error(source_, "key '" + name(key) + "' must be finite");
    if (v >= min && v <= max) return v;
    const std::string lo = nlohmann::json(min).dump();
    const std::string hi = nlohmann::json(max).dump();
    const std::string range = max >= 1e300    ? ">= " + lo
                              : min <= -1e300 ? "<= " + hi
                                              : "in [" + lo + ", " + hi + "]";
    throw Error(source_, "key '" + name(key) + "' must be " + range + ", got " +
                             nlohmann::json(v).dump());
  }

  const nlohmann::json& object_;
  std::string source_;
  std::string prefix_;
};

}  // namespace ts
