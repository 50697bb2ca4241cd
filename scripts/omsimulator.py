"""OMSimulator (OpenModelica's co-simulation tool) from Python: its command line on an FMU or
an .ssp, and its result files. The tests and ./scripts/vehicle use the copy that
./scripts/test unpacks from vendor/omsimulator/ into target/omsimulator/."""

import os
import pathlib
import subprocess
import zipfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
HOME = pathlib.Path(os.environ.get("QUARTERCAR_OMSIMULATOR", ROOT / "target" / "omsimulator")).resolve()
SCHEMAS = HOME / "lib" / "x86_64-linux-gnu" / "OMSimulator" / "schema" / "ssp"


def run(target, workdir, *options, timeout=600):
    """OMSimulator's command line on an FMU or .ssp, from a scratch folder (it writes its
    temporary folder into the working directory). Returns the completed process."""
    executable = HOME / "bin" / "OMSimulator"
    if not executable.exists():
        raise FileNotFoundError(f"{executable} is missing: ./scripts/test unpacks it from vendor/omsimulator/")
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    return subprocess.run([str(executable), str(pathlib.Path(target).resolve()), *options], cwd=workdir,
                          capture_output=True, text=True, timeout=timeout)


def problems(result):
    """The warnings and errors OMSimulator printed, other than the FMUs' own warnings."""
    return [line for line in (result.stdout + result.stderr).splitlines()
            if line.startswith(("warning", "error")) and "logStatusWarning" not in line]


def read_mat(path):
    """A result file (the transposed Dymola format, doubles; the CSV keeps 12 digits): {signal
    name: values}, one value per communication time. OMSimulator writes two rows for each time
    (and a few at the stop time, which its sum of steps reaches within rounding); the last of
    each is kept."""
    import scipy.io

    mat = scipy.io.loadmat(str(path), chars_as_strings=False)
    names = ["".join(mat["name"][:, i]).rstrip() for i in range(mat["name"].shape[1])]
    info, data = mat["dataInfo"], mat["data_2"]
    time = data[0]
    keep = np.append(np.abs(np.diff(time)) > 1e-9 * max(abs(time[-1]), 1.0), True)
    out = {}
    for i, name in enumerate(names):
        matrix, row = info[0, i], info[1, i]
        sign = -1.0 if row < 0 else 1.0
        if matrix == 1:
            out[name] = np.full(keep.sum(), sign * mat["data_1"][abs(row) - 1, 0])
        else:
            out[name] = sign * data[abs(row) - 1][keep]
    return out


def pack(ssd_text, files, path):
    """An .ssp: the system structure `ssd_text` as SystemStructure.ssd, and `files` (FMUs,
    tables, OSP descriptions) under resources/."""
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("SystemStructure.ssd", ssd_text)
        for file in files:
            archive.write(file, f"resources/{pathlib.Path(file).name}")
    return path
