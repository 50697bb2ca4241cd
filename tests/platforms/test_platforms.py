"""The all-platform FMUs (scripts/platforms): win64 run under wine against linux64 bit for bit,
darwin64 inspected with LLVM's Mach-O tools, and both FMUs validated by fmpy.

The win64 and linux64 binaries are driven by one importer, tests/platforms/runner.c, built for
each platform: it reads the same script of fmi2 calls and prints every status and value as the
bits of the number, so that the two transcripts must be equal byte for byte."""

import math
import os
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import zipfile

import fmpy
import fmpy.validation
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
from quartercar import value_references  # noqa: E402
HERE = pathlib.Path(__file__).resolve().parent
FOLDER = pathlib.Path(os.environ.get("QUARTERCAR_ALL_PLATFORMS", ROOT / "target" / "fmu-all-platforms"))
MODELS = ("QuarterCar", "VehicleBody")
FMI2_EXPORTS = 44  # the 34 of the common and Co-Simulation interfaces, 10 of Model Exchange
MINGW = "x86_64-w64-mingw32-gcc-posix"
WINE = shutil.which("wine64") or "/usr/lib/wine/wine64"
LLVM = "/usr/lib/llvm-16/bin"


def bits(x):
    """A real as the runner reads it: the 16 hex digits of its 64 bits."""
    return struct.pack(">d", x).hex()


def real(hex_digits):
    return struct.unpack(">d", bytes.fromhex(hex_digits))[0]


class Script:
    """A script of fmi2 calls for runner.c, written once and run on both platforms."""

    def __init__(self, guids):
        self.guids = guids
        self.lines = []

    def add(self, *words):
        self.lines.append(" ".join(str(w) for w in words))

    def start(self, slot, model, integers=(), reals=(), stop=5.0, name=None):
        """Instantiates, sets up (0 to stop) and initializes, with start values set in
        initialization mode, as an importer does."""
        self.add("instantiate", slot, name or f"{model}{slot}", self.guids[model])
        self.add("setup", slot, bits(0.0), bits(stop))
        self.add("enter", slot)
        if integers:
            self.add("seti", slot, *[w for vr, n in integers for w in (vr, n)])
        if reals:
            self.set_reals(slot, reals)
        self.add("exit", slot)

    def set_reals(self, slot, pairs):
        self.add("setr", slot, *[w for vr, x in pairs for w in (vr, bits(x))])

    def step(self, slot, t, h):
        self.add("step", slot, bits(t), bits(h))

    def text(self):
        return "\n".join(self.lines) + "\n"


@pytest.fixture(scope="session")
def fmus(tmp_path_factory):
    """Each all-platform FMU, extracted, with its GUID."""
    out = {}
    for model in MODELS:
        path = FOLDER / f"{model}.fmu"
        assert path.exists(), f"{path} is missing: run ./scripts/build-fmu --all-platforms"
        folder = tmp_path_factory.mktemp(model)
        with zipfile.ZipFile(path) as archive:
            archive.extractall(folder)
        out[model] = (path, folder, fmpy.read_model_description(str(path)).guid)
    return out


@pytest.fixture(scope="session")
def guids(fmus):
    return {model: guid for model, (_, _, guid) in fmus.items()}


def variables(fmus, model):
    return value_references(fmus[model][0])


@pytest.fixture(scope="session")
def runners(tmp_path_factory):
    """runner.c built for Linux with gcc and for Windows with mingw; the ProcessPrng shim beside
    the Windows one (test setup only: wine 8 lacks bcryptprimitives.dll)."""
    folder = tmp_path_factory.mktemp("runners")
    source = str(HERE / "runner.c")
    flags = ["-O2", "-std=c11", "-Wall", "-Wextra", "-Werror"]
    subprocess.run(["cc", *flags, "-D_GNU_SOURCE", "-o", folder / "runner", source, "-ldl"], check=True)
    subprocess.run([MINGW, *flags, "-D__USE_MINGW_ANSI_STDIO=1", "-o", folder / "runner.exe", source], check=True)
    subprocess.run(
        [MINGW, "-O2", "-shared", "-o", folder / "bcryptprimitives.dll", HERE / "process_prng_shim.c", "-ladvapi32"],
        check=True,
    )
    return folder


@pytest.fixture(scope="session")
def wine_environment():
    prefix = ROOT / "target" / "wine"
    prefix.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    # No Mono or Gecko install prompts, no debug chatter.
    env.update(WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    return env


@pytest.fixture(scope="session")
def run(fmus, runners, wine_environment):
    """run(platform, script, cwd, model) -> the transcript of the script on linux64 or win64,
    with the binary that model's FMU carries for that platform."""

    def run_on(platform, script, cwd, model="QuarterCar"):
        extension = {"linux64": "so", "win64": "dll"}[platform]
        library = fmus[model][1] / "binaries" / platform / f"{model}.{extension}"
        if platform == "linux64":
            command, env = [runners / "runner", library], None
        else:
            command, env = [WINE, runners / "runner.exe", library], wine_environment
        result = subprocess.run(
            [str(c) for c in command], input=script.text(), capture_output=True, text=True, cwd=cwd, env=env,
            timeout=600,
        )
        assert result.returncode == 0, f"{platform} runner failed ({result.returncode}): {result.stderr[-2000:]}"
        return result.stdout

    return run_on


def assert_same(linux, windows, what):
    """The two transcripts are equal line for line; on a difference, say where and by how
    much."""
    a, b = linux.splitlines(), windows.splitlines()
    for number, (x, y) in enumerate(zip(a, b)):
        if x != y:
            detail = ""
            wx, wy = x.split(), y.split()
            if wx[0] == wy[0] == "getr" and len(wx) == len(wy):
                detail = "; ".join(f"{real(p)!r} against {real(q)!r}" for p, q in zip(wx[2:], wy[2:]) if p != q)
            pytest.fail(f"{what}: line {number + 1} differs: linux64 {x!r}, win64 {y!r} {detail}")
    assert len(a) == len(b), f"{what}: {len(a)} lines on linux64, {len(b)} on win64"


def errors(transcript):
    """The statuses of the transcript's calls other than fmi2OK (0)."""
    return [line for line in transcript.splitlines()
            if not line.startswith(("log ", "instantiate ok", "free")) and line.split()[1] != "0"]


INSTANTANEOUS = ("bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement", "z1", "z2",
                 "v1", "v2", "roadPosition", "strut.force", "strut.topDisplacement")


def statistics(vrs):
    return [vr for name, vr in vrs.items()
            if name.startswith(("stats.", "comfort.", "analytic.")) and name not in (
                "stats.sampleCount", "comfort.class", "stats.interval", "stats.start")]


def read_outputs(script, slot, vrs):
    script.add("getr", slot, *[vrs[n] for n in INSTANTANEOUS])


def read_statistics(script, slot, vrs):
    script.add("getr", slot, *statistics(vrs))
    script.add("geti", slot, *[vrs[n] for n in ("stats.sampleCount", "comfort.class", "tire.liftOffCount",
                                                 "suspension.limitHits")])


def test_win64_default_experiment_is_bit_identical(run, guids, fmus, tmp_path):
    """The generated class B road at 20 m/s with the pulse, 5 s at 1 ms: every output after
    every step, the statistics at the end."""
    vrs = variables(fmus, "QuarterCar")
    script = Script(guids)
    script.start(0, "QuarterCar")
    for k in range(5000):
        script.step(0, k * 0.001, 0.001)
        read_outputs(script, 0, vrs)
    read_statistics(script, 0, vrs)
    linux = run("linux64", script, tmp_path)
    assert errors(linux) == [] and linux.count("\nstep 0") == 5000, linux[:2000]
    assert_same(linux, run("win64", script, tmp_path), "the default experiment")


def test_win64_external_road_with_input_derivatives(run, guids, fmus, tmp_path):
    """roadSource = 1: zg and actuator.force set before each uneven step with their first and
    second derivatives (ramped and quadratic inputs), outputs and their derivatives read."""
    vrs = variables(fmus, "QuarterCar")
    zg, force = vrs["zg"], vrs["actuator.force"]
    script = Script(guids)
    script.start(0, "QuarterCar", integers=[(vrs["roadSource"], 1)], stop=3.0)
    t, k = 0.0, 0
    while t < 2.0:
        h = (0.5, 1.0, 2.5)[k % 3] * 1e-3
        w = 2 * math.pi * 1.7
        script.set_reals(0, [(zg, 0.02 * math.sin(w * t)), (force, 300 * math.cos(3 * w * t))])
        script.add("inder", 0, 1, zg, bits(0.02 * w * math.cos(w * t)), force, bits(-900 * w * math.sin(3 * w * t)))
        script.add("inder", 0, 2, zg, bits(-0.02 * w * w * math.sin(w * t)),
                   force, bits(-2700 * w * w * math.cos(3 * w * t)))
        script.step(0, t, h)
        read_outputs(script, 0, vrs)
        script.add("outder", 0, 1, vrs["bodyAcceleration"], vrs["tireDynamicLoad"])
        script.add("outder", 0, 2, vrs["bodyAcceleration"], vrs["tireDynamicLoad"])
        t += h
        k += 1
    read_statistics(script, 0, vrs)
    linux = run("linux64", script, tmp_path)
    assert errors(linux) == [], errors(linux)[:5]
    assert_same(linux, run("win64", script, tmp_path), "the external road")


def test_saved_states_cross_between_linux64_and_win64(run, guids, fmus, tmp_path):
    """A state serialized on one platform is the same bytes as on the other, deserializes on
    the other, and steps on there exactly as the run that saved it goes on."""
    vrs = variables(fmus, "QuarterCar")

    def second_second(script):
        """Steps 1 to 2 s, every output after every step, then the statistics."""
        for k in range(1000, 2000):
            script.step(0, k * 0.001, 0.001)
            read_outputs(script, 0, vrs)
        read_statistics(script, 0, vrs)
        return script

    def saving(path):
        script = Script(guids)
        script.start(0, "QuarterCar", reals=[(vrs["speed"], 17.0)], stop=2.0)
        for k in range(1000):
            script.step(0, k * 0.001, 0.001)
        script.add("save", 0, path)
        return second_second(script)

    def loading(path):
        script = Script(guids)
        script.start(0, "QuarterCar", stop=2.0)
        script.add("load", 0, path)
        return second_second(script)

    saved = {p: run(p, saving(f"{p}.state"), tmp_path) for p in ("linux64", "win64")}
    assert_same(saved["linux64"], saved["win64"], "the saving runs")
    assert (tmp_path / "linux64.state").read_bytes() == (tmp_path / "win64.state").read_bytes()
    continued = saved["linux64"][saved["linux64"].index("save 0 "):].split("\n", 1)[1]
    for saver, loader in (("linux64", "win64"), ("win64", "linux64")):
        loaded = run(loader, loading(f"{saver}.state"), tmp_path)
        assert errors(loaded) == [], errors(loaded)[:5]
        restored = loaded[loaded.index("load 0 "):].split("\n", 1)[1]
        # The restore logs its time; the rest is the saving run's continuation, bit for bit.
        restored = "\n".join(line for line in restored.split("\n") if not line.startswith("log "))
        assert_same(continued, restored, f"saved on {saver}, restored on {loader}")


def test_win64_refusals_log_the_same_messages(run, guids, fmus, tmp_path):
    """Bad values are refused with fmi2Error and the same message through the logger on both."""
    vrs = variables(fmus, "QuarterCar")
    script = Script(guids)
    script.add("instantiate", 0, "car", guids["QuarterCar"])
    script.add("instantiate", 1, "car", "{00000000-0000-0000-0000-000000000000}")
    script.add("setup", 0, bits(0.0), bits(5.0))
    script.add("enter", 0)
    script.set_reals(0, [(vrs["m2"], -320.0)])
    script.set_reals(0, [(vrs["ks"], math.nan)])
    script.add("seti", 0, vrs["roadSource"], 7)
    script.set_reals(0, [(9999, 1.0)])
    script.add("exit", 0)
    script.set_reals(0, [(vrs["speed"], math.inf)])
    script.step(0, 0.5, 0.001)
    script.add("load", 0, "corrupt.state")
    (tmp_path / "corrupt.state").write_bytes(b"QuarterCar state" + bytes(200))
    linux = run("linux64", script, tmp_path)
    refused = [line for line in linux.splitlines() if line.startswith("log 3")]
    assert len(refused) == 8, linux
    assert "m2 = -320" in refused[1] and "ks = NaN" in refused[2] and "speed = inf" in refused[5], refused
    assert_same(linux, run("win64", script, tmp_path), "the refusals")


def test_win64_two_instances_at_once(run, guids, fmus, tmp_path):
    """Two instances of the DLL in one process, on different seeds and speeds, stepped in turn."""
    vrs = variables(fmus, "QuarterCar")
    script = Script(guids)
    script.start(0, "QuarterCar", integers=[(vrs["road.seed"], 1)], stop=2.0, name="frontLeft")
    script.start(1, "QuarterCar", integers=[(vrs["road.seed"], 2)], reals=[(vrs["speed"], 8.0)], stop=2.0,
                 name="frontRight")
    for k in range(1000):
        for slot in (0, 1):
            script.step(slot, k * 0.002, 0.002)
            read_outputs(script, slot, vrs)
    read_statistics(script, 0, vrs)
    read_statistics(script, 1, vrs)
    script.add("free", 0)
    script.add("free", 1)
    linux = run("linux64", script, tmp_path)
    assert errors(linux) == [], errors(linux)[:5]
    assert_same(linux, run("win64", script, tmp_path), "two instances")


def test_win64_vehicle_body_with_ramped_forces(run, guids, fmus, tmp_path):
    """VehicleBody.fmu's own win64 binary under four ramped corner forces."""
    vrs = variables(fmus, "VehicleBody")
    corners = ("frontLeft", "frontRight", "rearLeft", "rearRight")
    script = Script(guids)
    script.start(0, "VehicleBody", stop=3.0)
    outputs = [vr for name, vr in vrs.items() if name.endswith((".velocity", ".displacement")) or name in (
        "heave", "pitch", "roll", "heaveVelocity", "pitchRate", "rollRate", "heaveAcceleration",
        "pitchAcceleration", "rollAcceleration", "seat.acceleration", "comfort.weightedAcceleration")]
    for k in range(2000):
        t = k * 0.001
        forces = [400 * math.sin(2 * math.pi * (1.1 + 0.3 * i) * t + i) for i in range(4)]
        slopes = [400 * 2 * math.pi * (1.1 + 0.3 * i) * math.cos(2 * math.pi * (1.1 + 0.3 * i) * t + i)
                  for i in range(4)]
        script.set_reals(0, [(vrs[f"{c}.force"], f) for c, f in zip(corners, forces)])
        script.add("inder", 0, 1, *[w for c, d in zip(corners, slopes) for w in (vrs[f"{c}.force"], bits(d))])
        script.step(0, t, 0.001)
        script.add("getr", 0, *outputs)
    script.add("getr", 0, vrs["comfort.weightedRms"], vrs["comfort.vdv"])
    script.add("geti", 0, vrs["stats.sampleCount"], vrs["comfort.class"])
    linux = run("linux64", script, tmp_path, model="VehicleBody")
    assert errors(linux) == [], errors(linux)[:5]
    assert_same(linux, run("win64", script, tmp_path, model="VehicleBody"), "VehicleBody")


def linux64_exports(fmus, model):
    """The fmi2 functions the linux64 binary exports (tests/python/test_fmu.py checks them
    against the standard's 44): the other platforms must export exactly these."""
    library = fmus[model][1] / "binaries" / "linux64" / f"{model}.so"
    names = tool("llvm-nm", "-D", "--defined-only", "--just-symbol-name", library).split()
    assert len(names) == FMI2_EXPORTS and all(n.startswith("fmi2") for n in names), names
    return sorted(names)


def tool(name, *arguments):
    return subprocess.run([f"{LLVM}/{name}", *map(str, arguments)], capture_output=True, text=True,
                          check=True).stdout


@pytest.mark.parametrize("model", MODELS)
def test_win64_dll_exports_and_imports(fmus, model):
    """The DLL exports exactly the 44 fmi2 functions and imports only Windows' own DLLs (no
    MinGW runtime to ship beside it)."""
    dll = fmus[model][1] / "binaries" / "win64" / f"{model}.dll"
    dump = tool("llvm-objdump", "-p", dll)
    exports = sorted(re.findall(r"^\s+\d+\s+0x[0-9a-f]+\s+(\w+)$", dump, re.M))
    assert exports == linux64_exports(fmus, model), exports
    imports = sorted(set(name.lower() for name in re.findall(r"DLL Name: (\S+)", dump)))
    system = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll", "bcryptprimitives.dll",
              "api-ms-win-core-synch-l1-2-0.dll"}
    assert set(imports) <= system, imports


@pytest.mark.parametrize("model", MODELS)
def test_darwin64_universal_binary(fmus, model):
    """darwin64, inspected without running it: one universal Mach-O with an x86_64 and an arm64
    slice, each exporting exactly the fmi2 functions, linking only libSystem, with the minimum
    macOS the documentation states (10.12 on Intel, 11.0 on Apple silicon)."""
    dylib = fmus[model][1] / "binaries" / "darwin64" / f"{model}.dylib"
    assert dylib.read_bytes()[:4] == bytes.fromhex("cafebabe"), "not a universal (fat) Mach-O"
    assert sorted(tool("llvm-lipo", "-archs", dylib).split()) == ["arm64", "x86_64"]
    for arch, minimum in (("x86_64", "10.12"), ("arm64", "11.0")):
        exports = tool("llvm-nm", f"--arch={arch}", "--extern-only", "--defined-only", "--just-symbol-name", dylib)
        # Mach-O prefixes C names with an underscore. The symbol table and the exports trie
        # (what dyld looks names up in) both hold exactly the fmi2 functions.
        assert sorted(name.removeprefix("_") for name in exports.split()) == linux64_exports(fmus, model), arch
        trie = tool("llvm-objdump", "--macho", "--exports-trie", f"--arch={arch}", dylib)
        exported = re.findall(r"^0x[0-9a-fA-F]+\s+_(\w+)$", trie, re.M)
        assert sorted(exported) == linux64_exports(fmus, model), arch
        # The library's own name first, then what it links.
        libraries = tool("llvm-objdump", "--macho", "--dylibs-used", f"--arch={arch}", dylib).splitlines()[1:]
        names = [line.split()[0] for line in libraries if line.strip()]
        assert names == ["@rpath/libquartercar.dylib", "/usr/lib/libSystem.B.dylib"], names
        # The minimum macOS: LC_BUILD_VERSION (for the platform macOS), or for a minimum before
        # 10.14 its older form LC_VERSION_MIN_MACOSX, which is what Apple's linker writes too.
        commands = tool("llvm-objdump", "--macho", "--private-headers", f"--arch={arch}", dylib).split("Load command")
        minimums = [re.search(r"minos (\S+)", c).group(1) for c in commands
                    if "LC_BUILD_VERSION" in c and re.search(r"platform macos\b", c)]
        minimums += [re.search(r"version (\S+)", c).group(1) for c in commands if "LC_VERSION_MIN_MACOSX" in c]
        assert minimums == [minimum], (arch, minimums)


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_and_lists_three_platforms(fmus, model):
    path = str(fmus[model][0])
    assert fmpy.validation.validate_fmu(path) == []
    assert sorted(fmpy.supported_platforms(path)) == ["darwin64", "linux64", "win64"]
    with zipfile.ZipFile(path) as archive:
        names = archive.namelist()
        documentation = archive.read("documentation/index.html").decode()
    assert sorted(n for n in names if n.startswith("binaries/")) == [
        f"binaries/darwin64/{model}.dylib", f"binaries/linux64/{model}.so", f"binaries/win64/{model}.dll"]
    for platform in ("linux64", "win64", "darwin64"):
        assert f"<td><code>{platform}</code></td>" in documentation


def test_the_linux64_binary_is_the_one_of_the_linux_only_fmu(fmus):
    """The all-platform FMU adds binaries; the contract and the linux64 binary are unchanged."""
    linux_only = ROOT / "target" / "fmu" / "QuarterCar.fmu"
    with zipfile.ZipFile(linux_only) as a, zipfile.ZipFile(fmus["QuarterCar"][0]) as b:
        for name in ("modelDescription.xml", "binaries/linux64/QuarterCar.so"):
            assert a.read(name) == b.read(name), name
