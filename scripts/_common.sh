# Sourced by the scripts in this folder: the project root, the Rust toolchain, and the
# project's .venv with the pinned Python packages (made or brought up to date as needed).

set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

say() { printf '%s\n' "$*" >&2; }

ensure_cargo() {
  if ! command -v cargo >/dev/null 2>&1 && [ -f "$HOME/.cargo/env" ]; then
    # shellcheck disable=SC1091
    . "$HOME/.cargo/env"
  fi
  if ! command -v cargo >/dev/null 2>&1; then
    say "error: cargo (the Rust toolchain) is not on this machine; install Rust with rustup first."
    exit 1
  fi
}

ensure_python() {
  if ! command -v python3 >/dev/null 2>&1 || ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
      say "installing python3 and python3-venv with apt-get"
      apt-get update -qq && apt-get install -y -qq python3 python3-venv >/dev/null
    else
      say "error: python3 with the venv module is needed (Debian: apt-get install python3-venv)."
      exit 1
    fi
  fi
}

# The .venv is rebuilt when scripts/requirements.txt changes (its hash is kept beside it).
ensure_venv() {
  ensure_python
  local stamp=.venv/.requirements.sha256
  local want
  want="$(sha256sum scripts/requirements.txt | cut -d' ' -f1)"
  if [ -x .venv/bin/python ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    return
  fi
  say "setting up .venv with the pinned packages of scripts/requirements.txt"
  rm -rf .venv
  python3 -m venv .venv
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -r scripts/requirements.txt
  echo "$want" > "$stamp"
}

PYTHON="$ROOT/.venv/bin/python"
FMU="$ROOT/target/fmu/QuarterCar.fmu"
export MPLBACKEND=Agg
