#!/usr/bin/env bash
# Builds the page from a clean clone: the wasm32 target (rustup), wasm-bindgen's CLI at the
# version Cargo.lock pins for the crate (crates.io), the module, and its JavaScript glue in
# web/pkg. Then `npm run serve` (or `node web/serve.mjs`) serves web/ on localhost.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' Cargo.lock)
if [ -z "$version" ]; then
  echo "web/build.sh: no wasm-bindgen in Cargo.lock" >&2
  exit 1
fi
if ! wasm-bindgen --version 2>/dev/null | grep -qF " $version"; then
  # Not --locked: the CLI's own lock file has named a yanked dependency before.
  cargo install wasm-bindgen-cli --version "$version"
fi
cargo build --profile web -p forceclosure-wasm --target wasm32-unknown-unknown
rm -rf web/pkg
wasm-bindgen --target web --no-typescript --out-dir web/pkg \
  target/wasm32-unknown-unknown/web/forceclosure_wasm.wasm
printf 'web/pkg/forceclosure_wasm_bg.wasm: %s bytes\n' "$(wc -c < web/pkg/forceclosure_wasm_bg.wasm)"
