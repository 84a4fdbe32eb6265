#include "common/tool.h"

#include <tbb/global_control.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/version.h"

namespace ts::app {

namespace {

// The thread count OMP_NUM_THREADS asks for (its first entry: "4,2" sets
// nested levels), or 0 when it is unset or not a positive number.
int omp_num_threads() {
  const char* env = std::getenv("OMP_NUM_THREADS");
  if (!env) return 0;
  char* end = nullptr;
  const long n = std::strtol(env, &end, 10);
  if (end == env || n <= 0 || n > 4096) return 0;
  return static_cast<int>(n);
}

// app.config_to_str, with every flag's value put right: CLI11 prints a
// negated flag ("!--no-repair") as false whether it was given or not, so
// the provenance and --print-config could not say that --no-repair was
// used. Here a flag's line reads true exactly when the flag was given, so
// the line maps back onto the command line (key=true -> --key).
std::string flags_fixed_config(const CLI::App& app, bool comments) {
  std::istringstream lines(app.config_to_str(true, comments));
  std::string out, line;
  while (std::getline(lines, line)) {
    const auto eq = line.find('=');
    if (!line.empty() && line[0] != '#' && eq != std::string::npos) {
      std::string key = line.substr(0, eq);
      while (!key.empty() && key.back() == ' ') key.pop_back();
      const CLI::Option* opt = app.get_option_no_throw("--" + key);
      if (opt && opt->get_expected_max() == 0)  // a flag: takes no value
        line = key + "=" + (opt->count() > 0 ? "true" : "false");
    }
    out += line + '\n';
  }
  return out;
}

}  // namespace

Tool::Tool(std::string name, std::string description)
    : name_(std::move(name)), app_(std::move(description), name_) {
  app_.set_version_flag("--version", name_ + " (tensorscan) " + version());
  app_.add_flag("-v,--verbose", verbose_, "More log output on stderr");
  app_.add_flag("-q,--quiet", quiet_, "Only errors on stderr");
  app_.add_flag("--print-config", print_config_,
                "Print the parameters this run would use (TOML) and exit");
  app_.get_formatter()->column_width(36);
}

std::string Tool::provenance() const {
  std::istringstream lines(flags_fixed_config(app_, false));
  std::string out = name_ + " " + version();
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#' || line[0] == '[') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    if (key == "print-config" || key == "verbose" || key == "quiet") continue;
    std::string value = line.substr(eq + 1);
    while (!value.empty() && value.front() == ' ') value.erase(0, 1);
    out += " " + key + "=" + value;
  }
  return out;
}

int Tool::main(int argc, char** argv, const std::function<void()>& validate,
               const std::function<void()>& run) {
  set_log_prefix(name_);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error (the hint stays on it).
    std::cerr << name_ << ": error: " << e.what()
              << " (run with --help for more information)\n";
    return 2;
  }
  set_log_level(quiet_ ? LogLevel::kError
                       : (verbose_ > 0 ? LogLevel::kDebug : LogLevel::kInfo));
  try {
    validate();
  } catch (const Error& e) {
    std::cerr << name_ << ": error: " << e.message() << '\n';
    return 2;
  }
  if (print_config_) {
    std::cout << "# " << name_ << " (tensorscan) " << version() << '\n'
              << flags_fixed_config(app_, true);
    return 0;
  }
  // A write beyond the file size limit (ulimit -f, RLIMIT_FSIZE) would
  // kill the tool by SIGXFSZ and leave its temporary files; ignored, the
  // write fails with EFBIG like one on a full disk, the writer throws and
  // the temporary output is removed (one error line, exit 1).
  std::signal(SIGXFSZ, SIG_IGN);
  // OMP_NUM_THREADS limits OpenMP by itself; TBB reads no environment
  // variable, so the same limit is set here for its threads (Embree's BVH
  // builds, Open3D, OpenCV). The outputs do not depend on either count
  // (tests/tools/threads_test.sh); the limit is for shared machines.
  std::unique_ptr<tbb::global_control> tbb_limit;
  if (const int n = omp_num_threads(); n > 0)
    tbb_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism,
        static_cast<std::size_t>(n));
  try {
    run();
  } catch (const Error& e) {
    // A file inside a temporary output folder is named by where it was
    // to go (the temporary folder is gone by now).
    std::cerr << name_ << ": error: "
              << Error(final_path(e.file()), e.what()).message() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n') c = ' ';
    std::cerr << name_ << ": error: " << what << '\n';
    return 1;
  }
  return 0;
}

RobotRadiusOption::RobotRadiusOption(CLI::App& cli, std::string* robot,
                                     double* radius,
                                     const std::string& robot_help,
                                     const std::string& radius_help)
    : robot_(robot) {
  CLI::Option* r = cli.add_option("--robot", *robot, robot_help);
  radius_option_ = cli.add_option("--robot-radius", *radius, radius_help);
  radius_option_->excludes(r);
}

void RobotRadiusOption::resolve() const {
  if (radius_option_->count() > 0)
    robot_->clear();
  else if (robot_->empty())
    throw Error("--robot", "must not be empty");
}

}  // namespace ts::app
