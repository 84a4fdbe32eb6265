#pragma once
// Logging to stderr. stdout is reserved for data and JSON summaries.
// Verbosity: -q (errors only), default (warnings and info), -v (debug).

#include <sstream>
#include <string>

namespace ts {

enum class LogLevel { kError = 0, kWarning = 1, kInfo = 2, kDebug = 3 };

void set_log_level(LogLevel level);
LogLevel log_level();
// The prefix printed before every line, normally the tool name.
void set_log_prefix(const std::string& prefix);

// Writes "<prefix>: <level>: <message>" (or "<prefix>: <message>" for info).
void log_message(LogLevel level, const std::string& message);

inline void log_error(const std::string& m) {
  log_message(LogLevel::kError, m);
}
inline void log_warning(const std::string& m) {
  log_message(LogLevel::kWarning, m);
}
inline void log_info(const std::string& m) { log_message(LogLevel::kInfo, m); }
inline void log_debug(const std::string& m) {
  log_message(LogLevel::kDebug, m);
}

// Progress of a long loop on stderr: a self-overwriting line when stderr is a
// terminal, otherwise a plain line every `plain_every` steps (and at the end).
// Silent under -q.
class Progress {
 public:
  Progress(std::string label, std::size_t total, std::size_t plain_every = 0);
  ~Progress();
  void step(const std::string& detail = "");  // one unit done
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t plain_every_;
  bool tty_;
  bool finished_ = false;
};

}  // namespace ts
