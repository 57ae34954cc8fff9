// exr_header_check.h: a bounds check of an OpenEXR file's header attributes, run before the
// file reaches OpenEXR (which trusts the sizes the file declares; see the .cpp).
#pragma once
#include <cstdint>
#include <string>

namespace pl {

// True when `path` is not an OpenEXR file, or when every header attribute it declares fits in
// its `file_size` bytes. Otherwise false with `why` (without the file name; it quotes attribute
// names as the file spells them, so the caller makes it one line).
bool exr_headers_fit(const std::string& path, int64_t file_size, std::string* why);

} // namespace pl
