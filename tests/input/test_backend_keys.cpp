// test_backend_keys.cpp: the backends' key tables (input/backend_keys.h) are well formed, every
// example value reads back through the canonical spec string, and docs/input.md's key table is
// exactly these tables printed (so the documentation cannot drift from the code either).
#include <gtest/gtest.h>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include "input/backend_keys.h"

namespace pl {
namespace {

// The table's "value" column for a key.
std::string value_column(const BackendKey& k) {
    auto words = [](const char* w) {
        std::string out, s(w);
        size_t i = 0, j;
        while ((j = s.find('|', i)) != std::string::npos) {
            out += "`" + s.substr(i, j - i) + "` ";
            i = j + 1;
        }
        return out + "`" + s.substr(i) + "`";
    };
    switch (k.type) {
    case KeyType::text: return "text without `,`";
    case KeyType::path: return "absolute path";
    case KeyType::file: return "file name";
    case KeyType::line: return "line name (TOML string) or offset 0..1023 (TOML integer)";
    case KeyType::integer:
        if (k.words) return words(k.words);
        if (k.hex) return "integer 0x0000..0xffff";
        return "integer " + std::to_string(k.min) + ".." + std::to_string(k.max);
    case KeyType::word: return words(k.words);
    case KeyType::flag: return "`1` `0` (TOML: `true` `false`)";
    }
    return "?";
}

std::string markdown_table() {
    std::string s = "| table / spec | key | value | meaning |\n|---|---|---|---|\n";
    for (const BackendTable& t : backend_tables())
        for (const BackendKey& k : t.keys)
            s += std::string("| `[input.") + t.backend + "]` / `" + t.backend + ":` | `" + k.name + "` | " +
                 value_column(k) + " | " + k.doc + " |\n";
    return s;
}

TEST(BackendKeys, TablesAreWellFormed) {
    std::set<std::string> backends;
    for (const BackendTable& t : backend_tables()) {
        EXPECT_TRUE(backends.insert(t.backend).second) << t.backend;
        EXPECT_EQ(find_backend_table(t.backend), &t);
        std::set<std::string> names;
        for (const BackendKey& k : t.keys) {
            EXPECT_TRUE(names.insert(k.name).second) << t.backend << "." << k.name << " twice";
            EXPECT_NE(std::string(k.doc), "") << k.name;
            EXPECT_TRUE(k.set && k.get) << k.name;
            if (k.type == KeyType::word) {
                EXPECT_NE(k.words, nullptr) << k.name;
            }
            if (k.type == KeyType::integer) {
                EXPECT_LT(k.min, k.max) << k.name;
            }
            // The example is a valid value.
            KeyValue v;
            InputChoice c = t.defaults();
            std::string why;
            EXPECT_TRUE(key_value_from_text(k, k.example, &v, &why) && apply_key_value(k, v, &c, &why))
                << t.backend << "." << k.name << " = " << k.example << ": " << why;
        }
        if (t.bare_key) {
            EXPECT_NE(find_backend_key(t, t.bare_key), nullptr) << t.backend;
        }
    }
    EXPECT_EQ(backends, (std::set<std::string>{"gpio", "hid", "evdev", "mock"}));
}

TEST(BackendKeys, TheCanonicalSpecReadsBack) {
    const char* specs[] = {
        "gpio:chip=gpio-sim.0-node0,a=ENC_A,b=ENC_B,sw=ENC_SW,steps=2,rest=00,debounce_us=3000,sw_active=high,reverse=1,bias=pull-down",
        "gpio:chip=/dev/gpiochip0,a=17,b=18",
        "hid:vid=0x045e,pid=0x091b",
        "hid:vid=0x0b33,pid=0x0020",
        "hid:usage=consumer,per_detent=2,path=/dev/hidraw3",
        "evdev:/dev/input/event3",
        "evdev:name=PowerMate,grab=0",
        "mock:/tmp/a,b=c.txt",
        "keyboard",
    };
    for (const char* spec : specs) {
        InputChoice a, b;
        std::string e;
        ASSERT_TRUE(parse_input_choice(spec, &a, &e)) << spec << ": " << e;
        const std::string canonical = input_spec_string(a);
        ASSERT_TRUE(parse_input_choice(canonical, &b, &e)) << canonical << ": " << e;
        EXPECT_EQ(a, b) << spec << " -> " << canonical;
    }
    InputChoice c;
    std::string e;
    ASSERT_TRUE(parse_input_choice("hid:vid=0x0b33,pid=0x0020", &c, &e));
    EXPECT_EQ(c.hid.kind, HidKnobKind::shuttle);
    EXPECT_EQ(input_spec_string(c), "hid:vid=0x0b33,pid=0x0020");
    ASSERT_TRUE(parse_input_choice("mock:/tmp/a,b=c.txt", &c, &e));
    EXPECT_EQ(c.mock_file, "/tmp/a,b=c.txt");
    // The bare item is the table's bare key: naming it again is giving it twice.
    EXPECT_FALSE(parse_input_choice("evdev:/dev/input/event3,device=/dev/input/event4", &c, &e));
    EXPECT_EQ(e, "evdev spec: key 'device' given twice ('/dev/input/event3' is one)");
    ASSERT_TRUE(parse_input_choice("evdev:device=/dev/input/event4", &c, &e)) << e;
    EXPECT_EQ(input_spec_string(c), "evdev:/dev/input/event4");
}

TEST(BackendKeys, DocsInputMdHoldsTheTables) {
    std::ifstream in(std::string(PANOLIGHT_DOCS_DIR) + "/input.md");
    ASSERT_TRUE(in) << PANOLIGHT_DOCS_DIR;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string doc = ss.str();
    const std::string begin = "<!-- backend keys: begin (tests/input/test_backend_keys.cpp prints this table) -->\n";
    const std::string end = "<!-- backend keys: end -->";
    const size_t a = doc.find(begin), b = doc.find(end);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), markdown_table())
        << "docs/input.md's key table is out of date; it should read:\n" << markdown_table();
}

} // namespace
} // namespace pl
