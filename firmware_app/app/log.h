// log.h: leveled logging to stderr (journald picks it up under systemd). No other sink.
#pragma once
#include <cstdarg>

namespace pl {
enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3 };
void set_log_level(LogLevel level);
LogLevel log_level();
void log_msg(LogLevel level, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
} // namespace pl

#define PL_DEBUG(...) ::pl::log_msg(::pl::LogLevel::debug, __VA_ARGS__)
#define PL_INFO(...) ::pl::log_msg(::pl::LogLevel::info, __VA_ARGS__)
#define PL_WARN(...) ::pl::log_msg(::pl::LogLevel::warn, __VA_ARGS__)
#define PL_ERROR(...) ::pl::log_msg(::pl::LogLevel::error, __VA_ARGS__)
