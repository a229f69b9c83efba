#!/usr/bin/env bash
# npm-install.sh SRC_DIR DEST_DIR: installs SRC_DIR's package-lock.json into DEST_DIR/node_modules
# (npm ci: exactly the locked versions) and writes DEST_DIR/installed.stamp. The build calls it once per
# build directory (orchestrator/CMakeLists.txt). Without npm or the registry it says so and exits 0: the
# build goes on, and `swarm export --mcap` reports what is missing.
set -uo pipefail
src="$1"
dest="$2"
mkdir -p "$dest"
cp "$src/package.json" "$src/package-lock.json" "$dest/"
if ! command -v npm >/dev/null; then
  echo "npm-install: npm not found; swarm export --mcap will not work (scripts/install-deps.sh)" >&2
  exit 0
fi
if (cd "$dest" && npm ci --no-audit --no-fund --loglevel=error >npm-ci.log 2>&1); then
  touch "$dest/installed.stamp"
else
  echo "npm-install: npm ci failed (see $dest/npm-ci.log); swarm export --mcap will not work" >&2
fi
exit 0
