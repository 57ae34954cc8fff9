// cmd_check_config.cpp: `panolight check-config [FILE]` validates a config file and prints every
// problem on its own line, in the shape every command's errors have ("panolight: error:
// FILE:LINE: key 'a.b': reason" on stderr, warnings likewise), or "FILE: ok" on stdout.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>
#include "app/command.h"
#include "config/config.h"
#include "base/log.h"

namespace pl {
namespace {

CommandRun setup_check_config(CLI::App& sub) {
    auto file = std::make_shared<std::string>(kDefaultConfigPath);
    sub.add_option("file", *file, std::string("Config file to check (default ") + kDefaultConfigPath + ")");
    return [file]() {
        std::vector<std::string> errors, warnings;
        Config config;
        const bool ok = load_config(*file, &config, &errors, &warnings);
        for (const std::string& w : warnings) PL_WARN("%s", w.c_str());
        if (!ok) {
            for (const std::string& e : errors) PL_ERROR("%s", e.c_str());
            return static_cast<int>(exit_failure);
        }
        std::fprintf(stdout, "%s: ok\n", file->c_str());
        return static_cast<int>(exit_ok);
    };
}

} // namespace
PL_COMMAND("check-config", "Check a config file and list every problem with its line", setup_check_config);
} // namespace pl
