// trace.cpp: writes TraceRecords as JSON lines, flushed per frame so a crash keeps the record.
#include "app/trace.h"
#include <cerrno>
#include <cmath>
#include <cstring>
#include "base/log.h"

namespace pl {

namespace {
// JSON has no NaN/inf: write null so a reader never chokes.
void put_number(std::string* s, const char* key, double v, int digits) {
    char buf[64];
    if (std::isfinite(v))
        snprintf(buf, sizeof buf, "\"%s\":%.*f", key, digits, v);
    else
        snprintf(buf, sizeof buf, "\"%s\":null", key);
    s->append(buf);
}
} // namespace

std::string trace_line(const TraceRecord& r) {
    std::string s = "{";
    char buf[96];
    snprintf(buf, sizeof buf, "\"frame\":%lld,", static_cast<long long>(r.frame));
    s += buf;
    put_number(&s, "t", r.t, 6);
    s += ",\"mode\":\"";
    s += r.mode;
    s += "\",";
    put_number(&s, "sun_azimuth_deg", r.sun_azimuth_deg, 6);
    s += ",";
    put_number(&s, "sun_elevation_deg", r.sun_elevation_deg, 6);
    snprintf(buf, sizeof buf, ",\"detents\":%lld,\"events\":%d,", static_cast<long long>(r.detents), r.events);
    s += buf;
    put_number(&s, "recompute_us", r.recompute_us, 2);
    s += ",";
    put_number(&s, "render_ms", r.render_ms, 3);
    s += ",";
    if (r.latency_ms < 0)
        s += "\"latency_ms\":null";
    else
        put_number(&s, "latency_ms", r.latency_ms, 3);
    s += ",";
    put_number(&s, "view_yaw_deg", r.view_yaw_deg, 6);
    s += ",";
    put_number(&s, "view_pitch_deg", r.view_pitch_deg, 6);
    s += ",";
    put_number(&s, "view_fov_deg", r.view_fov_deg, 6);
    s += ",";
    put_number(&s, "lit_screen_fraction", r.lit_screen_fraction, 6);
    s += r.input_connected ? ",\"input_connected\":true" : ",\"input_connected\":false";
    snprintf(buf, sizeof buf, ",\"rss_kb\":%lld,\"gl_live_objects\":%lld,\"lightmap_errors\":%lld",
             static_cast<long long>(r.rss_kb), static_cast<long long>(r.gl_live_objects),
             static_cast<long long>(r.lightmap_errors));
    s += buf;
    if (r.present_t < 0) {
        s += ",\"present_t\":null";
    } else {
        s += ",";
        put_number(&s, "present_t", r.present_t, 6);
    }
    s += "}";
    return s;
}

bool trace_open(TraceWriter* w, const std::string& path, std::string* error) {
    w->path = path;
    w->failed = false;
    w->file = fopen(path.c_str(), "w");
    if (!w->file) {
        *error = path + ": cannot open trace file: " + strerror(errno);
        return false;
    }
    return true;
}

void trace_write(TraceWriter* w, const TraceRecord& r) {
    if (!w->file || w->failed) return;
    std::string line = trace_line(r);
    line += '\n';
    if (fwrite(line.data(), 1, line.size(), w->file) != line.size() || fflush(w->file) != 0) {
        PL_ERROR("%s: trace write failed (%s); tracing stops, the player goes on", w->path.c_str(),
                 strerror(errno));
        w->failed = true;
    }
}

void trace_close(TraceWriter* w) {
    if (w->file) fclose(w->file);
    w->file = nullptr;
}

} // namespace pl
