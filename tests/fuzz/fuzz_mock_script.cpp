// fuzz_mock_script.cpp: libFuzzer target for the mock input script. The parser
// (parse_mock_script) is pure; a script it accepts is also replayed to the end through the mock
// backend (open_input("mock:FILE"): the backend is only reachable through a file), so the raw
// `gpio`, `hid` and `evdev` lines reach the real decoders. Properties: never crashes or hangs; a
// rejection (by the parser or the backend) is one line naming the file; events
// come out in time order.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "input/input.h"
#include "input/mock_script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    static const pl::fuzz::ScratchFile file(".txt");
    pl::MockScript script;
    std::string error;
    if (!pl::parse_mock_script(text, file.path(), &script, &error)) {
        pl::fuzz::check_error_line(error, file.path());
        return 0;
    }
    if (!file.write(data, size)) return 0;
    pl::InputOptions options;
    options.time_origin_ns = 0;
    auto input = pl::open_input("mock:" + file.path(), options, &error);
    if (!input) {
        // The backend checks more than the parser (the parser checks a descriptor's syntax and
        // fields; the knob decoder also wants a Dial or volume usages): still one line naming the file.
        pl::fuzz::check_error_line(error, file.path());
        return 0;
    }
    std::vector<pl::InputEvent> events;
    input->dispatch(std::numeric_limits<int64_t>::max(), &events);
    if (!input->finished()) pl::fuzz::fail("script not finished after the last deadline", text);
    for (size_t i = 1; i < events.size(); ++i)
        if (events[i].t_ns < events[i - 1].t_ns) pl::fuzz::fail("events out of time order", text);
    (void)input->health();
    return 0;
}
