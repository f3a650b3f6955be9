"""docs/interfaces.md against modelDescription/*.xml: every documented signal
and parameter exists in the FMUs it names with the documented causality and
type, and every variable of the three project FMUs is documented there.

Names in a table cell are the backticked tokens: `_fL` after `wheel_speed_fR`
stands for `wheel_speed_fL`; a name with `*` matches every variable it globs.
"""

from __future__ import annotations

import fnmatch
import pathlib
import re
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "interfaces.md"
FMUS = ("CrashPlant", "AbsController", "ActiveSuspension")
SHORT = {"ABS": "AbsController", "ActiveSuspension": "ActiveSuspension",
         "both": ("AbsController", "ActiveSuspension")}

# (fmu, name) -> (causality, type)
Variables = dict[tuple[str, str], tuple[str, str]]


def variables() -> Variables:
    """Every ScalarVariable of the project FMUs' modelDescription files."""
    out: Variables = {}
    for fmu in FMUS:
        root = ET.parse(ROOT / "modelDescription" / f"{fmu}.xml").getroot()
        for sv in root.iter("ScalarVariable"):
            out[(fmu, sv.get("name"))] = (sv.get("causality", "local"), sv[0].tag)
    return out


def names(cell: str) -> list[str]:
    """The variable names of a table cell, shorthands expanded."""
    out: list[str] = []
    for tok in re.findall(r"`([^`]+)`", cell):
        if tok.startswith("_") and out:
            tok = out[-1].rsplit("_", 1)[0] + tok
        out.append(tok)
    return out


def tables(text: str) -> list[tuple[list[str], list[list[str]]]]:
    """The markdown tables of the page: (header cells, rows of cells)."""
    found, current = [], None
    for line in text.splitlines():
        if not line.startswith("|"):
            current = None
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if current is None:
            current = (cells, [])
            found.append(current)
        elif not set("".join(cells)) <= set("-: "):
            current[1].append(cells)
    return found


def claims() -> list[tuple[str, str, str, str]]:
    """What the page says: (fmu, name or glob, causality, type) for each name."""
    out = []
    for header, rows in tables(DOC.read_text()):
        head = header[0]
        for row in rows:
            if head.startswith("name (plant output"):
                for n in names(row[0]):
                    out.append(("CrashPlant", n, "output", "Real"))
                    for who in row[3].split(","):
                        out.append((SHORT[who.strip()], n, "input", "Real"))
            elif head.startswith("name (controller output"):
                for n in names(row[0]):
                    out.append(("CrashPlant", n, "input", "Real"))
                    out.append((SHORT[row[3].strip()], n, "output", "Real"))
            elif head == "FMU":
                kind = row[2]
                causality = next(c for c in ("parameter", "input", "output") if c in kind)
                vtype = next((t for t in ("Integer", "Boolean", "String") if t in kind), "Real")
                fmus = SHORT.get(row[0], row[0])
                for fmu in fmus if isinstance(fmus, tuple) else (fmus,):
                    for n in names(row[1]):
                        out.append((fmu, n, causality, vtype))
            else:
                raise AssertionError(f"a table of docs/interfaces.md the test does not know: {header}")
    return out


def matching(vs: Variables, fmu: str, pattern: str) -> list[str]:
    """Names of `fmu`'s variables that the documented name stands for."""
    return [n for (f, n) in vs if f == fmu and fnmatch.fnmatchcase(n, pattern)]


def test_every_documented_name_exists_with_its_causality_and_type() -> None:
    vs = variables()
    wrong = []
    for fmu, pattern, causality, vtype in claims():
        assert fmu in FMUS, f"unknown FMU {fmu!r} in docs/interfaces.md"
        found = matching(vs, fmu, pattern)
        if not found:
            wrong.append(f"{fmu}.{pattern}: no such variable")
        for n in found:
            if vs[(fmu, n)] != (causality, vtype):
                wrong.append(f"{fmu}.{n}: documented {causality} {vtype}, is {vs[(fmu, n)]}")
    assert not wrong, "\n".join(wrong)


def test_every_variable_is_documented() -> None:
    vs = variables()
    documented = set()
    for fmu, pattern, _, _ in claims():
        documented.update((fmu, n) for n in matching(vs, fmu, pattern))
    missing = sorted(f"{f}.{n}" for (f, n) in vs if (f, n) not in documented)
    assert not missing, "not in docs/interfaces.md: " + ", ".join(missing)


@pytest.mark.parametrize("cell, expected", [
    ("`wheel_speed_fR`, `_fL`, `_rR`", ["wheel_speed_fR", "wheel_speed_fL", "wheel_speed_rR"]),
    ("`pitch`", ["pitch"]),
    ("no names", []),
])
def test_names_of_a_cell(cell: str, expected: list[str]) -> None:
    assert names(cell) == expected


def test_a_signal_the_fmus_lack_is_caught() -> None:
    vs = variables()
    assert not matching(vs, "ActiveSuspension", "susp_defl_rate_fR")
    assert matching(vs, "CrashPlant", "susp_defl_rate_*")
