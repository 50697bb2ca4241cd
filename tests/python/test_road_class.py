"""./scripts/road-class against what the roads are: QuarterCar's generated road of each ISO 8608
class (its exact PSD known: Gq n0² / (n² + n1²) times the hold of a cell, tests/road.rs), a CSV of
the same heights, and an OpenCRG file."""

import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_PATH, ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import road_class  # noqa: E402

N1, DX = 0.01, 0.1  # the FMU's road.n1 and road.dx defaults


def exact_fit(n, gq, low, high):
    """Gd(n0) and w of the fit road_class makes, applied to the generated road's exact PSD."""
    hold = np.sinc(n * DX) ** 2  # numpy's sinc is sin(pi x) / (pi x)
    exact = gq * road_class.N0**2 / (n**2 + N1**2) * hold
    centres, means = road_class.third_octaves(n, exact, low, high)
    slope, intercept = np.polyfit(np.log(centres / road_class.N0), np.log(means), 1)
    return np.exp(intercept), -slope


@pytest.mark.parametrize("road_class_code", range(1, 9))
def test_a_generated_road_of_each_class_is_classified_as_its_class(road_class_code, tmp_path):
    spacing, heights = road_class.from_fmu(str(FMU_PATH), road_class_code, 1, 2000.0)
    assert spacing == DX and len(heights) == 20000
    result = road_class.classify(spacing, heights)
    letter = road_class.CLASSES[road_class_code - 1]
    assert result["class"] == letter, result["gd_n0"]
    gq = 16e-6 * 4 ** (road_class_code - 1)  # the class's geometric mean, the FMU's road.Gq
    gd_exact, w_exact = exact_fit(result["n"], gq, *result["band"])
    print(f"class {letter}: Gd(n0) {result['gd_n0']:.4g} m³ (the exact PSD's fit {gd_exact:.4g}, road.Gq {gq:.4g}), "
          f"w {result['waviness']:.3f} ({w_exact:.3f})")
    assert abs(result["gd_n0"] / gd_exact - 1) < 0.10
    assert abs(result["waviness"] - w_exact) < 0.15


def test_the_estimate_over_many_roads_is_the_exact_psd_s_fit():
    # One road's estimate scatters (seed 1: 8 % below); over ten seeds it is the exact fit's.
    ratios, wavinesses = [], []
    for seed in range(1, 11):
        spacing, heights = road_class.from_fmu(str(FMU_PATH), 3, seed, 2000.0)
        result = road_class.classify(spacing, heights)
        gd_exact, w_exact = exact_fit(result["n"], 256e-6, *result["band"])
        ratios.append(result["gd_n0"] / gd_exact)
        wavinesses.append(result["waviness"] - w_exact)
    print(f"Gd(n0) over the exact fit, ten seeds: mean {np.mean(ratios):.3f}, from {min(ratios):.3f} to {max(ratios):.3f}; "
          f"w less the exact fit's: mean {np.mean(wavinesses):+.3f}")
    assert abs(np.mean(ratios) - 1) < 0.05 and abs(np.mean(wavinesses)) < 0.05


def test_the_script_reads_a_csv_and_an_opencrg_file(tmp_path):
    spacing, heights = road_class.from_fmu(str(FMU_PATH), 4, 2, 1000.0)
    table = tmp_path / "road.csv"
    table.write_text("position,height\n" + "".join(f"{k * spacing!r},{float(z)!r}\n" for k, z in enumerate(heights)))
    from_csv = road_class.main([str(table), "--out", str(tmp_path)])
    assert from_csv["class"] == road_class.classify(spacing, heights)["class"] == "D"
    assert (tmp_path / "road.png").stat().st_size > 10_000
    crg = ROOT / "vendor" / "opencrg" / "samples" / "belgian_block.crg"
    printed = subprocess.run([sys.executable, str(ROOT / "scripts" / "road_class.py"), str(crg), "--v", "0.7", "--out", str(tmp_path)],
                             capture_output=True, text=True, check=True).stdout
    print(printed)
    assert "1001 heights every 0.01 m" in printed and "extrapolated" in printed
    assert "ISO 8608 class F" in printed
    refused = subprocess.run([sys.executable, str(ROOT / "scripts" / "road_class.py"), str(crg), "--v", "2.0", "--out", str(tmp_path)],
                             capture_output=True, text=True)
    assert refused.returncode != 0 and "v = 2.0 m is outside the road's width" in refused.stderr
