// drm_list.cpp: DRM cards, connectors and modes from sysfs (see drm_list.h). No libdrm: sysfs has
// every connector's status and mode list, and the master check is two stable ioctls.
#include "display/drm_list.h"
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pl {
namespace fs = std::filesystem;
namespace {

// drm.h's DRM_IOCTL_SET_MASTER / DROP_MASTER (stable kernel ABI; libdrm's headers are not
// needed for two numbers).
constexpr unsigned long kDrmSetMaster = _IO('d', 0x1e);
constexpr unsigned long kDrmDropMaster = _IO('d', 0x1f);

std::string read_trim(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    std::string t = s.str();
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    return t;
}

bool is_card(const std::string& n) {
    return n.size() > 4 && n.compare(0, 4, "card") == 0 &&
           std::all_of(n.begin() + 4, n.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

} // namespace

std::vector<std::string> DrmCardInfo::config_lines() const {
    std::vector<std::string> out = {"[display]", "backend = \"kms\"",
                                    "drm_device = \"" + (by_path.empty() ? node : by_path.front()) + "\""};
    for (const DrmConnectorInfo& c : connectors)
        if (c.status == "connected") {
            out.push_back("drm_connector = \"" + c.name + "\"");
            if (!c.modes.empty()) out.push_back("drm_mode = \"" + c.modes.front() + "\"");
            break;
        }
    return out;
}

std::vector<DrmCardInfo> list_drm_cards(const std::string& root,
                                        const std::function<std::string(const std::string&)>& access) {
    std::vector<std::pair<int, std::string>> cards;
    const fs::path cls = fs::path(root) / "sys/class/drm";
    std::error_code ec;
    for (fs::directory_iterator it(cls, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string n = it->path().filename().string();
        if (is_card(n)) cards.push_back({static_cast<int>(std::strtol(n.c_str() + 4, nullptr, 10)), n});
    }
    std::sort(cards.begin(), cards.end());
    std::vector<DrmCardInfo> out;
    for (const auto& [num, card] : cards) {
        DrmCardInfo c;
        c.node = "/dev/dri/" + card;
        std::error_code e2;
        const fs::path drv = fs::read_symlink(cls / card / "device/driver", e2);
        if (!e2) c.driver = drv.filename().string();
        for (fs::directory_iterator it(fs::path(root) / "dev/dri/by-path", e2), end; !e2 && it != end; it.increment(e2)) {
            std::error_code e3;
            const fs::path target = fs::read_symlink(it->path(), e3);
            if (!e3 && target.filename() == card) c.by_path.push_back("/dev/dri/by-path/" + it->path().filename().string());
        }
        std::sort(c.by_path.begin(), c.by_path.end());
        const std::string prefix = card + "-";
        for (fs::directory_iterator it(cls, e2), end; !e2 && it != end; it.increment(e2)) {
            const std::string n = it->path().filename().string();
            if (n.compare(0, prefix.size(), prefix) != 0) continue;
            DrmConnectorInfo k;
            k.name = n.substr(prefix.size());
            k.status = read_trim(it->path() / "status");
            std::istringstream modes(read_trim(it->path() / "modes"));
            for (std::string m; std::getline(modes, m);)
                if (!m.empty() && std::find(k.modes.begin(), k.modes.end(), m) == k.modes.end()) k.modes.push_back(m);
            c.connectors.push_back(k);
        }
        std::sort(c.connectors.begin(), c.connectors.end(),
                  [](const DrmConnectorInfo& a, const DrmConnectorInfo& b) { return a.name < b.name; });
        if (access) c.access = access((fs::path(root) / "dev/dri" / card).string());
        out.push_back(c);
    }
    return out;
}

std::string drm_access(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        if (errno == EACCES || errno == EPERM)
            return "permission denied (join group 'video' or 'render', or see docs/kiosk.md)";
        return std::string("cannot open: ") + std::strerror(errno);
    }
    std::string why;
    // The first opener of a card with no master becomes master; setting it again is then a no-op.
    // Another master (a desktop, another player) makes it fail with EBUSY.
    if (::ioctl(fd, kDrmSetMaster, 0) != 0 && errno == EBUSY)
        why = "in use (another program is its DRM master: a desktop or another player)";
    else
        ::ioctl(fd, kDrmDropMaster, 0);
    ::close(fd);
    return why;
}

} // namespace pl
