#!/usr/bin/env bash
# Gradescope's setup.sh (examples/grading/README.md "Gradescope"): run once, as root, when
# Gradescope builds the autograder's image. Installs the Debian packages glconform needs and
# builds it into glconform/build, both through tools/bootstrap.sh, the one package list.
#
# In the autograder zip this file sits at the top with the repository beside it as glconform/
# (/autograder/source/glconform); run from a checkout (tools/gradescope/setup.sh) it builds
# that checkout. GLC_SOURCE=DIR names the repository instead.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -n "${GLC_SOURCE:-}" ]; then
  root=$GLC_SOURCE
elif [ -f "$here/glconform/tools/bootstrap.sh" ]; then
  root=$here/glconform
else
  root=$(cd "$here/../.." && pwd)
fi
# Installs what GLC_PACKAGES lists and is missing (as root), then configures and builds build/.
source "$root/tools/bootstrap.sh"
