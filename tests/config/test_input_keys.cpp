// test_input_keys.cpp: the config file's [input.*] tables and the --input spec string are read
// through one key table per backend (input/backend_keys.h): every key of every table is taken by
// both readers and means the same in both, an unknown key is refused by both, and the errors are
// one line naming the file, line and key (config) or the spec item (string).
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include "config/config.h"
#include "input/backend_keys.h"

namespace pl {
namespace {

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

// A folder with a mock script in it (file keys must name a file that exists).
std::string scratch_dir() {
    static const std::string dir = [] {
        const std::string d = (std::filesystem::temp_directory_path() / "pl_test_input_keys").string();
        std::filesystem::create_directories(d);
        std::ofstream(d + "/knob.txt") << "0.1 turn 1\n";
        return d;
    }();
    return dir;
}

// The keys a backend needs besides `key` (whose example value is the one tested).
std::map<std::string, std::string> required_besides(const std::string& backend, const std::string& key) {
    std::map<std::string, std::string> base;
    if (backend == "gpio") base = {{"chip", "c"}, {"a", "1"}, {"b", "2"}};
    if (backend == "hid" && key != "usage") base = {{"usage", "consumer"}};
    if (backend == "evdev" && key != "device" && key != "name") base = {{"name", "Knob"}};
    base.erase(key);
    return base;
}

std::string example_of(const BackendKey& key) {
    return key.type == KeyType::file ? scratch_dir() + "/" + key.example : key.example;
}

// The value as a TOML literal of the type the key takes there.
std::string toml_literal(const BackendKey& key, const std::string& value) {
    if (key.type == KeyType::integer) return value; // 0x045e is a TOML integer too
    if (key.type == KeyType::flag) return value == "1" ? "true" : "false";
    if (key.type == KeyType::line && value.find_first_not_of("0123456789") == std::string::npos) return value;
    return "\"" + value + "\"";
}

std::string spec_of(const BackendTable& table, const std::map<std::string, std::string>& keys) {
    std::string spec = std::string(table.backend) + ":", sep;
    for (const auto& [k, v] : keys) {
        spec += sep + (table.bare_key && k == table.bare_key ? v : k + "=" + v);
        sep = ",";
    }
    return spec;
}

std::string toml_of(const BackendTable& table, const std::map<std::string, std::string>& keys) {
    std::string text = std::string("[input]\nbackend = \"") + table.backend + "\"\n[input." + table.backend + "]\n";
    for (const auto& [k, v] : keys) text += k + " = " + toml_literal(*find_backend_key(table, k), v) + "\n";
    return text;
}

TEST(InputKeys, EveryKeyIsTakenByTheSpecStringAndTheConfigFileAlike) {
    int keys = 0;
    for (const BackendTable& table : backend_tables()) {
        for (const BackendKey& key : table.keys) {
            ++keys;
            std::map<std::string, std::string> given = required_besides(table.backend, key.name);
            given[key.name] = example_of(key);
            const std::string spec = spec_of(table, given);
            InputChoice from_spec, from_base;
            std::string e;
            ASSERT_TRUE(parse_input_choice(spec, &from_spec, &e)) << spec << ": " << e;

            Config c;
            std::vector<std::string> errors, warnings;
            const std::string toml = toml_of(table, given);
            ASSERT_TRUE(parse_config(toml, scratch_dir() + "/t.toml", &c, &errors, &warnings))
                << toml << joined(errors);
            // The config carries the typed choice: the table gives the very settings the spec
            // string gave, and so does the same spec given whole as input.spec.
            EXPECT_EQ(c.input.choice, from_spec) << spec << " vs " << input_spec_string(c.input.choice);
            EXPECT_EQ(input_spec_string(c.input.choice), input_spec_string(from_spec));
            Config whole;
            const std::string spec_toml = "[input]\nspec = \"" + spec + "\"\n";
            ASSERT_TRUE(parse_config(spec_toml, scratch_dir() + "/t.toml", &whole, &errors, &warnings))
                << spec_toml << joined(errors);
            EXPECT_EQ(whole.input.choice, from_spec) << spec;

            // The key does something: without it the settings differ (each example is not the default).
            std::map<std::string, std::string> base = required_besides(table.backend, key.name);
            if (!base.empty() || table.bare_key) {
                if (parse_input_choice(spec_of(table, base), &from_base, &e)) {
                    EXPECT_NE(from_base, from_spec) << "key " << table.backend << "." << key.name << " set nothing";
                }
            }
        }
    }
    EXPECT_GE(keys, 19); // gpio 10, hid 5, evdev 3, mock 1
}

TEST(InputKeys, AKeyOutsideTheTableIsRefusedByBoth) {
    for (const BackendTable& table : backend_tables()) {
        if (table.bare_is_rest) continue; // mock:FILE has no keys to get wrong: it is all the file name
        std::map<std::string, std::string> given = required_besides(table.backend, "");
        given["colour"] = "red";
        const std::string list = backend_key_list(table);
        InputChoice choice;
        std::string e;
        EXPECT_FALSE(parse_input_choice(spec_of(table, given), &choice, &e));
        EXPECT_EQ(e, std::string(table.backend) + " spec: unknown key 'colour' (allowed here: " + list + ")");

        Config c;
        std::vector<std::string> errors;
        const std::string toml = toml_of(table, required_besides(table.backend, "")) + "colour = \"red\"\n";
        EXPECT_FALSE(parse_config(toml, "/k/t.toml", &c, &errors));
        ASSERT_EQ(errors.size(), 1u) << joined(errors);
        const int line = int(std::count(toml.begin(), toml.end(), '\n'));
        EXPECT_EQ(errors[0], "/k/t.toml:" + std::to_string(line) + ": key 'input." + table.backend +
                                 ".colour': unknown key (allowed here: " + list + ")");
    }
}

// The drift that issue 13 found: bias was in the spec string and docs/input.md but refused in [input.gpio].
TEST(InputKeys, BiasWorksInTheGpioTable) {
    Config c;
    std::vector<std::string> errors, warnings;
    ASSERT_TRUE(parse_config("[input]\nbackend = \"gpio\"\n[input.gpio]\nchip = \"c\"\na = 17\nb = 27\nbias = \"pull-up\"\n",
                             "/k/t.toml", &c, &errors, &warnings))
        << joined(errors);
    EXPECT_EQ(c.input.choice.backend, "gpio");
    EXPECT_EQ(c.input.choice.gpio.bias, GpioBias::pull_up);
    EXPECT_EQ(input_spec_string(c.input.choice), "gpio:chip=c,a=17,b=27,bias=pull-up");
    EXPECT_TRUE(warnings.empty()) << joined(warnings);
}

TEST(InputKeys, ABadValueIsOneLineInBothReaders) {
    struct Case {
        const char* spec;
        const char* spec_error;
        const char* toml;
        const char* toml_error;
    };
    const Case cases[] = {
        {"gpio:chip=c,a=1,b=2,bias=strong", "gpio spec: key 'bias': 'strong' must be pull-up, pull-down, disable or as-is",
         "[input.gpio]\nchip = \"c\"\na = 1\nb = 2\nbias = \"strong\"\n",
         "/k/t.toml:5: key 'input.gpio.bias': must be pull-up, pull-down, disable or as-is, got \"strong\""},
        {"gpio:chip=c,a=1,b=2,steps=3", "gpio spec: key 'steps': '3' must be 4, 2 or 1 (edges per detent)",
         "[input.gpio]\nchip = \"c\"\na = 1\nb = 2\nsteps = 3\n",
         "/k/t.toml:5: key 'input.gpio.steps': must be 4, 2 or 1 (edges per detent), got 3"},
        {"gpio:chip=c,a=1,b=1", "gpio spec: key 'b': must differ from a",
         "[input.gpio]\nchip = \"c\"\na = 1\nb = 1\n", "/k/t.toml:4: key 'input.gpio.b': must differ from a"},
        {"gpio:chip=c,a=1", "gpio spec: key 'b': missing (the encoder's B line)",
         "[input.gpio]\nchip = \"c\"\na = 1\n", "/k/t.toml:1: key 'input.gpio.b': missing (the encoder's B line)"},
        {"hid:vid=0x10000", "hid spec: key 'vid': '0x10000' must be in [0x0000, 0xffff]",
         "[input.hid]\nvid = 0x10000\n", "/k/t.toml:2: key 'input.hid.vid': must be in [0x0000, 0xffff], got 0x10000"},
        {"evdev:name=K,grab=2", "evdev spec: key 'grab': '2' must be 0 or 1",
         "[input.evdev]\nname = \"K\"\ngrab = 2\n", "/k/t.toml:3: key 'input.evdev.grab': must be true or false, not an integer"},
        {"evdev:event3", "evdev spec: key 'device': 'event3' must be an absolute path such as /dev/input/by-id/...-event-mouse",
         "[input.evdev]\ndevice = \"event3\"\n",
         "/k/t.toml:2: key 'input.evdev.device': must be an absolute path such as /dev/input/by-id/...-event-mouse, got \"event3\""},
    };
    for (const Case& k : cases) {
        InputChoice choice;
        std::string e;
        EXPECT_FALSE(parse_input_choice(k.spec, &choice, &e)) << k.spec;
        EXPECT_EQ(e, k.spec_error);
        Config c;
        std::vector<std::string> errors;
        EXPECT_FALSE(parse_config(k.toml, "/k/t.toml", &c, &errors)) << k.toml;
        ASSERT_EQ(errors.size(), 1u) << joined(errors);
        EXPECT_EQ(errors[0], k.toml_error);
    }
    // input.spec in the config file is read through the same tables: its item is named after the key.
    Config c;
    std::vector<std::string> errors;
    EXPECT_FALSE(parse_config("[input]\nspec = \"gpio:chip=c,a=1,b=2,bias=strong\"\n", "/k/t.toml", &c, &errors));
    ASSERT_EQ(errors.size(), 1u) << joined(errors);
    EXPECT_EQ(errors[0], "/k/t.toml:2: key 'input.spec': gpio spec: key 'bias': 'strong' must be pull-up, "
                         "pull-down, disable or as-is");
}

} // namespace
} // namespace pl
