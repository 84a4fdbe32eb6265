#pragma once
// The shared frame of every command-line tool (apps/<tool>/main.cpp):
//  - CLI11 options, plus -v/--verbose, -q/--quiet, --version, --print-config;
//  - one error boundary: ts::Error and other exceptions -> one line
//    "<tool>: error: <file>: <what is wrong>" on stderr and exit status 1;
//    usage errors (bad options, failed validate()) -> exit status 2;
//    --help and --version -> exit status 0;
//  - provenance(): the tool, version and every option value on one line,
//    for output headers and sidecars.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ts::app {

class Tool {
 public:
  Tool(std::string name, std::string description);

  CLI::App& cli() { return app_; }
  const std::string& name() const { return name_; }

  // "name version key=value key=value ..." from the parsed options.
  std::string provenance() const;

  // Parses argv, then calls validate() (throw ts::Error for a usage error),
  // then, unless --print-config was given (which prints the configuration
  // and exits 0), calls run(). Returns the process exit status.
  int main(int argc, char** argv, const std::function<void()>& validate,
           const std::function<void()>& run);

 private:
  std::string name_;
  CLI::App app_;
  bool print_config_ = false;
  int verbose_ = 0;
  bool quiet_ = false;
};

// The "--robot NAME | --robot-radius R" pair of the planning tools: the
// robot profile (name in data/robots or a .json path) whose base radius is
// the collision radius, or an explicit radius instead (the two exclude each
// other). After parsing, resolve() clears `*robot` when --robot-radius was
// given (the radius then stands), and throws ts::Error("--robot", ...) for
// an empty profile name.
class RobotRadiusOption {
 public:
  RobotRadiusOption(CLI::App& cli, std::string* robot, double* radius,
                    const std::string& robot_help,
                    const std::string& radius_help);
  void resolve() const;

 private:
  std::string* robot_;
  CLI::Option* radius_option_;
};

}  // namespace ts::app
