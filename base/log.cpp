// log.cpp: leveled logging to stderr with a level prefix that journald understands (<N>).
#include "base/log.h"
#include <cstdio>
#include <cstdlib>

namespace pl {
namespace {
LogLevel g_level = LogLevel::info;
}
bool g_level_from_command_line = false;
void set_log_level(LogLevel level) { g_level = level; }
void set_log_level_from_command_line(LogLevel level) {
    g_level = level;
    g_level_from_command_line = true;
}
bool set_config_log_level(const std::string& name) {
    static const char* const names[] = {"debug", "info", "warn", "error"};
    for (int k = 0; k < 4; ++k)
        if (name == names[k]) {
            if (!g_level_from_command_line) g_level = static_cast<LogLevel>(k);
            return true;
        }
    return false;
}
LogLevel log_level() { return g_level; }

void log_msg(LogLevel level, const char* fmt, ...) {
    if (level < g_level) return;
    static const char* names[] = {"debug", "info", "warning", "error"};
    // sd-daemon priority prefixes: 7 debug, 6 info, 4 warning, 3 error. Only under journald.
    static const int prio[] = {7, 6, 4, 3};
    static const bool journal = std::getenv("JOURNAL_STREAM") != nullptr;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (journal)
        fprintf(stderr, "<%d>%s\n", prio[static_cast<int>(level)], buf);
    else
        fprintf(stderr, "panolight: %s: %s\n", names[static_cast<int>(level)], buf);
}
std::string one_line(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        if (c == '\n') out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += '?';
        else out += c;
    }
    return out;
}

} // namespace pl
