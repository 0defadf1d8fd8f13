#!/usr/bin/env bash
# Validates glTF files with the Khronos glTF Validator: scripts/validate-gltf.sh FILE.glb [...]
# Needs Node.js >= 18 with npm (Debian 12: `apt-get install nodejs npm`; done here, as root or
# with sudo, only when `node` is missing) and, the first time, the npm registry: the validator
# (gltf-validator, pinned) is installed into build/gltf-validator, or $GLTF_VALIDATOR_DIR, and
# reused afterwards. Exit status: that of scripts/validate-gltf.mjs (1 if any file has errors).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
version=2.0.0-dev.3.10
dir="${GLTF_VALIDATOR_DIR:-$root/build/gltf-validator}"

if ! command -v node > /dev/null; then
  echo "validate-gltf: node not found; installing nodejs and npm with apt-get" >&2
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi

installed="$dir/node_modules/gltf-validator/package.json"
if [ ! -f "$installed" ] || ! grep -q "\"version\": *\"$version\"" "$installed"; then
  command -v npm > /dev/null || { echo "validate-gltf: npm not found (apt-get install npm)" >&2; exit 2; }
  mkdir -p "$dir"
  npm install --prefix "$dir" --no-audit --no-fund --no-save --loglevel=error \
    "gltf-validator@$version" > /dev/null
fi

NODE_PATH="$dir/node_modules${NODE_PATH:+:$NODE_PATH}" exec node "$here/validate-gltf.mjs" "$@"
