// main.cpp: the `panolight` program. Parses the command line and runs one subcommand;
// the subcommands live in app/cmd_*.cpp and register themselves (app/command.h).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <vector>
#include "app/command.h"
#include "app/log.h"

namespace pl {
namespace {
std::vector<CommandInfo>& command_table() {
    static std::vector<CommandInfo> table;
    return table;
}
} // namespace
bool register_command(const CommandInfo& info) {
    command_table().push_back(info);
    return true;
}
const std::vector<CommandInfo>& registered_commands() { return command_table(); }
} // namespace pl

int main(int argc, char** argv) {
    CLI::App app{"panolight: kiosk panorama player with a sun patch that follows a knob"};
    app.set_version_flag("--version", std::string("panolight ") + PANOLIGHT_VERSION);
    app.require_subcommand(1);
    bool verbose = false, quiet = false;
    app.add_flag("-v,--verbose", verbose, "Debug logging");
    app.add_flag("-q,--quiet", quiet, "Warnings and errors only");

    std::vector<std::pair<CLI::App*, pl::CommandRun>> runs;
    for (const pl::CommandInfo& c : pl::registered_commands()) {
        CLI::App* sub = app.add_subcommand(c.name, c.help);
        runs.emplace_back(sub, c.setup(*sub));
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return pl::exit_usage;
    }
    if (verbose || quiet) // else info, or the config's [log] level once a command reads it
        pl::set_log_level_from_command_line(verbose ? pl::LogLevel::debug : pl::LogLevel::warn);
    for (auto& [sub, run] : runs) {
        if (sub->parsed()) {
            try {
                return run();
            } catch (const std::exception& e) {
                PL_ERROR("%s: %s", sub->get_name().c_str(), e.what());
                return pl::exit_failure;
            }
        }
    }
    return pl::exit_usage;
}
