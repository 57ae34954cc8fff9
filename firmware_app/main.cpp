// main.cpp: the `panolight` program. Parses the command line and runs one subcommand;
// the subcommands live in app/cmd_*.cpp and register themselves (app/command.h).
// -v, -q and --help may stand before or after the command (`panolight run -v`): a subcommand
// hands the options it does not know up to the main parser (CLI11's fallthrough).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>
#include "app/command.h"
#include "base/log.h"

namespace pl {
namespace {
std::vector<CommandInfo>& command_table() {
    static std::vector<CommandInfo> table;
    return table;
}

struct Conflict {
    std::string command; // set by main once the command's setup has run
    CLI::Option* a;
    CLI::Option* b;
    std::string why;
    std::function<bool()> when;
};
std::vector<Conflict>& conflict_table() {
    static std::vector<Conflict> table;
    return table;
}

// "bench, check-config, ...": the registered commands, sorted (registration order is link order).
std::string command_list() {
    std::vector<std::string> names;
    for (const CommandInfo& c : command_table()) names.emplace_back(c.name);
    std::sort(names.begin(), names.end());
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The command word: the first argument that is not an option (the main parser has flags only,
// so no option takes the next word). Null when there is none before a "--" or the end.
const char* command_word(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0) return nullptr;
        if (argv[i][0] != '-') return argv[i];
    }
    return nullptr;
}

bool is_command(const char* word) {
    for (const CommandInfo& c : command_table())
        if (std::strcmp(c.name, word) == 0) return true;
    return false;
}

bool asks_for_help_or_version(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        for (const char* f : {"-h", "--help", "--help-all", "--version"})
            if (std::strcmp(argv[i], f) == 0) return true;
    return false;
}

// "--method quads": the option's name, and for an option with a value the one in force.
std::string name_with_value(const CLI::Option& o) {
    std::string s = o.get_name();
    if (o.get_type_size() == 0) return s;
    const std::string v = o.count() ? o.results().back() : o.get_default_str();
    return v.empty() ? s : s + " " + v;
}

// The first contradiction on the parsed line, as one line; empty when there is none.
std::string find_conflict() {
    for (const Conflict& c : conflict_table()) {
        if (c.a->count() == 0 || !(c.when ? c.when() : c.b->count() > 0)) continue;
        return c.command + ": " + c.a->get_name() + " and " + (c.when ? name_with_value(*c.b) : c.b->get_name()) +
               " contradict each other: " + c.why;
    }
    return {};
}

// PANOLIGHT_LIST_CONTRADICTIONS=1: "COMMAND A B" per pair, so tests/cli can check that it tests
// every one (the main parser's own pair, -v with -q, is listed as "panolight").
void list_conflicts(const std::string& a, const std::string& b) {
    std::printf("panolight %s %s\n", a.c_str(), b.c_str());
    for (const Conflict& c : conflict_table())
        std::printf("%s %s %s\n", c.command.c_str(), c.a->get_name().c_str(), c.b->get_name().c_str());
}
} // namespace

bool register_command(const CommandInfo& info) {
    command_table().push_back(info);
    return true;
}
const std::vector<CommandInfo>& registered_commands() { return command_table(); }

void forbid_together(CLI::Option* a, CLI::Option* b, std::string why, std::function<bool()> when) {
    conflict_table().push_back({"", a, b, std::move(why), std::move(when)});
}
} // namespace pl

int main(int argc, char** argv) {
    CLI::App app{"panolight: kiosk panorama player with a sun patch that follows a knob"};
    app.set_version_flag("--version", std::string("panolight ") + PANOLIGHT_VERSION);
    app.require_subcommand(1);
    app.fallthrough(); // inherited by every subcommand: `panolight run -v` reaches -v here
    app.footer("-v, -q and --help may also follow the command: panolight run -v ...");
    bool verbose = false, quiet = false;
    CLI::Option* v = app.add_flag("-v,--verbose", verbose, "Debug logging");
    CLI::Option* q = app.add_flag("-q,--quiet", quiet, "Warnings and errors only");

    std::vector<std::pair<CLI::App*, pl::CommandRun>> runs;
    for (const pl::CommandInfo& c : pl::registered_commands()) {
        CLI::App* sub = app.add_subcommand(c.name, c.help);
        const size_t first = pl::conflict_table().size();
        runs.emplace_back(sub, c.setup(*sub));
        for (size_t i = first; i < pl::conflict_table().size(); ++i) pl::conflict_table()[i].command = c.name;
    }
    if (std::getenv("PANOLIGHT_LIST_CONTRADICTIONS")) {
        pl::list_conflicts(v->get_name(), q->get_name());
        return pl::exit_ok;
    }
    // An unknown command is named as such, before CLI11 would call it a stray argument (or, with
    // --help, print the main help and exit 0).
    if (const char* word = pl::command_word(argc, argv); word && !pl::is_command(word)) {
        PL_ERROR("unknown command '%s' (commands: %s)", word, pl::command_list().c_str());
        return pl::exit_usage;
    } else if (!word && !pl::asks_for_help_or_version(argc, argv)) {
        PL_ERROR("no command given (commands: %s; see panolight --help)", pl::command_list().c_str());
        return pl::exit_usage;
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
        // One line in the shape of every other error, naming the command.
        const std::vector<CLI::App*> subs = app.get_subcommands();
        const std::string what = pl::one_line(e.what());
        if (subs.empty())
            PL_ERROR("%s (see panolight --help)", what.c_str());
        else
            PL_ERROR("%s: %s (see panolight %s --help)", subs.front()->get_name().c_str(), what.c_str(),
                     subs.front()->get_name().c_str());
        return pl::exit_usage;
    }
    if (verbose && quiet) {
        PL_ERROR("%s and %s contradict each other: give one log level", v->get_name().c_str(), q->get_name().c_str());
        return pl::exit_usage;
    }
    if (verbose || quiet) // else info, or the config's [log] level once a command reads it
        pl::set_log_level_from_command_line(verbose ? pl::LogLevel::debug : pl::LogLevel::warn);
    for (auto& [sub, run] : runs) {
        if (sub->parsed()) {
            if (const std::string c = pl::find_conflict(); !c.empty()) {
                PL_ERROR("%s", c.c_str());
                return pl::exit_usage;
            }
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
