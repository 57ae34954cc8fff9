#!/usr/bin/env python3
"""qmp_helper.py WORK: the host side of run-guest.sh --qmp. Connects to QEMU's QMP socket
WORK/qmp.sock and serves the guest's requests until QEMU goes away: the guest (guest-lib.sh:
hwsim_qmp) writes one QMP command as JSON into WORK/hwsim-host-req.ID (renamed into place, so it
is complete), this sends it and writes QEMU's answer into WORK/hwsim-host-rep.ID. The work folder
is shared with the guest (virtio-9p), so the request and the answer cross over as files. A
screendump taken this way happens while the guest's job waits for the answer (it has stopped the
player first), so what is captured is known.
"""
import json
import os
import socket
import sys
import time


def connect(path, deadline):
    while time.monotonic() < deadline:
        if os.path.exists(path):
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                s.connect(path)
                return s
            except OSError:
                s.close()
        time.sleep(0.05)
    return None


def read_reply(f):
    """The next line that answers a command (skips asynchronous events)."""
    while True:
        line = f.readline()
        if not line:
            return None
        msg = json.loads(line)
        if "return" in msg or "error" in msg:
            return msg


def main():
    work = sys.argv[1]
    s = connect(os.path.join(work, "qmp.sock"), time.monotonic() + 60)
    if s is None:
        print("qmp_helper: no QMP socket within 60 s", file=sys.stderr)
        return 1
    f = s.makefile("rw", encoding="utf-8")
    f.readline()  # the greeting
    f.write(json.dumps({"execute": "qmp_capabilities"}) + "\n")
    f.flush()
    if read_reply(f) is None:
        return 1
    while True:
        names = sorted(n for n in os.listdir(work)
                       if n.startswith("hwsim-host-req.") and not n.endswith(".tmp"))
        for name in names:
            path = os.path.join(work, name)
            with open(path, encoding="utf-8") as r:
                request = r.read()
            os.unlink(path)
            try:
                f.write(json.dumps(json.loads(request)) + "\n")
                f.flush()
                reply = read_reply(f)
            except (ValueError, OSError) as e:
                reply = {"error": {"class": "HelperError", "desc": str(e)}}
            if reply is None:
                return 0  # QEMU quit
            rep = os.path.join(work, "hwsim-host-rep." + name.split(".", 1)[1])
            with open(rep + ".tmp", "w", encoding="utf-8") as w:
                w.write(json.dumps(reply) + "\n")
            os.rename(rep + ".tmp", rep)
        time.sleep(0.02)


if __name__ == "__main__":
    sys.exit(main())
