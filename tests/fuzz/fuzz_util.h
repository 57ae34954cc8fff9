// fuzz_util.h: small helpers shared by the fuzz targets: a checked abort that says which
// property broke, the one-line error property, and a temp file for APIs that take a path.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace pl::fuzz {

// A broken property is a finding like a crash: libFuzzer saves the input as crash-*.
[[noreturn]] inline void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz property broken: %s: %s\n", what, detail.c_str());
    std::abort();
}

// A broken message rule (not a crash). Fatal by default, so CTest runs and regressions catch it;
// PL_FUZZ_MESSAGES=warn prints each kind once and goes on (long runs past a known finding).
inline void message_rule(const char* what, const std::string& detail) {
    static const bool warn_only = [] {
        const char* v = std::getenv("PL_FUZZ_MESSAGES");
        return v && std::string(v) == "warn";
    }();
    if (!warn_only) fail(what, detail);
    static std::string reported;
    if (reported.find(what) != std::string::npos) return;
    reported += what;
    std::fprintf(stderr, "fuzz message rule broken (PL_FUZZ_MESSAGES=warn, going on): %s: %s\n", what, detail.c_str());
}

// Errors are one line that names the file: the brief's rule for every bad input.
inline void check_error_line(const std::string& error, const std::string& file) {
    if (error.empty()) message_rule("empty error message", file);
    if (error.compare(0, file.size(), file) != 0) message_rule("error does not start with the file name", error);
    if (error.find('\n') != std::string::npos) message_rule("error is more than one line", error);
}

// A file under /dev/shm (tmpfs: no disk writes per execution) named by pid, so parallel
// fuzzers (-jobs) do not share it. Kept open for the life of the process.
class ScratchFile {
public:
    explicit ScratchFile(const std::string& suffix) {
        const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        path_ = std::string(dir) + "/pl_fuzz_" + std::to_string(getpid()) + suffix;
    }
    ~ScratchFile() { std::remove(path_.c_str()); }
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;
    bool write(const uint8_t* data, size_t size) const {
        FILE* f = std::fopen(path_.c_str(), "wb");
        if (!f) return false;
        const bool ok = std::fwrite(data, 1, size, f) == size;
        return std::fclose(f) == 0 && ok;
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

} // namespace pl::fuzz
