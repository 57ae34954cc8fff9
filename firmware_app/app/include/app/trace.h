// trace.h: the per-frame JSON-lines trace (`panolight run --trace FILE`). The keys are a
// contract (docs/trace.md): frame, t, mode, sun_azimuth_deg, sun_elevation_deg, detents,
// events, recompute_us, render_ms, latency_ms. A write error (full disk) is logged once and
// tracing stops; the player goes on.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace pl {

struct TraceRecord {
    int64_t frame = 0;
    double t = 0.0;                 // simulated (or real) seconds since start
    const char* mode = "interactive";
    double sun_azimuth_deg = 0.0;
    double sun_elevation_deg = 0.0;
    int64_t detents = 0;
    int events = 0;
    double recompute_us = 0.0;      // 0 when the highlight was not recomputed this frame
    double render_ms = 0.0;         // frame start to the end of present()
    double latency_ms = -1.0;       // < 0: no event consumed this frame (written as null)
    double view_yaw_deg = 0.0;      // the drawn camera (render --view YAW,PITCH,FOV draws the same)
    double view_pitch_deg = 0.0;
    double view_fov_deg = 0.0;
    double lit_screen_fraction = 0.0; // of the frame's pixels, from the lit polygons (docs/trace.md)
    bool input_connected = true;
    int64_t rss_kb = 0;             // resident memory (sampled every 30 frames)
    int64_t gl_live_objects = 0;    // live GL objects (sampled every 30 frames): flat unless they leak
    double present_t = -1.0;        // when the frame reached the screen (the page-flip event's
                                    // time on KMS), s since the run's start; < 0: null
    int64_t lightmap_errors = 0;    // failed light-map updates so far (the last good map stays)
};

struct TraceWriter {
    FILE* file = nullptr;
    std::string path;
    bool failed = false;
};

bool trace_open(TraceWriter* w, const std::string& path, std::string* error);
void trace_write(TraceWriter* w, const TraceRecord& r);
void trace_close(TraceWriter* w);
std::string trace_line(const TraceRecord& r); // one JSON object, no newline

} // namespace pl
