// kms_modeset_drm.cpp: atomic modesetting with a legacy fallback (see kms_modeset_drm.h).
#include "display/kms_modeset_drm.h"

#include <drm_fourcc.h>
#include <xf86drm.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "base/log.h"

namespace pl {

namespace {

struct PropertyValue {
    NamedProperty property;
    uint64_t value = 0;
};

std::vector<PropertyValue> read_properties(int fd, uint32_t object_id, uint32_t object_type) {
    std::vector<PropertyValue> out;
    drmModeObjectProperties* props = drmModeObjectGetProperties(fd, object_id, object_type);
    if (!props) return out;
    for (uint32_t i = 0; i < props->count_props; ++i) {
        if (drmModePropertyRes* p = drmModeGetProperty(fd, props->props[i])) {
            out.push_back({{p->name, p->prop_id}, props->prop_values[i]});
            drmModeFreeProperty(p);
        }
    }
    drmModeFreeObjectProperties(props);
    return out;
}

std::vector<NamedProperty> names_only(const std::vector<PropertyValue>& values) {
    std::vector<NamedProperty> out;
    for (const PropertyValue& v : values) out.push_back(v.property);
    return out;
}

std::vector<PlaneInfo> read_planes(int fd) {
    std::vector<PlaneInfo> out;
    drmModePlaneRes* res = drmModeGetPlaneResources(fd);
    if (!res) return out;
    for (uint32_t i = 0; i < res->count_planes; ++i) {
        drmModePlane* p = drmModeGetPlane(fd, res->planes[i]);
        if (!p) continue;
        PlaneInfo info;
        info.id = p->plane_id;
        info.possible_crtcs = p->possible_crtcs;
        info.formats.assign(p->formats, p->formats + p->count_formats);
        info.type = kDrmPlaneTypeOverlay;
        for (const PropertyValue& v : read_properties(fd, p->plane_id, DRM_MODE_OBJECT_PLANE))
            if (v.property.name == "type") info.type = static_cast<uint32_t>(v.value);
        out.push_back(std::move(info));
        drmModeFreePlane(p);
    }
    drmModeFreePlaneResources(res);
    return out;
}

// Finds every property the atomic path needs; false (and the legacy path) if one is missing.
bool find_atomic_properties(KmsOutput* out) {
    auto conn = names_only(read_properties(out->fd, out->connector_id, DRM_MODE_OBJECT_CONNECTOR));
    auto crtc = names_only(read_properties(out->fd, out->crtc_id, DRM_MODE_OBJECT_CRTC));
    auto plane = names_only(read_properties(out->fd, out->plane_id, DRM_MODE_OBJECT_PLANE));
    out->connector_prop.crtc_id = find_property_id(conn, "CRTC_ID");
    out->crtc_prop.mode_id = find_property_id(crtc, "MODE_ID");
    out->crtc_prop.active = find_property_id(crtc, "ACTIVE");
    auto& pp = out->plane_prop;
    pp.fb_id = find_property_id(plane, "FB_ID");
    pp.crtc_id = find_property_id(plane, "CRTC_ID");
    pp.src_x = find_property_id(plane, "SRC_X");
    pp.src_y = find_property_id(plane, "SRC_Y");
    pp.src_w = find_property_id(plane, "SRC_W");
    pp.src_h = find_property_id(plane, "SRC_H");
    pp.crtc_x = find_property_id(plane, "CRTC_X");
    pp.crtc_y = find_property_id(plane, "CRTC_Y");
    pp.crtc_w = find_property_id(plane, "CRTC_W");
    pp.crtc_h = find_property_id(plane, "CRTC_H");
    const uint32_t all[] = {out->connector_prop.crtc_id, out->crtc_prop.mode_id, out->crtc_prop.active,
                            pp.fb_id, pp.crtc_id, pp.src_x, pp.src_y, pp.src_w, pp.src_h,
                            pp.crtc_x, pp.crtc_y, pp.crtc_w, pp.crtc_h};
    for (uint32_t id : all)
        if (id == 0) return false;
    return true;
}

int atomic_modeset(KmsOutput* out, uint32_t fb_id, uint32_t width, uint32_t height, uint32_t flags) {
    drmModeAtomicReq* req = drmModeAtomicAlloc();
    if (!req) return ENOMEM;
    const auto& pp = out->plane_prop;
    drmModeAtomicAddProperty(req, out->connector_id, out->connector_prop.crtc_id, out->crtc_id);
    drmModeAtomicAddProperty(req, out->crtc_id, out->crtc_prop.mode_id, out->mode_blob);
    drmModeAtomicAddProperty(req, out->crtc_id, out->crtc_prop.active, 1);
    drmModeAtomicAddProperty(req, out->plane_id, pp.fb_id, fb_id);
    drmModeAtomicAddProperty(req, out->plane_id, pp.crtc_id, out->crtc_id);
    drmModeAtomicAddProperty(req, out->plane_id, pp.src_x, 0);
    drmModeAtomicAddProperty(req, out->plane_id, pp.src_y, 0);
    drmModeAtomicAddProperty(req, out->plane_id, pp.src_w, static_cast<uint64_t>(width) << 16); // 16.16
    drmModeAtomicAddProperty(req, out->plane_id, pp.src_h, static_cast<uint64_t>(height) << 16);
    drmModeAtomicAddProperty(req, out->plane_id, pp.crtc_x, 0);
    drmModeAtomicAddProperty(req, out->plane_id, pp.crtc_y, 0);
    drmModeAtomicAddProperty(req, out->plane_id, pp.crtc_w, out->mode.hdisplay);
    drmModeAtomicAddProperty(req, out->plane_id, pp.crtc_h, out->mode.vdisplay);
    int ret = drmModeAtomicCommit(out->fd, req, flags, nullptr);
    drmModeAtomicFree(req);
    return ret < 0 ? -ret : 0;
}

} // namespace

ModeInfo mode_info_from_drm(const drmModeModeInfo& mode) {
    ModeInfo m;
    m.width = mode.hdisplay;
    m.height = mode.vdisplay;
    m.clock_khz = mode.clock;
    m.htotal = mode.htotal;
    m.vtotal = mode.vtotal;
    m.vscan = mode.vscan;
    m.flags = mode.flags;
    m.type = mode.type;
    return m;
}

bool kms_read_connector(int fd, uint32_t connector_id, bool force_probe, ConnectorInfo* info,
                        std::vector<drmModeModeInfo>* raw_modes) {
    drmModeConnector* c = force_probe ? drmModeGetConnector(fd, connector_id) : drmModeGetConnectorCurrent(fd, connector_id);
    if (!c) return false;
    *info = {};
    info->id = c->connector_id;
    info->type = c->connector_type;
    info->type_id = c->connector_type_id;
    info->connected = c->connection == DRM_MODE_CONNECTED;
    info->encoder_id = c->encoder_id;
    info->encoder_ids.assign(c->encoders, c->encoders + c->count_encoders);
    raw_modes->assign(c->modes, c->modes + c->count_modes);
    for (const drmModeModeInfo& m : *raw_modes) info->modes.push_back(mode_info_from_drm(m));
    drmModeFreeConnector(c);
    return true;
}

bool kms_output_open(int fd, const std::string& connector, const ModeRequest& request, KmsOutput* out,
                     std::string* error) {
    out->fd = fd;
    drmModeRes* res = drmModeGetResources(fd);
    if (!res) {
        *error = std::string("drmModeGetResources: ") + std::strerror(errno) + " (not a KMS device?)";
        return false;
    }
    std::vector<ConnectorInfo> connectors;
    std::vector<std::vector<drmModeModeInfo>> raw;
    for (int i = 0; i < res->count_connectors; ++i) {
        ConnectorInfo info;
        std::vector<drmModeModeInfo> modes;
        if (!kms_read_connector(fd, res->connectors[i], true, &info, &modes)) continue;
        connectors.push_back(std::move(info));
        raw.push_back(std::move(modes));
    }
    std::vector<EncoderInfo> encoders;
    for (int i = 0; i < res->count_encoders; ++i) {
        if (drmModeEncoder* e = drmModeGetEncoder(fd, res->encoders[i])) {
            encoders.push_back({e->encoder_id, e->crtc_id, e->possible_crtcs});
            drmModeFreeEncoder(e);
        }
    }
    std::vector<uint32_t> crtcs(res->crtcs, res->crtcs + res->count_crtcs);
    drmModeFreeResources(res);

    size_t ci = 0, mi = 0;
    if (!choose_connector(connectors, connector, &ci, error)) return false;
    const ConnectorInfo& chosen = connectors[ci];
    out->connector_id = chosen.id;
    out->connector_name = connector_name(chosen.type, chosen.type_id);
    if (!choose_mode(chosen.modes, request, &mi, error)) {
        *error = out->connector_name + ": " + *error;
        return false;
    }
    out->mode = raw[ci][mi];
    if (!choose_crtc(chosen, encoders, crtcs, &out->crtc_id, &out->crtc_index, error)) return false;
    out->saved_crtc = drmModeGetCrtc(fd, out->crtc_id);

    const char* force_legacy = std::getenv("PANOLIGHT_KMS_LEGACY");
    if (force_legacy && std::strcmp(force_legacy, "1") == 0) {
        PL_INFO("kms: PANOLIGHT_KMS_LEGACY=1, using legacy modesetting");
    } else if (drmSetClientCap(fd, DRM_CLIENT_CAP_UNIVERSAL_PLANES, 1) == 0 &&
               drmSetClientCap(fd, DRM_CLIENT_CAP_ATOMIC, 1) == 0) {
        std::string why;
        if (choose_primary_plane(read_planes(fd), out->crtc_index, DRM_FORMAT_XRGB8888, &out->plane_id, &why) &&
            find_atomic_properties(out)) {
            out->atomic = true;
        } else {
            PL_INFO("kms: atomic modesetting unusable (%s), using legacy", why.empty() ? "a property is missing" : why.c_str());
        }
    } else {
        PL_INFO("kms: the driver has no atomic modesetting, using legacy");
    }
    PL_INFO("kms: %s, %s, CRTC %u, %s", out->connector_name.c_str(), describe_mode(mode_info_from_drm(out->mode)).c_str(),
            out->crtc_id, out->atomic ? "atomic" : "legacy");
    return true;
}

void kms_output_set_mode(KmsOutput* out, const drmModeModeInfo& mode) {
    out->mode = mode;
    out->mode_changed = true;
}

bool kms_output_modeset(KmsOutput* out, uint32_t fb_id, uint32_t width, uint32_t height, std::string* error) {
    out->screen_touched = true;
    if (out->atomic) {
        if (out->mode_changed || out->mode_blob == 0) {
            if (out->mode_blob) drmModeDestroyPropertyBlob(out->fd, out->mode_blob);
            out->mode_blob = 0;
            if (drmModeCreatePropertyBlob(out->fd, &out->mode, sizeof out->mode, &out->mode_blob) != 0) {
                PL_WARN("kms: drmModeCreatePropertyBlob: %s, trying legacy", std::strerror(errno));
                out->atomic = false;
            }
        }
    }
    if (out->atomic) {
        int err = atomic_modeset(out, fb_id, width, height, DRM_MODE_ATOMIC_TEST_ONLY | DRM_MODE_ATOMIC_ALLOW_MODESET);
        if (err == 0) err = atomic_modeset(out, fb_id, width, height, DRM_MODE_ATOMIC_ALLOW_MODESET);
        if (err == 0) {
            out->mode_changed = false;
            return true;
        }
        // The driver refused our atomic state: from here on, legacy for this run.
        PL_WARN("kms: atomic modeset on %s failed (%s), falling back to legacy", out->connector_name.c_str(),
                std::strerror(err));
        out->atomic = false;
    }
    int ret = drmModeSetCrtc(out->fd, out->crtc_id, fb_id, 0, 0, &out->connector_id, 1, &out->mode);
    if (ret != 0) {
        *error = "drmModeSetCrtc on " + out->connector_name + ": " + std::strerror(-ret);
        return false;
    }
    out->mode_changed = false;
    return true;
}

int kms_output_queue_flip(KmsOutput* out, uint32_t fb_id, void* user_data) {
    if (out->atomic) {
        drmModeAtomicReq* req = drmModeAtomicAlloc();
        if (!req) return ENOMEM;
        drmModeAtomicAddProperty(req, out->plane_id, out->plane_prop.fb_id, fb_id);
        drmModeAtomicAddProperty(req, out->plane_id, out->plane_prop.crtc_id, out->crtc_id);
        int ret = drmModeAtomicCommit(out->fd, req, DRM_MODE_ATOMIC_NONBLOCK | DRM_MODE_PAGE_FLIP_EVENT, user_data);
        drmModeAtomicFree(req);
        return ret < 0 ? -ret : 0;
    }
    int ret = drmModePageFlip(out->fd, out->crtc_id, fb_id, DRM_MODE_PAGE_FLIP_EVENT, user_data);
    return ret < 0 ? -ret : 0;
}

void kms_output_close(KmsOutput* out) {
    if (out->fd >= 0 && out->saved_crtc && out->screen_touched) {
        const drmModeCrtc* s = out->saved_crtc;
        // The legacy call works with the atomic cap set too, and restores fbcon's framebuffer.
        if (s->mode_valid && s->buffer_id)
            drmModeSetCrtc(out->fd, s->crtc_id, s->buffer_id, s->x, s->y, &out->connector_id, 1,
                           const_cast<drmModeModeInfo*>(&s->mode));
        else
            drmModeSetCrtc(out->fd, s->crtc_id, 0, 0, 0, nullptr, 0, nullptr);
    }
    if (out->saved_crtc) drmModeFreeCrtc(out->saved_crtc);
    out->saved_crtc = nullptr;
    if (out->fd >= 0 && out->mode_blob) drmModeDestroyPropertyBlob(out->fd, out->mode_blob);
    out->mode_blob = 0;
}

} // namespace pl
