#!/usr/bin/env sh
# Proves the fresh-machine path: clones the committed tree into a scratch
# directory and runs `npm test` there with no node_modules, an empty cargo
# home and install root, an empty npm cache, and a PATH that has Rust
# (cargo, rustc, rustup, rustfmt, clippy) and Node but none of the tools
# the bootstrap installs (wasm-pack, wasm-bindgen). Prints the wall-clock
# time and what the bootstrap installed. Usage:
#
#     scripts/fresh-machine.sh [scratch-dir]      (default /tmp/rototrans-fresh)
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
scratch=${1:-/tmp/rototrans-fresh}
rust_bin=${CARGO_HOME:-$HOME/.cargo}/bin

rm -rf "$scratch"
mkdir -p "$scratch/bin" "$scratch/cargo-home" "$scratch/cargo-install" "$scratch/npm-cache"
git clone --quiet "$repo" "$scratch/rototrans"

# Only Rust's own tools, by symlink; wasm-pack and wasm-bindgen stay out of reach.
for tool in cargo rustc rustup rustfmt cargo-fmt cargo-clippy clippy-driver rustdoc; do
  ln -s "$rust_bin/$tool" "$scratch/bin/$tool"
done
node_dir=$(dirname "$(command -v node)")

echo "fresh-machine: clone of $(git -C "$repo" rev-parse --short HEAD) in $scratch/rototrans"
start=$(date +%s)
status=0
(
  cd "$scratch/rototrans"
  env -i HOME="$HOME" TERM="${TERM:-dumb}" \
    PATH="$scratch/bin:$node_dir:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin" \
    RUSTUP_HOME="${RUSTUP_HOME:-$HOME/.rustup}" \
    CARGO_HOME="$scratch/cargo-home" \
    CARGO_INSTALL_ROOT="$scratch/cargo-install" \
    npm_config_cache="$scratch/npm-cache" \
    npm test
) 2>&1 | tee "$scratch/npm-test.log" || status=$?
# tee hides npm's status; the log's last line says whether every step passed.
grep -q '^npm test: all steps passed' "$scratch/npm-test.log" || status=1
end=$(date +%s)

echo
echo "fresh-machine: wall clock $((end - start)) s, exit status $status"
echo "fresh-machine: the bootstrap reported:"
grep '^bootstrap: ' "$scratch/npm-test.log" | sed 's/^/  /'
echo "fresh-machine: installed by cargo install:"
ls "$scratch/cargo-install/bin" 2>/dev/null | sed 's/^/  /'
exit "$status"
