#!/usr/bin/env bash
# Fresh Debian 12 machine to a running HandDrive: installs what is missing, builds, starts the main job.
# Arguments are passed to `handdrive` (none: it picks a sensible default by itself).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
"$root/tools/build.sh"
exec "$root/build/game/app/handdrive" "$@"
