"""The pinned Python sets of scripts/requirements/ are installed with --no-deps, so they must
together be complete (every declared dependency pinned) and disjoint (one pin per package)."""

import re
import subprocess
import sys

from conftest import ROOT

SETS = ["build", "run", "sweep", "engines", "roads", "test"]


def pins(name):
    lines = (ROOT / "scripts" / "requirements" / f"{name}.txt").read_text().splitlines()
    return [re.split("==", line)[0].lower().replace("_", "-") for line in lines if line and not line.startswith("#")]


def test_every_set_pins_exact_versions():
    for name in SETS:
        lines = (ROOT / "scripts" / "requirements" / f"{name}.txt").read_text().splitlines()
        for line in lines:
            if line and not line.startswith("#"):
                assert re.fullmatch(r"[A-Za-z0-9_.-]+==[0-9][A-Za-z0-9.]*", line), (name, line)


def test_the_sets_are_disjoint():
    seen = {}
    for name in SETS:
        for package in pins(name):
            assert package not in seen, f"{package} is pinned in both {seen[package]} and {name}"
            seen[package] = name


def test_the_installed_sets_are_complete():
    # ./scripts/test installed every set: pip check fails on any dependency left unpinned.
    result = subprocess.run([sys.executable, "-m", "pip", "check"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
