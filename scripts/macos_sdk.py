"""Writes the macOS linking stubs for scripts/_platforms.sh: the text-based stub of
libSystem.B.dylib (a .tbd) that zig ships, made readable by LLVM's ld64.lld.

Zig's stub lists its symbols for x86_64 and arm64e (and arm64e.x1, which LLVM 16 does not
know); the arm64 slice we build links against the same symbols, which Apple's own SDK stubs
list for arm64 too. So each target list keeps x86_64 and arm64e, adds arm64 beside arm64e, and
drops what LLVM cannot read. libc, libm, libiconv and libresolv are libSystem on macOS.

Usage: macos_sdk.py <zig's lib/libc/darwin folder> <SDK folder to write>"""

import pathlib
import re
import sys

KNOWN = {"x86_64-macos", "arm64e-macos", "arm64-macos"}


def readable_targets(match):
    targets = [t.strip() for t in match.group(2).split(",") if t.strip()]
    kept = [t for t in targets if t in KNOWN]
    if "arm64e-macos" in kept and "arm64-macos" not in kept:
        kept.insert(kept.index("arm64e-macos"), "arm64-macos")
    return f"{match.group(1)}[ {', '.join(kept)} ]"


def main(zig_darwin, sdk):
    text = (pathlib.Path(zig_darwin) / "libSystem.tbd").read_text()
    text = re.sub(r"(targets:\s*)\[([^\]]*)\]", readable_targets, text)
    lib = pathlib.Path(sdk) / "usr" / "lib"
    lib.mkdir(parents=True, exist_ok=True)
    for name in ("libSystem", "libc", "libm", "libiconv", "libresolv"):
        (lib / f"{name}.tbd").write_text(text)
    (pathlib.Path(sdk) / "SDKSettings.json").write_text((pathlib.Path(zig_darwin) / "SDKSettings.json").read_text())


if __name__ == "__main__":
    main(*sys.argv[1:])
