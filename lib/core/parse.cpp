#include "core/parse.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace ts {

double parse_double(const std::string& text, const std::string& source,
                    const std::string& what) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE ||
      !std::isfinite(v))
    throw Error(source, "expected a number for " + what + ", got '" + t + "'");
  return v;
}

long parse_int(const std::string& text, const std::string& source,
               const std::string& what) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
    throw Error(source,
                "expected an integer for " + what + ", got '" + t + "'");
  return v;
}

std::vector<double> parse_double_list(const std::string& text,
                                      const std::string& source,
                                      const std::string& what,
                                      std::size_t count) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    values.push_back(
        parse_double(text.substr(start, comma - start), source, what));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (count != 0 && values.size() != count)
    throw Error(source, "expected " + std::to_string(count) +
                            " comma-separated values for " + what + ", got " +
                            std::to_string(values.size()));
  return values;
}

std::string format_double(double value) {
  // std::to_chars without a precision gives the shortest exact round trip.
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, res.ptr);
}

void for_each_record(std::istream& in, const std::string& source,
                     std::size_t columns, const std::string& column_names,
                     const std::function<void(const std::vector<std::string>&,
                                              const std::string&)>& record) {
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> fields = split_whitespace(text);
    const std::string where = "line " + std::to_string(number);
    if (fields.size() != columns)
      throw Error(source, where + ": expected " + std::to_string(columns) +
                              " columns (" + column_names + "), got " +
                              std::to_string(fields.size()));
    record(fields, where);
  }
  if (in.bad()) throw Error(source, "read error");
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' ||
                               line[i] == '\r' || line[i] == '\n'))
      ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' &&
           line[j] != '\r' && line[j] != '\n')
      ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string trim(const std::string& text) {
  const char* ws = " \t\r\n";
  const auto b = text.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const auto e = text.find_last_not_of(ws);
  return text.substr(b, e - b + 1);
}

std::string file_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string parent_path(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string resolve_beside(const std::string& base_file,
                           const std::string& relative) {
  if (!relative.empty() && relative[0] == '/') return relative;
  return parent_path(base_file) + "/" + relative;
}

Pose2D parse_pose2d(const std::string& text, const std::string& source) {
  const std::vector<double> v = parse_double_list(text, source, "x,y,yaw", 3);
  return Pose2D{v[0], v[1], v[2]};
}

}  // namespace ts
