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

# can_apt: this machine installs Debian packages (apt-get, as root).
can_apt() {
  command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]
}

# apt_install [APT-GET OPTION...] PACKAGE...: apt-get install, quietly; on a machine whose
# package lists are missing or stale, again after apt-get update.
apt_install() {
  (DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null 2>&1) ||
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null)
}

# ensure_debian PACKAGE...: installs (without their recommendations) the Debian packages that
# are missing, saying so first.
ensure_debian() {
  local missing=() package
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return
  if ! can_apt; then
    say "error: the Debian packages ${missing[*]} are needed (apt-get install them as root)"
    exit 1
  fi
  say "installing Debian packages: ${missing[*]}"
  apt_install --no-install-recommends "${missing[@]}"
}

ensure_python() {
  if ! command -v python3 >/dev/null 2>&1 || ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
    if can_apt; then
      say "installing python3 and python3-venv with apt-get"
      apt_install python3 python3-venv
    else
      say "error: python3 with the venv module is needed (Debian: apt-get install python3-venv)."
      exit 1
    fi
  fi
}

# ensure_packages SET...: the .venv holds the pinned packages of scripts/requirements/SET.txt
# (build, run, sweep, engines, roads, test: disjoint parts of one complete pinned set, installed with
# --no-deps so that a script installs only what it uses). Each set's hash is kept in the .venv,
# so a changed pin is installed again. Different sets may be installed concurrently.
ensure_packages() {
  # (A .venv there already needs no system Python checked: that check costs a tenth of a
  # second of every script's start.)
  if [ ! -x .venv/bin/python ]; then
    ensure_python
    say "creating the Python environment .venv"
    python3 -m venv .venv
  fi
  local set file stamp want count
  for set in "$@"; do
    file="scripts/requirements/$set.txt"
    stamp=".venv/.installed-$set.sha256"
    want="$(sha256sum "$file" | cut -d' ' -f1)"
    if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
      continue
    fi
    count="$(grep -c '^[^#]' "$file")"
    say "installing $count pinned Python packages ($set: $file) into .venv"
    .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps -r "$file"
    echo "$want" > "$stamp"
  done
}

# Ecos (ecospy) needs Debian's libtbb12 at run time.
ensure_libtbb() {
  if ldconfig -p 2>/dev/null | grep -q libtbb.so.12; then
    return
  fi
  if can_apt; then
    say "installing libtbb12 (Debian) for Ecos"
    apt_install libtbb12 || say "warning: libtbb12 could not be installed: Ecos will not run (its test is skipped and says why)"
  else
    say "warning: libtbb12 is missing and cannot be installed here: Ecos will not run (its test is skipped and says why)"
  fi
}

# The OSP quarter-truck tests compile the 20-sim FMUs' C sources.
ensure_cc() {
  if command -v cc >/dev/null 2>&1; then
    return
  fi
  if can_apt; then
    say "installing a C compiler (Debian gcc) for the OSP quarter-truck FMUs"
    apt_install gcc
  else
    say "error: a C compiler (cc) is needed to build OSP's quarter-truck FMUs for the tests"
    exit 1
  fi
}

# OMSimulator (vendor/omsimulator/) unpacked into target/omsimulator, once per tarball.
OMSIMULATOR_DIR="$ROOT/target/omsimulator"
ensure_omsimulator() {
  local tarball stamp want
  tarball="$(ls "$ROOT"/vendor/omsimulator/omsimulator-*-linux64.tar.xz)"
  stamp="$OMSIMULATOR_DIR/.unpacked.sha256"
  want="$(sha256sum "$tarball" | cut -d' ' -f1)"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    return
  fi
  say "unpacking OMSimulator ($(basename "$tarball")) into target/omsimulator"
  rm -rf "$OMSIMULATOR_DIR"
  mkdir -p "$OMSIMULATOR_DIR"
  tar xJf "$tarball" -C "$OMSIMULATOR_DIR" --strip-components=1
  # The command line looks for the SSP schemas beside itself, to validate a system structure.
  ln -s ../lib/x86_64-linux-gnu/OMSimulator/schema "$OMSIMULATOR_DIR/bin/schema"
  echo "$want" > "$stamp"
}

PYTHON="$ROOT/.venv/bin/python"
FMU="$ROOT/target/fmu/QuarterCar.fmu"
# The FMUs with linux64, win64 and darwin64 binaries (./scripts/build-fmu --all-platforms).
ALL_PLATFORMS_DIR="$ROOT/target/fmu-all-platforms"
# The vehicles of scripts/systems/ as SSP packages, with the linux64 FMUs.
SSP_DIR="$ROOT/target/ssp"
# The packaged binary: built by cargo-zigbuild against glibc 2.17 (see scripts/build-fmu). The
# Rust C-ABI tests and the bench load this very file.
ZIG_TARGET=x86_64-unknown-linux-gnu.2.17
BUILD_DIR="$ROOT/target/x86_64-unknown-linux-gnu/release"
LIBRARY="$BUILD_DIR/libquartercar.so"
export MPLBACKEND=Agg

# Whether target/fmu's FMUs and target/ssp's packages are newer than every file they are built
# from: the sources, the build script, the manifests, the contracts, the systems.
packages_are_current() {
  local built
  # (The library too: the C-ABI tests load it from where cargo writes it.)
  for built in "$LIBRARY" "$FMU" "$(dirname "$FMU")/VehicleBody.fmu" "$SSP_DIR/vehicle.ssp" "$SSP_DIR/full-vehicle.ssp"; do
    [ -f "$built" ] || return 1
  done
  [ -z "$(find "$ROOT/src" "$ROOT/build" "$ROOT/build.rs" "$ROOT/Cargo.toml" "$ROOT/Cargo.lock" \
    "$ROOT/modelDescription" "$ROOT/scripts/systems" "$ROOT/scripts/build-fmu" "$ROOT/scripts/_common.sh" \
    -newer "$FMU" -print -quit 2>/dev/null)" ] || return 1
  # Each package is written after the FMU: none may be older than it.
  [ -z "$(find "$(dirname "$FMU")/VehicleBody.fmu" "$SSP_DIR/vehicle.ssp" "$SSP_DIR/full-vehicle.ssp" ! -newer "$FMU" ! -samefile "$FMU" -print -quit 2>/dev/null)" ]
}
