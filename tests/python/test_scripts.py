"""The user-facing scripts run end to end on the packaged FMU."""

import re
import subprocess
import sys

from conftest import FMU_PATH, ROOT


def test_baseline_prints_the_paper_tables_and_writes_plots(tmp_path):
    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "baseline.py"), "--fmu", str(FMU_PATH), "--out", str(tmp_path)],
        capture_output=True, text=True, check=True,
    )
    for needle in ["Table 3-style", "Table 5-style", "Table 9-style", "Average", "std", "max"]:
        assert needle in result.stdout
    for name in ["baseline.csv", "road_profile.png", "outputs.png"]:
        assert (tmp_path / name).stat().st_size > 1000


def test_paper_study_writes_the_report_and_plots(tmp_path, make_instance):
    """The report's sections and plots; and its rough-road table's lift-offs and limit hits are
    the events the FMU logs in the same run: for the physical corner each lift-off and stop
    engagement under logEvents, for the paper's linear corner each episode's warning."""
    subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "paper_study.py"), "--fmu", str(FMU_PATH), "--out", str(tmp_path), "--seeds", "3"],
        capture_output=True, text=True, check=True,
    )
    report = (tmp_path / "report.md").read_text()
    for table in [3, 4, 5, 6, 7, 8, 9, 10, 13, 14, 15]:
        assert f"Table {table}-style" in report
    for needle in ["Table 11", "30 km/h", "ISO 2631", "9 times", "stationary RMS (analytic)", "mean (paper)"]:
        assert needle in report
    pngs = list(tmp_path.glob("figure*.png"))
    assert len(pngs) == 10 and all(p.stat().st_size > 1000 for p in pngs)
    rows = re.findall(r"^\| ([A-H]) \| ([0-9.]+) m/s \| (linear|physical) \| (\d+) \| [0-9.]+ s \| (\d+) \|", report, re.M)
    assert len(rows) == 10, rows
    checked = 0
    for letter, speed, corner, lift_offs, limit_hits in rows:
        if (letter, speed) not in (("E", "20.00"), ("H", "20.00")):
            continue
        linear = {"tire.contact": 2, "bumpStop.stiffness": 0.0, "reboundStop.stiffness": 0.0} if corner == "linear" else {}
        values = {"road.class": "ABCDEFGH".index(letter) + 1, "speed": 20.0, "bump.height": 0.0, "road.seed": 1, **linear}
        fmu = make_instance(values, logging_on=True)
        fmu.step(60.0)
        logged = [m for _, c, m in fmu.messages if c in ("logEvents", "logStatusWarning")]
        if corner == "physical":
            flights = sum("the tire left the road" in m for m in logged)
            engagements = sum("stop engaged" in m for m in logged)
        else:
            flights = sum("would pull the wheel down" in m for m in logged)
            engagements = sum("with no bump stop" in m or "with no rebound stop" in m for m in logged)
        assert (int(lift_offs), int(limit_hits)) == (flights, engagements), (letter, corner, lift_offs, limit_hits)
        assert flights > 0 and engagements > 0, (letter, corner)
        checked += 1
    assert checked == 4


def test_sweep_on_dask_equals_the_serial_sweep(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    import sweep

    common = ["--fmu", str(FMU_PATH), "--ks", "12000", "24000", "2", "--c", "1500", "3000", "2", "--duration", "2", "--quiet"]
    distributed = sweep.main(common + ["--out", str(tmp_path / "dask")])
    serial = sweep.main(common + ["--out", str(tmp_path / "serial"), "--serial"])
    assert distributed == serial
    assert len(serial) == 4 and {r["ks"] for r in serial} == {12000.0, 24000.0}
    assert (tmp_path / "dask" / "sweep.csv").read_text() == (tmp_path / "serial" / "sweep.csv").read_text()
    assert (tmp_path / "dask" / "sweep.png").stat().st_size > 1000
    # Analytic values sit beside the simulated ones.
    assert all(r["analytic.weightedRms"] > 0 for r in serial)


def test_sweep_in_one_step_per_design_equals_the_step_by_step_sweep(tmp_path):
    """The default sweep runs each design as one fmi2DoStep; its statistics are those of a run
    in the paper's 0.005 s communication steps, to rounding."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import sweep

    common = ["--fmu", str(FMU_PATH), "--ks", "12000", "24000", "3", "--c", "1500", "3000", "2", "--duration", "7.3", "--serial", "--quiet"]
    one_step = sweep.main(common + ["--out", str(tmp_path / "one")])
    stepped = sweep.main(common + ["--out", str(tmp_path / "stepped"), "--step", "0.005"])
    assert len(one_step) == len(stepped) == 6
    for a, b in zip(one_step, stepped):
        assert (a["ks"], a["c"]) == (b["ks"], b["c"])
        for name in sweep.OUTPUTS:
            assert abs(a[name] - b[name]) <= 1e-9 * abs(b[name]), (name, a[name], b[name])
        assert a["stats.bodyAcceleration.rms"] > 0


def test_skyhook_damps_the_body_and_writes_its_report(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    import skyhook

    results = skyhook.main(["--fmu", str(FMU_PATH), "--out", str(tmp_path), "--duration", "3", "--gains", "0", "2000"])
    passive, active = results[0.0], results[2000.0]
    # Skyhook damps the body's resonance: less body acceleration, less suspension travel.
    assert active["stats.bodyAcceleration.rms"] < 0.97 * passive["stats.bodyAcceleration.rms"]
    assert active["stats.suspensionDeflection.rms"] < passive["stats.suspensionDeflection.rms"]
    assert "| 2000 |" in (tmp_path / "skyhook.md").read_text()
    assert (tmp_path / "skyhook.png").stat().st_size > 1000


def test_the_unused_dependency_gate_finds_what_no_code_names(tmp_path):
    """scripts/unused_dependencies.py (./scripts/test's gate): on a project whose manifest names
    a crate no code that can see it uses, that crate is reported, and only it; the project's
    own manifest passes."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import unused_dependencies

    (tmp_path / "src").mkdir()
    (tmp_path / "tests").mkdir()
    (tmp_path / "Cargo.toml").write_text(
        '[package]\nname = "p"\n\n[dependencies]\nnalgebra = "0.35"\nrand-chacha = "0.9"\nserde = "1"\n\n'
        '[build-dependencies]\nsha2 = "0.11"\n\n[dev-dependencies]\nproptest = "1"\nlibc = "0.2"\n'
    )
    (tmp_path / "src" / "lib.rs").write_text("use nalgebra::SMatrix;\nfn f() { rand_chacha::ChaCha8Rng::seed_from_u64(1); }\n")
    # sha2 is named only in the library, where a build dependency is not passed; libc nowhere.
    (tmp_path / "src" / "hash.rs").write_text("// sha2 is a build dependency\nfn g() { sha2::Sha256::new(); }\n")
    (tmp_path / "tests" / "t.rs").write_text("use proptest::prelude::*;\n")
    assert unused_dependencies.unused(tmp_path) == [
        ("dependencies", "serde"), ("build-dependencies", "sha2"), ("dev-dependencies", "libc")
    ]
    assert unused_dependencies.unused(ROOT) == []
