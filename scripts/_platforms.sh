# Sourced by scripts/build-fmu --all-platforms: builds the library for Windows (x86_64, MinGW)
# and macOS (x86_64 and arm64, one universal Mach-O) on this Linux machine.
#
# Two routes to a foreign standard library: where rustup has the target installed (`rustup
# target add x86_64-pc-windows-gnu aarch64-apple-darwin x86_64-apple-darwin`), its prebuilt one;
# otherwise (this machine, where rustup cannot download targets) Debian's Rust with the source
# of its standard library (rustc-web, cargo-web, rust-web-src), which cargo's -Zbuild-std
# compiles for the target, as Debian's own packages allow (RUSTC_BOOTSTRAP). That std is built
# without the backtrace symbolizer (a panic is caught at the C boundary and reported, never
# printed with a symbolized backtrace), which keeps the binaries small. The Windows library is
# linked by MinGW-w64's gcc, the macOS ones by LLVM's ld64.lld, and the two macOS slices are
# joined by LLVM's lipo.

CROSS_DIR="$ROOT/target/cross"
# The binaries the FMUs carry: stripped of their symbol tables (the exports stay), a smaller
# archive for importers to unpack.
PACKAGED_DIR="$CROSS_DIR/packaged"
WIN64_LIBRARY="$PACKAGED_DIR/quartercar.dll"
DARWIN64_LIBRARY="$PACKAGED_DIR/libquartercar.dylib"
LLVM_BIN=/usr/lib/llvm-16/bin
MINGW_GCC=x86_64-w64-mingw32-gcc-posix

rustup_has() {
  command -v rustup >/dev/null 2>&1 && rustup target list --installed 2>/dev/null | grep -qx "$1"
}

# cross_build TARGET: the release library for TARGET, into $CROSS_DIR.
cross_build() {
  local target=$1
  if rustup_has "$target"; then
    say "building the library for $target (rustup's standard library)"
    cargo build --release --quiet --lib --target "$target" --target-dir "$CROSS_DIR"
  else
    ensure_debian rustc-web cargo-web rust-web-src
    ensure_recent_debian_rust
    say "building the library for $target with Debian's Rust and -Zbuild-std (about 4 minutes on 2 cores the first time)"
    RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 /usr/bin/cargo build --release --quiet \
      --lib --target "$target" --target-dir "$CROSS_DIR" \
      -Zbuild-std=std,panic_unwind -Zbuild-std-features=panic-unwind
  fi
}

# The oldest Rust the locked crates build with (nalgebra 0.35, wide 1.7 and zip 9.9 say 1.89).
DEBIAN_RUST_NEEDED=1.89

# A machine whose package lists predate bookworm-security's current Rust installs an older one
# from them (1.85 on one image): update the lists and upgrade it.
ensure_recent_debian_rust() {
  local have
  have="$(/usr/bin/rustc --version | cut -d' ' -f2)"
  if printf '%s\n%s\n' "$DEBIAN_RUST_NEEDED" "$have" | sort -V -C; then
    return
  fi
  say "Debian's Rust $have is older than the $DEBIAN_RUST_NEEDED the locked crates need: updating it (apt-get update)"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends rustc-web cargo-web rust-web-src >/dev/null
  have="$(/usr/bin/rustc --version | cut -d' ' -f2)"
  if ! printf '%s\n%s\n' "$DEBIAN_RUST_NEEDED" "$have" | sort -V -C; then
    say "error: Debian offers Rust $have; the cross builds need $DEBIAN_RUST_NEEDED or later"
    exit 1
  fi
}

build_win64() {
  ensure_debian gcc-mingw-w64-x86-64-posix
  CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER="$MINGW_GCC" cross_build x86_64-pc-windows-gnu
  mkdir -p "$PACKAGED_DIR"
  x86_64-w64-mingw32-strip -o "$WIN64_LIBRARY" "$CROSS_DIR/x86_64-pc-windows-gnu/release/quartercar.dll"
}

# zig_cc_for_macos ZIG TARGET: the path of a C compiler for cc-rs (build.rs compiles
# vendor/opencrg) for a macOS target: zig's clang for that target at Rust's minimum macOS version
# (10.12, 11.0), without the -arch, --target and -mmacosx-version-min flags cc-rs passes a
# clang for Apple (zig's -target says all three, in its own spelling).
zig_cc_for_macos() {
  local zig=$1 target=$2 zig_target wrapper
  case "$target" in
    x86_64-apple-darwin) zig_target=x86_64-macos.10.12 ;;
    aarch64-apple-darwin) zig_target=aarch64-macos.11.0 ;;
  esac
  wrapper="$CROSS_DIR/cc-$target"
  mkdir -p "$CROSS_DIR"
  cat > "$wrapper" <<WRAPPER
#!/usr/bin/env bash
args=()
skip=0
for arg in "\$@"; do
  if [ \$skip = 1 ]; then skip=0; continue; fi
  case "\$arg" in
    -arch) skip=1 ;;
    -mmacosx-version-min=* | --target=*) ;;
    *) args+=("\$arg") ;;
  esac
done
# (zig cc --version leaves an empty a.o in the working directory.)
case " \$* " in *" --version "*) cd "\${TMPDIR:-/tmp}" ;; esac
exec "$zig" cc -target $zig_target "\${args[@]}"
WRAPPER
  chmod +x "$wrapper"
  echo "$wrapper"
}

build_darwin64() {
  ensure_debian llvm-16 lld-16
  # zig's Mach-O linker ignores the list of symbols to export (the dylib would export some
  # 1700 Rust symbols), so LLVM's ld64.lld links, against the stub of libSystem that zig ships
  # (scripts/macos_sdk.py). rustc strips Mach-O files with rust-objcopy, which Debian's Rust
  # lacks: the release profile's strip is off here and llvm-strip does it below. The minimum
  # macOS versions are Rust's own for each target (10.12, 11.0), stated in the documentation and
  # checked by the tests.
  local sdk="$CROSS_DIR/macos-sdk" target
  local zig_dir
  zig_dir="$("$PYTHON" -c 'import ziglang, pathlib; print(pathlib.Path(ziglang.__file__).parent)')"
  "$PYTHON" "$ROOT/scripts/macos_sdk.py" "$zig_dir/lib/libc/darwin" "$sdk"
  for target in x86_64-apple-darwin aarch64-apple-darwin; do
    (
      variable="$(echo "$target" | tr 'a-z-' 'A-Z_')"
      export "CARGO_TARGET_${variable}_LINKER=ld64.lld-16" "CARGO_TARGET_${variable}_RUSTFLAGS=-C linker-flavor=ld64.lld"
      export SDKROOT="$sdk" CARGO_PROFILE_RELEASE_STRIP=none
      # The C of vendor/opencrg: compiled by zig's clang with zig's macOS headers, archived by
      # LLVM's ar (GNU ar writes no symbol index for Mach-O objects, which ld64.lld needs).
      export "CC_$(echo "$target" | tr '-' '_')=$(zig_cc_for_macos "$zig_dir/zig" "$target")"
      export "AR_$(echo "$target" | tr '-' '_')=$LLVM_BIN/llvm-ar"
      cross_build "$target"
    )
  done
  mkdir -p "$PACKAGED_DIR"
  local slices=()
  for target in x86_64-apple-darwin aarch64-apple-darwin; do
    # -S -x: the debug information and the local symbols go; the exported fmi2 functions stay.
    "$LLVM_BIN/llvm-strip" -S -x -o "$PACKAGED_DIR/$target.dylib" "$CROSS_DIR/$target/release/libquartercar.dylib"
    # Its own name, not the build folder's path (an importer loads it by path; the name is
    # what a tool that links it would record).
    "$LLVM_BIN/llvm-install-name-tool" -id @rpath/libquartercar.dylib "$PACKAGED_DIR/$target.dylib"
    slices+=("$PACKAGED_DIR/$target.dylib")
  done
  "$LLVM_BIN/llvm-lipo" -create -output "$DARWIN64_LIBRARY" "${slices[@]}"
}
