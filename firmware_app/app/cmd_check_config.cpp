// cmd_check_config.cpp: `panolight check-config [FILE]` validates a config file and prints every
// problem on its own line ("FILE:LINE: key 'a.b': reason"), or "FILE: ok".
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>
#include "app/command.h"
#include "app/config.h"

namespace pl {
namespace {

CommandRun setup_check_config(CLI::App& sub) {
    auto file = std::make_shared<std::string>(kDefaultConfigPath);
    sub.add_option("file", *file, std::string("Config file to check (default ") + kDefaultConfigPath + ")");
    return [file]() {
        std::vector<std::string> errors, warnings;
        Config config;
        const bool ok = load_config(*file, &config, &errors, &warnings);
        for (const std::string& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
        if (!ok) {
            for (const std::string& e : errors) std::fprintf(stdout, "%s\n", e.c_str());
            return static_cast<int>(exit_failure);
        }
        std::fprintf(stdout, "%s: ok\n", file->c_str());
        return static_cast<int>(exit_ok);
    };
}

} // namespace
PL_COMMAND("check-config", "Check a config file and list every problem with its line", setup_check_config);
} // namespace pl
