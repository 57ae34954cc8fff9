// log.cpp: leveled logging to stderr with a level prefix that journald understands (<N>).
#include "app/log.h"
#include <cstdio>
#include <cstdlib>

namespace pl {
namespace {
LogLevel g_level = LogLevel::info;
}
void set_log_level(LogLevel level) { g_level = level; }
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
