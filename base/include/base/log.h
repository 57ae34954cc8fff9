// log.h: leveled logging to stderr (journald picks it up under systemd). No other sink.
#pragma once
#include <cstdarg>
#include <string>
#include <string_view>

namespace pl {
enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3 };
void set_log_level(LogLevel level);
// The config file's [log] level: applied unless the command line chose a level (-v / -q), which
// wins. `name` is debug, info, warn or error (the config loader checked it); false otherwise.
bool set_config_log_level(const std::string& name);
void set_log_level_from_command_line(LogLevel level);
LogLevel log_level();
void log_msg(LogLevel level, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
// Text from a library (a parser's description, say) made fit for a one-line message: a newline
// becomes the two characters \n and other control characters become '?'.
std::string one_line(std::string_view text);
} // namespace pl

#define PL_DEBUG(...) ::pl::log_msg(::pl::LogLevel::debug, __VA_ARGS__)
#define PL_INFO(...) ::pl::log_msg(::pl::LogLevel::info, __VA_ARGS__)
#define PL_WARN(...) ::pl::log_msg(::pl::LogLevel::warn, __VA_ARGS__)
#define PL_ERROR(...) ::pl::log_msg(::pl::LogLevel::error, __VA_ARGS__)
