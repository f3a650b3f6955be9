"""Controller FMUs that the tests put in place of our ABS.

- `pythonfmu_brake`: ConstantBrake.fmu, built with pythonfmu from pythonfmu_brake.py beside this
  file (800 N m on every wheel); its binary needs libpython in the process (`libpython`).
- `third_party_brake`: ThirdPartyBrake.fmu, the plain C FMU of tests/fixtures (its own variable
  names, coupled through examples/third_party_brake.map), compiled with $CC.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import zipfile

PYTHONFMU_SOURCE = pathlib.Path(__file__).with_name("pythonfmu_brake.py")


def libpython() -> str:
    """The running interpreter's shared library, as docs/study.md finds it (for LD_PRELOAD)."""
    return os.path.join(str(sysconfig.get_config_var("LIBDIR")), str(sysconfig.get_config_var("INSTSONAME")))


def pythonfmu_brake(folder: pathlib.Path) -> pathlib.Path:
    """ConstantBrake.fmu built into `folder` (the slave class names the FMU); needs pythonfmu."""
    script = folder / "ConstantBrake.py"
    shutil.copy(PYTHONFMU_SOURCE, script)
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(script), "-d", str(folder)],
                   check=True, capture_output=True)
    return folder / "ConstantBrake.fmu"


def third_party_brake(folder: pathlib.Path, fixtures: pathlib.Path) -> str:
    """ThirdPartyBrake.fmu built into `folder` from ThirdPartyBrake.c and .xml in `fixtures`."""
    so = os.path.join(str(folder), "ThirdPartyBrake.so")
    subprocess.run([os.environ.get("CC", "cc"), "-shared", "-fPIC", "-O2", "-o", so,
                    os.path.join(str(fixtures), "ThirdPartyBrake.c"), "-lm"], check=True)
    fmu = os.path.join(str(folder), "ThirdPartyBrake.fmu")
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(os.path.join(str(fixtures), "ThirdPartyBrake.xml"), "modelDescription.xml")
        z.write(so, "binaries/linux64/ThirdPartyBrake.so")
    return fmu
