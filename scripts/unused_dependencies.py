"""The gate on unused dependencies: every crate Cargo.toml names is used by the code that can
see it, each kind where cargo passes it: [dependencies] in src/ (the library and the packager),
[build-dependencies] in build.rs and build/, [dev-dependencies] in tests/, src/ (unit
tests) and build/ (included by the tests). Used means named in a path (`nalgebra::`), a `use` or an `extern crate`, as
cargo-machete reads it (which this replaces: building it took a minute of a core in every
fresh run of ./scripts/test). Prints each unused one; exits 1 if there is one.

usage: unused_dependencies.py [project root]"""

import pathlib
import re
import sys
import tomllib

# Where each kind of dependency is visible.
SEEN_BY = {
    "dependencies": ["src"],
    "build-dependencies": ["build.rs", "build"],
    # (The fuzz tests include build/contract.rs by #[path] and read XML with its quick-xml.)
    "dev-dependencies": ["tests", "src", "build"],
}


def sources(root, places):
    """The Rust sources under `places` (files or folders) of `root`, read."""
    for place in places:
        path = root / place
        files = [path] if path.is_file() else sorted(path.rglob("*.rs")) if path.is_dir() else []
        for file in files:
            yield file.read_text()


def is_used(crate, texts):
    """Whether one of `texts` names `crate` (its Rust name: hyphens are underscores)."""
    name = re.escape(crate.replace("-", "_"))
    pattern = re.compile(rf"(?<![\w:]){name}::|\buse\s+{name}\b|\bextern\s+crate\s+{name}\b")
    return any(pattern.search(text) for text in texts)


def unused(root):
    """[(kind, crate)] of the dependencies no code that can see them uses."""
    manifest = tomllib.loads((root / "Cargo.toml").read_text())
    found = []
    for kind, places in SEEN_BY.items():
        texts = list(sources(root, places))
        # (A renamed dependency is used by its key; its `package` names the crate on crates.io.)
        for crate in manifest.get(kind, {}):
            if not is_used(crate, texts):
                found.append((kind, crate))
    return found


def main(argv):
    root = pathlib.Path(argv[0] if argv else pathlib.Path(__file__).resolve().parents[1])
    found = unused(root)
    for kind, crate in found:
        print(f"unused dependency: {crate} in [{kind}] of {root / 'Cargo.toml'}: nothing that can see it names it")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
