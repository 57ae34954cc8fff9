// fuzz_config.cpp: libFuzzer target for the config loader (parse_config). Properties: never
// crashes; a rejection lists at least one error and every error and warning is one line that
// names the file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // A directory that does not exist: relative paths are anchored there and never found.
    const std::string path = "/nonexistent/pl-fuzz/panolight.toml";
    pl::Config config;
    std::vector<std::string> errors, warnings;
    const bool ok = pl::parse_config(text, path, &config, &errors, &warnings);
    if (!ok && errors.empty()) pl::fuzz::fail("rejected without an error", text);
    if (ok && !errors.empty()) pl::fuzz::fail("accepted with errors", errors.front());
    for (const std::string& e : errors) pl::fuzz::check_error_line(e, path);
    for (const std::string& w : warnings) pl::fuzz::check_error_line(w, path);
    return 0;
}
