// hwsim_kms_probe.cpp: what the DRM device shows, for the hwsim KMS tests (docs/hwsim.md).
//   hwsim_kms_probe [--device /dev/dri/card0] state      one line per CRTC (framebuffer, mode) and
//                                                       per connector (status, modes)
//   hwsim_kms_probe [--device ...] hold FILE            keeps the device open (not master) until
//                                                       FILE exists: the kernel then cannot
//                                                       restore the console on the last close, so
//                                                       only the player's own restore can
// The console test compares the CRTC lines before and after a player ran.
#include <fcntl.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

void print_state(int fd) {
    drmModeRes* res = drmModeGetResources(fd);
    if (!res) {
        std::fprintf(stderr, "hwsim_kms_probe: drmModeGetResources: %s\n", std::strerror(errno));
        return;
    }
    for (int i = 0; i < res->count_crtcs; ++i) {
        drmModeCrtc* c = drmModeGetCrtc(fd, res->crtcs[i]);
        if (!c) continue;
        if (c->mode_valid)
            std::printf("crtc %u fb=%u mode=%ux%u@%u\n", c->crtc_id, c->buffer_id, c->mode.hdisplay, c->mode.vdisplay,
                        c->mode.vrefresh);
        else
            std::printf("crtc %u fb=%u mode=none\n", c->crtc_id, c->buffer_id);
        drmModeFreeCrtc(c);
    }
    for (int i = 0; i < res->count_connectors; ++i) {
        drmModeConnector* c = drmModeGetConnectorCurrent(fd, res->connectors[i]);
        if (!c) continue;
        const char* type = drmModeGetConnectorTypeName(c->connector_type);
        std::printf("connector %s-%u %s modes=", type ? type : "?", c->connector_type_id,
                    c->connection == DRM_MODE_CONNECTED ? "connected" : "disconnected");
        for (int m = 0; m < c->count_modes; ++m)
            std::printf("%s%ux%u@%u", m ? "," : "", c->modes[m].hdisplay, c->modes[m].vdisplay, c->modes[m].vrefresh);
        std::printf("\n");
        drmModeFreeConnector(c);
    }
    drmModeFreeResources(res);
}

} // namespace

int main(int argc, char** argv) {
    std::string device = "/dev/dri/card0";
    int i = 1;
    if (i + 1 < argc && std::strcmp(argv[i], "--device") == 0) {
        device = argv[i + 1];
        i += 2;
    }
    if (i >= argc) {
        std::fprintf(stderr, "usage: hwsim_kms_probe [--device DEV] state | hold FILE\n");
        return 2;
    }
    const int fd = open(device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        std::fprintf(stderr, "hwsim_kms_probe: %s: %s\n", device.c_str(), std::strerror(errno));
        return 1;
    }
    const std::string command = argv[i];
    if (command == "state") {
        print_state(fd);
    } else if (command == "hold" && i + 1 < argc) {
        // The first opener of a device is its master: give that up, the player needs it.
        if (drmIsMaster(fd) && drmDropMaster(fd) != 0) {
            std::fprintf(stderr, "hwsim_kms_probe: drmDropMaster: %s\n", std::strerror(errno));
            return 1;
        }
        std::printf("holding %s\n", device.c_str());
        std::fflush(stdout);
        while (access(argv[i + 1], F_OK) != 0) usleep(50'000);
    } else {
        std::fprintf(stderr, "hwsim_kms_probe: unknown command '%s'\n", command.c_str());
        return 2;
    }
    close(fd);
    return 0;
}
