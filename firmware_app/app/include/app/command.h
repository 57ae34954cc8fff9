// command.h: how a subcommand (render, lightmap, quads, run, bench, check-config) plugs into
// main.cpp. Each cmd_*.cpp registers itself with PL_COMMAND, so main.cpp needs no list.
// Exit codes (documented in the README): 0 ok, 1 bad input or runtime failure, 2 usage error.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace CLI { class App; class Option; }

namespace pl {

enum ExitCode { exit_ok = 0, exit_failure = 1, exit_usage = 2 };

// Adds the subcommand's options to `sub` and returns what runs it once the line is parsed.
using CommandRun = std::function<int()>;
using CommandSetup = CommandRun (*)(CLI::App& sub);

struct CommandInfo {
    const char* name;
    const char* help;
    CommandSetup setup;
};

bool register_command(const CommandInfo& info);
const std::vector<CommandInfo>& registered_commands();

// Options that contradict each other: a line that gives `a` and `b` is refused with exit 2 and
// one line naming both and `why`, before the command runs ("panolight: error: render: --sun and
// --no-light contradict each other: ..."). Without `when`, giving both is the contradiction;
// with it, giving `a` while when() is true (b's value, given or its default, makes `a` pointless).
// Every command states its pairs in its setup, next to the options; tests/cli/check_cli.py
// checks each one.
void forbid_together(CLI::Option* a, CLI::Option* b, std::string why, std::function<bool()> when = {});

} // namespace pl

#define PL_COMMAND_CAT2(a, b) a##b
#define PL_COMMAND_CAT(a, b) PL_COMMAND_CAT2(a, b)
#define PL_COMMAND(name, help, setup) \
    static const bool PL_COMMAND_CAT(pl_command_registered_, __LINE__) = ::pl::register_command({name, help, setup})
