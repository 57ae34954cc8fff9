// exr_header_check.cpp: walks an OpenEXR file's header attributes before OpenImageIO opens it.
//
// Why: OpenEXR 3.1 (Debian 12) allocates and clears each attribute at the size the file
// declares before it checks that the file holds that many bytes. A 783-byte file that declares
// a 1.8 GB string attribute makes it allocate 1.8 GB (fuzz_image found it: 30 s under ASan; on a
// 1 GB kiosk, the OOM killer). The layout is the published one (openexr.com, "OpenEXR File
// Layout"): magic 76 2f 31 01, a version word whose bit 12 marks a multi-part file, then per
// part a list of attributes (name NUL, type NUL, int32 size, value), ended by a NUL byte; a
// multi-part file ends its list of headers with one more NUL.
#include "render/exr_header_check.h"
#include <cstdio>
#include <cstring>
#include <memory>

namespace pl {
namespace {

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};

// Reads a NUL-terminated name of at most `max` characters. False at EOF or when too long.
bool read_name(FILE* f, std::string* out, size_t max) {
    out->clear();
    for (;;) {
        const int c = std::fgetc(f);
        if (c == EOF) return false;
        if (c == 0) return true;
        if (out->size() >= max) return false;
        out->push_back(static_cast<char>(c));
    }
}

} // namespace

bool exr_headers_fit(const std::string& path, int64_t file_size, std::string* why) {
    std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        *why = "cannot open";
        return false;
    }
    unsigned char head[8];
    if (std::fread(head, 1, 8, f.get()) != 8) {
        *why = "truncated OpenEXR header";
        return false;
    }
    if (std::memcmp(head, "\x76\x2f\x31\x01", 4) != 0) return true; // not EXR: nothing to check
    const uint32_t version = uint32_t(head[4]) | uint32_t(head[5]) << 8 | uint32_t(head[6]) << 16 |
                             uint32_t(head[7]) << 24;
    const bool multipart = (version & 0x1000u) != 0;
    const size_t max_name = (version & 0x400u) ? 255 : 31; // bit 10: long names
    int64_t at = 8;
    std::string name, type;
    for (int part = 0;; ++part) {
        const int first = std::fgetc(f.get());
        if (first == EOF) {
            *why = "truncated OpenEXR header";
            return false;
        }
        if (first == 0) { // end of a header; in a multi-part file an empty header ends the list
            if (!multipart || part > 0) return true;
            *why = "OpenEXR multi-part file with no part";
            return false;
        }
        std::ungetc(first, f.get());
        for (;;) {
            const int c = std::fgetc(f.get());
            if (c == EOF) {
                *why = "truncated OpenEXR header";
                return false;
            }
            if (c == 0) break; // this part's header ends
            std::ungetc(c, f.get());
            if (!read_name(f.get(), &name, max_name) || !read_name(f.get(), &type, max_name)) {
                *why = "bad OpenEXR attribute name or type near byte " + std::to_string(at);
                return false;
            }
            unsigned char s[4];
            if (std::fread(s, 1, 4, f.get()) != 4) {
                *why = "truncated OpenEXR attribute '" + name + "'";
                return false;
            }
            const int32_t size = int32_t(uint32_t(s[0]) | uint32_t(s[1]) << 8 | uint32_t(s[2]) << 16 |
                                         uint32_t(s[3]) << 24);
            at += int64_t(name.size() + type.size()) + 2 + 4;
            if (size < 0 || at + size > file_size) {
                *why = "OpenEXR attribute '" + name + "' declares " + std::to_string(size) + " bytes at byte " +
                       std::to_string(at) + " of a " + std::to_string(file_size) + "-byte file";
                return false;
            }
            if (std::fseek(f.get(), size, SEEK_CUR) != 0) {
                *why = "truncated OpenEXR attribute '" + name + "'";
                return false;
            }
            at += size;
        }
        at += 1;
        if (!multipart) return true;
    }
}

} // namespace pl
