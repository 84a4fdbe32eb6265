#pragma once
// Small, strict parsers for text fields shared by the readers and the tools.
// Each throws ts::Error(source, ...) naming what was expected.

#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "core/pose.h"

namespace ts {

// A whole string as a finite double / int ("1.5x" and "" are errors).
double parse_double(const std::string& text, const std::string& source,
                    const std::string& what);
long parse_int(const std::string& text, const std::string& source,
               const std::string& what);

// "a,b,c" -> {a, b, c}; `count` values exactly (0: any number >= 1).
std::vector<double> parse_double_list(const std::string& text,
                                      const std::string& source,
                                      const std::string& what,
                                      std::size_t count = 0);

// "x,y,yaw" (metres, metres, radians; floor frame) -> Pose2D, the form of
// every --pose / --start option. Throws ts::Error(source, ...) as
// parse_double_list does.
Pose2D parse_pose2d(const std::string& text, const std::string& source);

// The shortest decimal text that parses back (strtod) to exactly `value`
// ("0.05", "1e-300", "-0"); "nan"/"inf" for non-finite values. Writers use it
// so that doubles in text headers round-trip bit for bit.
std::string format_double(double value);

// Reads a whitespace-separated text table: '#' comment lines and blank lines
// are skipped; every other line must have exactly `columns` fields, else
// ts::Error(source, "line N: expected <columns> columns (<column_names>),
// got M"). `record(fields, where)` is called per line, `where` = "line N".
void for_each_record(
    std::istream& in, const std::string& source, std::size_t columns,
    const std::string& column_names,
    const std::function<void(const std::vector<std::string>& fields,
                             const std::string& where)>& record);

// Splits on runs of spaces and tabs.
std::vector<std::string> split_whitespace(const std::string& line);

// Removes leading and trailing spaces, tabs, CR and LF.
std::string trim(const std::string& text);

// Lower-cased extension including the dot (".yaml"), or "" if none.
std::string file_extension(const std::string& path);

// Folder part of a path ("." when there is none).
std::string parent_path(const std::string& path);

// `relative` resolved against the folder of `base_file` (absolute stays).
std::string resolve_beside(const std::string& base_file,
                           const std::string& relative);

}  // namespace ts
