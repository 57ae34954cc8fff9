#!/bin/sh
# make_truth.sh: renders the POV-Ray truth cases into tests/truth/ (docs/truth.md).
#   scripts/make_truth.sh [--out DIR] [--case NAME]... [--threads N] [--check DIR]
# Needs Debian's povray, python3-numpy and python3-pil; about a minute on two cores.
here=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3                     # Debian's, which has python3-numpy and python3-pil
[ -x "$py" ] || py=python3
exec "$py" "$here/tests/truth/src/truth_tool.py" "$@"
