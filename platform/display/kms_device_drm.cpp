// kms_device_drm.cpp: probes the real DRM devices for choose_drm_device() (kms_device.h).
#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "kms/kms_device.h"

namespace pl {

namespace {

// The same shape as udev's ID_PATH ("platform-gpu", "pci-0000:01:00.0"), so the order matches
// /dev/dri/by-path/ and never depends on probe order.
std::string bus_path(const drmDevice& d) {
    char buf[64];
    switch (d.bustype) {
    case DRM_BUS_PCI:
        std::snprintf(buf, sizeof buf, "pci-%04x:%02x:%02x.%u", d.businfo.pci->domain, d.businfo.pci->bus,
                      d.businfo.pci->dev, static_cast<unsigned>(d.businfo.pci->func));
        return buf;
    case DRM_BUS_USB:
        std::snprintf(buf, sizeof buf, "usb-%03u:%03u", d.businfo.usb->bus, d.businfo.usb->dev);
        return buf;
    case DRM_BUS_PLATFORM: {
        // OF full name "/soc/gpu" -> "platform-gpu" (the last path element).
        const char* full = d.businfo.platform->fullname;
        const char* last = std::strrchr(full, '/');
        return std::string("platform-") + (last ? last + 1 : full);
    }
    case DRM_BUS_HOST1X: {
        const char* full = d.businfo.host1x->fullname;
        const char* last = std::strrchr(full, '/');
        return std::string("host1x-") + (last ? last + 1 : full);
    }
    default:
        return {};
    }
}

void probe_kms(const char* node, DrmDeviceInfo* info) {
    int fd = open(node, O_RDWR | O_CLOEXEC);
    if (fd < 0) return;
    if (drmModeRes* res = drmModeGetResources(fd)) {
        info->has_kms = res->count_crtcs > 0 && res->count_connectors > 0;
        for (int i = 0; i < res->count_connectors; ++i) {
            // GetConnector (not ...Current): a fresh probe, the first one after boot may not have run.
            if (drmModeConnector* c = drmModeGetConnector(fd, res->connectors[i])) {
                if (c->connection == DRM_MODE_CONNECTED && c->count_modes > 0) ++info->connected_connectors;
                drmModeFreeConnector(c);
            }
        }
        drmModeFreeResources(res);
    }
    close(fd);
}

void add_aliases(std::vector<DrmDeviceInfo>* devices) {
    const char* dir_name = "/dev/dri/by-path";
    DIR* dir = opendir(dir_name);
    if (!dir) return;
    while (dirent* e = readdir(dir)) {
        if (e->d_name[0] == '.') continue;
        std::string link = std::string(dir_name) + "/" + e->d_name;
        char target[PATH_MAX];
        if (!realpath(link.c_str(), target)) continue;
        for (DrmDeviceInfo& d : *devices)
            if (d.node == target) d.aliases.push_back(link);
    }
    closedir(dir);
}

} // namespace

std::vector<DrmDeviceInfo> probe_drm_devices(std::string* error) {
    std::vector<DrmDeviceInfo> out;
    drmDevicePtr devices[64];
    int count = drmGetDevices2(0, devices, 64);
    if (count == -ENOENT) return out; // no /dev/dri at all: "no DRM devices found"
    if (count < 0) {
        if (error) *error = std::string("drmGetDevices2: ") + std::strerror(-count);
        return out;
    }
    for (int i = 0; i < count; ++i) {
        const drmDevice& d = *devices[i];
        if (!(d.available_nodes & (1 << DRM_NODE_PRIMARY))) continue; // render-only node
        DrmDeviceInfo info;
        info.node = d.nodes[DRM_NODE_PRIMARY];
        info.bus_path = bus_path(d);
        probe_kms(info.node.c_str(), &info);
        out.push_back(std::move(info));
    }
    drmFreeDevices(devices, count);
    add_aliases(&out);
    return out;
}

} // namespace pl
