// hid_descriptor.cpp: HID report-descriptor parsing (HID 1.11, section 6.2.2) and knob report
// decoding from the parsed layout. Bad descriptors give an error naming the byte offset.
#include "input/hid_descriptor.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace pl {

namespace {

struct Globals {
    uint16_t usage_page = 0;
    int32_t logical_min = 0;
    int32_t logical_max = 0;
    uint32_t logical_max_unsigned = 0;
    int unit_exponent = 0;
    uint32_t unit = 0;
    uint32_t report_size = 0;
    uint32_t report_count = 0;
    uint8_t report_id = 0;
};

struct LocalUsage {
    uint32_t value;
    bool extended; // written with 4 bytes: carries its own page
};

struct Locals {
    std::vector<LocalUsage> usages;
    bool have_min = false, have_max = false;
    LocalUsage usage_min{0, false}, usage_max{0, false};
    void clear() { *this = Locals{}; }
};

uint32_t resolve(const LocalUsage& u, uint16_t page) {
    return u.extended ? u.value : hid_usage(page, uint16_t(u.value & 0xFFFF));
}

bool fail(std::string* error, size_t at, const char* what) {
    if (error) *error = "hid descriptor byte " + std::to_string(at) + ": " + what;
    return false;
}

constexpr uint32_t kMaxArrayUsages = 65536;
// Real knobs declare a few dozen input fields. Without these caps a 20-byte descriptor (an
// array of 65536 usages, Report Count 4096) asks for a gigabyte (found by fuzz_hid in CI).
constexpr size_t kMaxInputFields = 4096;
constexpr size_t kMaxUsageEntries = 65536; // array usages over all fields
constexpr uint32_t kMaxReportBits = 8 * 4096;

} // namespace

uint32_t HidReportLayout::bits_for(uint8_t report_id) const {
    for (const auto& [id, bits] : input_bits)
        if (id == report_id) return bits;
    return 0;
}

bool HidReportLayout::has_input_report(uint8_t report_id) const {
    for (const auto& [id, bits] : input_bits)
        if (id == report_id) return bits > 0;
    return false;
}

bool parse_hid_descriptor(const uint8_t* data, size_t size, HidReportLayout* out, std::string* error) {
    *out = HidReportLayout{};
    Globals g;
    std::vector<Globals> stack;
    Locals l;
    std::vector<uint32_t> collections;
    size_t usage_entries = 0; // array usages copied into fields so far (capped below)
    size_t i = 0;
    while (i < size) {
        const size_t at = i;
        const uint8_t prefix = data[i];
        if (prefix == 0xFE) { // long item: 0xFE, size, tag, data (no defined long items in HID 1.11)
            if (i + 2 >= size) return fail(error, at, "truncated long item");
            const size_t len = data[i + 1];
            if (i + 3 + len > size) return fail(error, at, "truncated long item");
            i += 3 + len;
            continue;
        }
        const size_t len = (prefix & 3) == 3 ? 4 : (prefix & 3);
        const int type = (prefix >> 2) & 3;
        const int tag = prefix >> 4;
        if (i + 1 + len > size) return fail(error, at, "item runs past the end of the descriptor");
        uint32_t u = 0;
        for (size_t k = 0; k < len; ++k) u |= uint32_t(data[i + 1 + k]) << (8 * k);
        int32_t s = 0;
        if (len == 1) s = int8_t(u);
        else if (len == 2) s = int16_t(u);
        else if (len == 4) s = int32_t(u);
        i += 1 + len;

        if (type == 1) { // global
            switch (tag) {
            case 0: g.usage_page = uint16_t(u); break;
            case 1: g.logical_min = s; break;
            case 2: g.logical_max = s; g.logical_max_unsigned = u; break;
            case 3: case 4: break; // physical min/max: not needed to count detents
            case 5: g.unit_exponent = (len == 1 && u < 16) ? (u >= 8 ? int(u) - 16 : int(u)) : s; break;
            case 6: g.unit = u; break;
            case 7:
                if (u > 32) return fail(error, at, "report size over 32 bits");
                g.report_size = u;
                break;
            case 8:
                if (u == 0 || u > 255) return fail(error, at, "report ID must be 1..255");
                g.report_id = uint8_t(u);
                out->uses_report_ids = true;
                break;
            case 9:
                if (u > 4096) return fail(error, at, "report count over 4096");
                g.report_count = u;
                break;
            case 10: stack.push_back(g); break;
            case 11:
                if (stack.empty()) return fail(error, at, "Pop without Push");
                g = stack.back();
                stack.pop_back();
                break;
            default: return fail(error, at, "unknown global item");
            }
            continue;
        }
        if (type == 2) { // local
            switch (tag) {
            case 0: l.usages.push_back({u, len == 4}); break;
            case 1: l.have_min = true; l.usage_min = {u, len == 4}; break;
            case 2: l.have_max = true; l.usage_max = {u, len == 4}; break;
            default: break; // designators, strings, delimiters: not used here
            }
            continue;
        }
        if (type == 3) return fail(error, at, "reserved item type");

        // main items
        switch (tag) {
        case 10: { // collection
            uint32_t usage = 0;
            if (!l.usages.empty()) usage = resolve(l.usages.front(), g.usage_page);
            collections.push_back(usage);
            break;
        }
        case 12:
            if (collections.empty()) return fail(error, at, "End Collection without Collection");
            collections.pop_back();
            break;
        case 8: { // input
            const bool constant = u & 1;
            const bool variable = u & 2;
            const bool relative = u & 4;
            uint32_t bits = 0;
            auto it = std::find_if(out->input_bits.begin(), out->input_bits.end(),
                                   [&](const auto& p) { return p.first == g.report_id; });
            if (it == out->input_bits.end()) {
                out->input_bits.push_back({g.report_id, 0});
                it = out->input_bits.end() - 1;
            }
            bits = it->second;
            const uint32_t total = g.report_size * g.report_count;
            if (bits + total > kMaxReportBits) return fail(error, at, "input report longer than 4096 bytes");
            if (!constant && g.report_size > 0) {
                HidField f;
                f.report_id = g.report_id;
                f.bit_size = g.report_size;
                f.logical_min = g.logical_min;
                f.logical_max = (g.logical_min >= 0 && g.logical_max < g.logical_min)
                                    ? int32_t(std::min<uint32_t>(g.logical_max_unsigned, INT32_MAX))
                                    : g.logical_max;
                f.variable = variable;
                f.relative = relative;
                f.collections = collections;
                f.unit_exponent = g.unit_exponent;
                f.unit = g.unit;
                std::vector<uint32_t> list;
                for (const auto& lu : l.usages) list.push_back(resolve(lu, g.usage_page));
                uint32_t umin = l.have_min ? resolve(l.usage_min, g.usage_page) : 0;
                uint32_t umax = l.have_max ? resolve(l.usage_max, g.usage_page) : umin;
                if (l.have_min && !l.usage_max.extended && l.usage_min.extended)
                    umax = (umin & 0xFFFF0000u) | (umax & 0xFFFF);
                if (umax < umin) return fail(error, at, "Usage Maximum below Usage Minimum");
                if (!variable) {
                    if (list.empty() && l.have_min) {
                        // 64-bit: 0..0xFFFFFFFF has 2^32 usages, which wraps to 0 in 32 bits (fuzz_hid).
                        if (uint64_t(umax) - umin + 1 > kMaxArrayUsages) return fail(error, at, "usage range too large");
                        for (uint64_t x = umin; x <= umax; ++x) list.push_back(uint32_t(x));
                    }
                    f.usages = list;
                }
                for (uint32_t k = 0; k < g.report_count; ++k) {
                    f.bit_offset = bits + k * g.report_size;
                    if (variable) {
                        if (!list.empty()) f.usage = list[std::min<size_t>(k, list.size() - 1)];
                        else if (l.have_min) f.usage = std::min(umin + k, umax);
                        else f.usage = 0;
                    }
                    if (out->inputs.size() >= kMaxInputFields)
                        return fail(error, at, "more than 4096 input fields");
                    usage_entries += f.usages.size();
                    if (usage_entries > kMaxUsageEntries)
                        return fail(error, at, "more than 65536 array usages in all");
                    out->inputs.push_back(f);
                }
            }
            it->second = bits + total;
            break;
        }
        case 9: case 11: break; // output, feature: they do not move input fields
        default: return fail(error, at, "unknown main item");
        }
        l.clear(); // local state lasts until the next main item
    }
    if (out->inputs.empty()) return fail(error, size, "no input fields");
    return true;
}

bool hid_field_value(const HidField& f, const uint8_t* payload, size_t size, int32_t* value) {
    if (f.bit_size == 0 || f.bit_size > 32) return false;
    if (size_t(f.bit_offset) + f.bit_size > size * 8) return false;
    uint64_t v = 0;
    for (uint32_t k = 0; k < f.bit_size; ++k) {
        const uint32_t bit = f.bit_offset + k;
        if (payload[bit / 8] & (1u << (bit % 8))) v |= uint64_t(1) << k;
    }
    if (f.logical_min < 0 && f.bit_size < 64 && (v >> (f.bit_size - 1)) & 1) v |= ~uint64_t(0) << f.bit_size;
    *value = int32_t(int64_t(v));
    return true;
}

const char* hid_knob_kind_name(HidKnobKind kind) {
    switch (kind) {
    case HidKnobKind::automatic: return "auto";
    case HidKnobKind::radial: return "radial";
    case HidKnobKind::consumer: return "consumer";
    case HidKnobKind::shuttle: return "shuttle";
    }
    return "?";
}

bool parse_hid_knob_kind(const std::string& text, HidKnobKind* out) {
    for (HidKnobKind k : {HidKnobKind::automatic, HidKnobKind::radial, HidKnobKind::consumer, HidKnobKind::shuttle})
        if (text == hid_knob_kind_name(k)) {
            *out = k;
            return true;
        }
    return false;
}

namespace {
constexpr uint32_t kDial = hid_usage(0x01, 0x37);
constexpr uint32_t kRadialController = hid_usage(0x01, 0x0E);
constexpr uint32_t kVolumeUp = hid_usage(0x0C, 0xE9);
constexpr uint32_t kVolumeDown = hid_usage(0x0C, 0xEA);
constexpr uint32_t kMute = hid_usage(0x0C, 0xE2);
constexpr uint32_t kPlayPause = hid_usage(0x0C, 0xCD);
constexpr uint32_t kButton1 = hid_usage(0x09, 0x01);

bool field_may_assert(const HidField& f, uint32_t usage) {
    if (f.variable) return f.usage == usage;
    return std::find(f.usages.begin(), f.usages.end(), usage) != f.usages.end();
}
} // namespace

bool HidKnobDecoder::configure(const HidReportLayout& layout, HidKnobKind kind, int per_detent, std::string* error) {
    layout_ = layout;
    dial_ = -1;
    int any_dial = -1;
    bool has_inc = false, has_dec = false;
    for (size_t k = 0; k < layout_.inputs.size(); ++k) {
        const HidField& f = layout_.inputs[k];
        if (f.variable && f.usage == kDial) {
            const bool radial = std::find(f.collections.begin(), f.collections.end(), kRadialController) != f.collections.end();
            if (radial && dial_ < 0) dial_ = int(k);
            if (any_dial < 0) any_dial = int(k);
        }
        has_inc = has_inc || field_may_assert(f, kVolumeUp);
        has_dec = has_dec || field_may_assert(f, kVolumeDown);
    }
    if (dial_ < 0) dial_ = any_dial;
    if (kind == HidKnobKind::shuttle && dial_ < 0 && !layout.inputs.empty()) {
        // The descriptor does not name the jog (e.g. vendor-defined usages): fall back to the
        // ShuttleXpress's documented 5-byte report.
        HidReportLayout documented;
        const std::vector<uint8_t> d = builtin_hid_descriptor(HidKnobKind::shuttle);
        std::string ignored;
        if (!parse_hid_descriptor(d.data(), d.size(), &documented, &ignored)) return false;
        return configure(documented, kind, per_detent, error);
    }
    if (kind == HidKnobKind::automatic) {
        if (dial_ >= 0) kind = HidKnobKind::radial;
        else if (has_inc || has_dec) kind = HidKnobKind::consumer;
    }
    kind_ = kind;
    press_usages_.clear();
    any_button_presses_ = false;
    dial_is_counter_ = false;
    switch (kind) {
    case HidKnobKind::automatic:
        if (error) *error = "hid descriptor has no Dial (0x01:0x37) and no Volume Increment/Decrement (0x0C:0xE9/0xEA) input";
        return false;
    case HidKnobKind::radial:
    case HidKnobKind::shuttle: {
        if (dial_ < 0) {
            if (error) *error = std::string("hid descriptor has no Dial (0x01:0x37) input for a ") + hid_knob_kind_name(kind) + " knob";
            return false;
        }
        const HidField& d = layout_.inputs[size_t(dial_)];
        if (kind == HidKnobKind::shuttle) {
            // The ShuttleXpress jog byte is a position counter that wraps, whatever its flags say.
            dial_is_counter_ = true;
            counter_range_ = d.relative || d.logical_min < 0 ? (int64_t(1) << std::min<uint32_t>(d.bit_size, 31))
                                                              : int64_t(d.logical_max) - d.logical_min + 1;
            any_button_presses_ = true;
        } else {
            dial_is_counter_ = !d.relative;
            counter_range_ = int64_t(d.logical_max) - d.logical_min + 1;
            press_usages_.push_back(kButton1);
        }
        // A counter of fewer than 2 values cannot move (and a range of 0 would divide by zero).
        if (dial_is_counter_ && counter_range_ < 2) {
            if (error)
                *error = "hid descriptor: the Dial's logical range " + std::to_string(d.logical_min) + ".." +
                         std::to_string(d.logical_max) + " is too small for a position counter";
            return false;
        }
        int auto_units = 1;
        if (kind == HidKnobKind::radial && !dial_is_counter_ && d.logical_max >= 3600) auto_units = 100;
        per_detent_ = per_detent > 0 ? per_detent : auto_units;
        break;
    }
    case HidKnobKind::consumer:
        if (!has_inc || !has_dec) {
            if (error) *error = "hid descriptor lacks Volume Increment or Decrement (0x0C:0xE9/0xEA)";
            return false;
        }
        press_usages_ = {kMute, kPlayPause};
        dial_ = -1;
        per_detent_ = 1;
        break;
    }
    reset();
    return true;
}

void HidKnobDecoder::reset() {
    have_counter_ = false;
    accum_ = 0;
    inc_down_ = dec_down_ = false;
    pressed_ = false;
}

bool HidKnobDecoder::decode(const uint8_t* report, size_t size, int64_t t_ns, std::vector<InputEvent>* out) {
    uint8_t id = 0;
    const uint8_t* payload = report;
    size_t payload_size = size;
    if (layout_.uses_report_ids) {
        if (size < 1) {
            ++counters_.reports_rejected;
            return false;
        }
        id = report[0];
        ++payload;
        --payload_size;
    }
    const uint32_t bits = layout_.bits_for(id);
    if (bits == 0 || payload_size * 8 < bits) {
        ++counters_.reports_rejected;
        return false;
    }
    bool inc = false, dec = false, press = false;
    bool have_dial = false;
    int32_t dial_value = 0;
    for (size_t k = 0; k < layout_.inputs.size(); ++k) {
        const HidField& f = layout_.inputs[k];
        if (f.report_id != id) continue;
        int32_t v = 0;
        if (!hid_field_value(f, payload, payload_size, &v)) continue;
        if (int(k) == dial_) {
            have_dial = true;
            dial_value = v;
            continue;
        }
        uint32_t asserted = 0;
        if (f.variable) {
            if (v != 0) asserted = f.usage;
        } else if (v >= f.logical_min && v <= f.logical_max) {
            const size_t index = size_t(int64_t(v) - f.logical_min);
            if (index < f.usages.size()) asserted = f.usages[index];
        }
        if (asserted == 0) continue;
        if (asserted == kVolumeUp) inc = true;
        else if (asserted == kVolumeDown) dec = true;
        if ((any_button_presses_ && (asserted >> 16) == 0x09) ||
            std::find(press_usages_.begin(), press_usages_.end(), asserted) != press_usages_.end())
            press = true;
    }
    int detents = 0;
    if (kind_ == HidKnobKind::consumer) {
        if (inc && !inc_down_) ++detents;
        if (dec && !dec_down_) --detents;
        inc_down_ = inc;
        dec_down_ = dec;
    } else if (have_dial) {
        int64_t delta = dial_value;
        if (dial_is_counter_) {
            if (!have_counter_) {
                delta = 0; // first report after (re)connect: only a baseline
                have_counter_ = true;
            } else {
                const int64_t range = counter_range_;
                delta = (int64_t(dial_value) - last_counter_) % range;
                if (delta < 0) delta += range;
                if (delta >= range / 2) delta -= range; // the shorter way round the wrap
            }
            last_counter_ = dial_value;
        }
        accum_ += delta;
        detents = int(accum_ / per_detent_);
        accum_ -= int64_t(detents) * per_detent_;
    }
    if (detents != 0) out->push_back({InputEventType::rotate, detents, t_ns});
    pressed_ = press;
    return true;
}

std::string HidKnobDecoder::describe() const {
    std::string s = std::string(hid_knob_kind_name(kind_));
    if (dial_ >= 0) {
        const HidField& d = layout_.inputs[size_t(dial_)];
        char buf[160];
        std::snprintf(buf, sizeof buf, " dial: report %u bit %u size %u %s [%d..%d], %d units/detent", d.report_id,
                      d.bit_offset, d.bit_size, dial_is_counter_ ? "wrapping counter" : "relative",
                      d.logical_min, d.logical_max, per_detent_);
        s += buf;
    }
    return s;
}

std::vector<uint8_t> builtin_hid_descriptor(HidKnobKind kind) {
    const char* hex = "";
    switch (kind) {
    case HidKnobKind::radial:
        hex = "05 01 09 0E A1 01 85 01 05 0D 09 21 A1 02 15 00 25 01 75 01 95 01 A1 00 05 09 09 01 81 02 05 0D "
              "09 33 81 02 95 06 81 03 A1 02 05 01 09 37 16 01 80 26 FF 7F 75 10 95 01 81 06 35 00 46 10 0E 15 "
              "00 26 10 0E 09 48 B1 02 45 00 C0 55 0E 65 11 46 00 00 26 00 00 09 30 81 42 09 31 46 00 00 26 00 "
              "00 81 42 05 0D 09 48 15 3A 25 3A 75 08 55 0F 35 3A 45 3A 81 03 55 00 65 00 35 00 45 00 05 0E 09 "
              "01 A1 02 15 00 26 FF 00 09 24 B1 42 09 24 91 42 15 01 25 07 09 20 B1 42 09 21 91 42 25 0A 09 28 "
              "B1 42 75 10 26 D0 07 09 25 B1 42 09 25 91 42 85 02 75 20 17 37 00 01 00 27 37 00 01 00 09 22 B1 "
              "02 09 11 A1 02 05 0A 95 03 09 03 09 04 09 05 75 08 15 00 25 FF B1 02 C0 05 0E 09 10 A1 02 05 0A "
              "95 01 15 03 25 03 36 03 10 46 03 10 09 03 B1 02 15 04 25 04 36 04 10 46 04 10 09 04 B1 02 15 05 "
              "25 05 36 04 10 46 04 10 09 05 B1 02 35 00 45 00 C0 C0 C0 C0 C0";
        break;
    case HidKnobKind::consumer:
        hex = "05 0C 09 01 A1 01 85 02 15 00 25 01 75 01 95 04 09 E9 09 EA 09 E2 09 CD 81 02 95 04 81 03 C0";
        break;
    case HidKnobKind::shuttle:
        hex = "05 0C 09 01 A1 01 05 01 09 38 15 F9 25 07 75 08 95 01 81 06 09 37 15 00 26 FF 00 81 06 "
              "95 01 81 03 05 09 19 01 29 0D 15 00 25 01 75 01 95 0D 81 02 95 03 81 03 C0";
        break;
    case HidKnobKind::automatic: return {};
    }
    std::vector<uint8_t> bytes;
    std::string ignored;
    parse_hex_bytes(hex, &bytes, &ignored);
    return bytes;
}

bool parse_hex_bytes(const std::string& text, std::vector<uint8_t>* out, std::string* error) {
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == ',')) ++i;
        if (i >= text.size()) break;
        size_t j = i;
        while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != ',') ++j;
        std::string tok = text.substr(i, j - i);
        if (tok.size() > 2 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X')) tok = tok.substr(2);
        char* end = nullptr;
        const unsigned long v = std::strtoul(tok.c_str(), &end, 16);
        if (tok.empty() || tok.size() > 2 || *end != '\0' || v > 0xFF) {
            if (error) *error = "bad hex byte '" + text.substr(i, j - i) + "'";
            return false;
        }
        out->push_back(uint8_t(v));
        i = j;
    }
    return true;
}

} // namespace pl
