// peer_page.js: what both kiosk pages (page.html: Pannellum, marzipano.html: Marzipano) hand to
// peer.mjs, so that the two viewers are measured by the same code: the clock, the query, window.peer,
// window.peerLoaded() (a viewer's "image drawn" moment) and window.peerGlInfo(). Each page adds
// only its viewer and its window.peerRotate().
'use strict';

// Epoch milliseconds, the same clock as the driver's performance.timeOrigin + performance.now().
function epochMs() { return performance.timeOrigin + performance.now(); }

// The page's query (?hfov=, ?vfov=, ?width=), for the viewer the page sets up.
const params = new URLSearchParams(location.search);

window.peer = { script_at: epochMs(), load_at: null, first_frame_at: null, error: null };

// The viewer says its image is drawn (once): stamp it. The first frame after that reaches the
// compositor by the second animation frame.
window.peerLoaded = function () {
  if (window.peer.load_at !== null) return;
  window.peer.load_at = epochMs();
  requestAnimationFrame(() => requestAnimationFrame(() => { window.peer.first_frame_at = epochMs(); }));
};

// Which GL the page gets: a small separate canvas asks WEBGL_debug_renderer_info; the panorama's
// canvas goes through the same GPU process.
window.peerGlInfo = function () {
  const gl = document.createElement('canvas').getContext('webgl');
  if (!gl) return { renderer: 'no WebGL', vendor: '', version: '' };
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    renderer: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    vendor: ext ? gl.getParameter(ext.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR),
    version: gl.getParameter(gl.VERSION),
    max_texture_size: gl.getParameter(gl.MAX_TEXTURE_SIZE),
  };
};
