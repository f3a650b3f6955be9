"""The study binary's outputs from real studies (issue #28, gaps 2 and 5).

- A study in which some runs fail: its exit status, the report's and the
  page's "Failed runs" sections, and every other output still written for
  the runs that did not fail.
- The page's numbers: every model value in index.html's tables (the paper's
  Table 2 and the offset row of Table 3) is study.csv's value of that run at
  the page's 4 significant digits, with the relative error and the colour
  that value gives; every cell of a run the study did not make says "not
  run"; the impact conditions table is runs.csv's.
"""
import csv
import html.parser
import math
import os
import re
import subprocess

import pytest

# study.csv's columns of the page's metric titles
COLUMN_OF_TITLE = {
    "max deformation (m)": "max_deformation_m",
    "max deformation, impacted side (m)": "max_deformation_m",
    "max deceleration (g)": "max_deceleration_g",
    "max pitch (deg)": "max_pitch_deg",
    "max pitch acceleration (deg/s^2)": "max_pitch_acc_deg_s2",
    "max yaw (deg)": "max_yaw_deg",
    "max yaw rate (deg/s)": "max_yaw_rate_deg_s",
    "max yaw acceleration (deg/s^2)": "max_yaw_acc_deg_s2",
}
CASE_OF_LABEL = {"free rolling": "free_rolling", "ABS": "abs", "ABS + anti-pitch": "anti_pitch",
                 "ABS + under-pitch": "under_pitch"}
PAGE_SPEEDS = [25.0, 40.0, 55.0, 70.0, 85.0]
RUN_SPEEDS = "25,70"


def study(study_bin, fmus_dir, out, *args):
    return subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out), "--no-figures", *args],
                          capture_output=True, text=True)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class Tables(html.parser.HTMLParser):
    """Every <table> of a page, each with the <h2>/<h3> heading before it: rows of
    (text, class) cells."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tables, self.heading, self._in = [], "", None
        self._text, self._cls, self._row = None, None, None

    def handle_starttag(self, tag, attrs):
        if tag in ("h2", "h3"):
            self._in, self._text = tag, ""
        elif tag == "table":
            self.tables.append((self.heading, []))
        elif tag == "tr" and self.tables:
            self._row = []
            self.tables[-1][1].append(self._row)
        elif tag in ("td", "th") and self._row is not None:
            self._text, self._cls = "", dict(attrs).get("class")

    def handle_endtag(self, tag):
        if tag in ("h2", "h3") and self._in == tag:
            self.heading, self._in = self._text.strip(), None
            self._text = None
        elif tag in ("td", "th") and self._row is not None and self._text is not None:
            self._row.append((self._text.replace("\xa0", " ").strip(), self._cls))
            self._text = None
        elif tag == "table":
            self._row = None

    def handle_data(self, data):
        if self._text is not None:
            self._text += data


def page_tables(out):
    p = Tables()
    with open(os.path.join(str(out), "index.html")) as f:
        p.feed(f.read())
    return p.tables


CELL = re.compile(r"^(?P<model>\S+) / (?P<paper>\S+) \((?P<err>[+-]\d+\.\d) %\)$")
NOT_RUN = re.compile(r"^not run / (?P<paper>\S+)$")


def shown_at_4_digits(shown, value):
    """The page shows `value` to 4 significant digits (to the units above 9999)."""
    unit = 10.0 ** max(math.floor(math.log10(abs(value))) - 3, 0) if value else 1.0
    return abs(float(shown) - value) <= 0.5 * unit * (1 + 1e-9)


def tolerance(scenario, case, column):
    """The page's legends: Table 2 deformation and deceleration 3 %, maximum pitch 10 %, pitch
    acceleration 10 % for free rolling only; the offset row 3 % and 10 % for the others."""
    if column in ("max_deformation_m", "max_deceleration_g"):
        return 0.03
    if scenario == "full" and column == "max_pitch_acc_deg_s2" and case != "free_rolling":
        return None
    return 0.10


def check_cell(text, cls, row, scenario, case, column):
    if row is None:
        assert NOT_RUN.match(text) and cls == "none", (scenario, case, column, text, cls)
        return 0
    m = CELL.match(text)
    assert m, (scenario, case, column, text)
    value, paper = float(row[column]), float(m["paper"])
    assert shown_at_4_digits(m["model"], value), (scenario, case, column, text, value)
    err = (value - paper) / paper * 100
    # the page's error is against the paper's exact value, the cell shows
    # that value at 4 significant digits: up to 0.005 % of it apart
    slack = 0.05 + 100 * 5e-4 * abs(value / paper)
    assert float(m["err"]) == pytest.approx(0.0 if abs(err) < 0.05 else err, abs=slack), (text, err)
    tol = tolerance(scenario, case, column)
    want = "free" if tol is None else ("in" if abs(value / paper - 1) <= tol else "out")
    assert cls == want, (scenario, case, column, text, cls, want)
    return 1


@pytest.fixture(scope="module")
def real_study(study_bin, fmus_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    r = study(study_bin, fmus_dir, out, "--speeds", RUN_SPEEDS)
    assert r.returncode == 0, r.stderr
    return out


def test_the_pages_cells_are_study_csv_of_a_real_study(real_study):
    rows = {(r["scenario"], r["case"], float(r["speed_kmh"])): r for r in read_csv(real_study / "study.csv")}
    assert len(rows) == 16  # 2 scenarios x 4 cases x 2 speeds
    tables = page_tables(real_study)
    table2 = [(h, t) for h, t in tables if h in COLUMN_OF_TITLE and t[0][0][0] == "case"]
    assert [h for h, _ in table2] == ["max deformation (m)", "max deceleration (g)", "max pitch (deg)",
                                      "max pitch acceleration (deg/s^2)"]
    checked = 0
    for title, t in table2:
        assert [c for c, _ in t[0][1:]] == ["%g km/h" % v for v in PAGE_SPEEDS]
        assert [r[0][0] for r in t[1:]] == list(CASE_OF_LABEL)
        for r in t[1:]:
            case = CASE_OF_LABEL[r[0][0]]
            for (text, cls), v in zip(r[1:], PAGE_SPEEDS):
                checked += check_cell(text, cls, rows.get(("full", case, v)), "full", case, COLUMN_OF_TITLE[title])
    assert checked == 4 * 4 * 2  # every full-frontal run's 4 metrics
    # (the animations' pick tables have headings "Full/Offset frontal impact" too)
    offset = next(t for h, t in tables if h.startswith("Offset frontal impact, free rolling"))
    assert [r[0][0] for r in offset[1:]] == ["max deformation, impacted side (m)", "max deceleration (g)",
                                             "max pitch (deg)", "max pitch acceleration (deg/s^2)",
                                             "max yaw (deg)", "max yaw acceleration (deg/s^2)"]
    for r in offset[1:]:
        for (text, cls), v in zip(r[1:], PAGE_SPEEDS):
            checked += check_cell(text, cls, rows.get(("offset", "free_rolling", v)), "offset", "free_rolling",
                                  COLUMN_OF_TITLE[r[0][0]])
    assert checked == 32 + 6 * 2


def test_the_pages_impact_conditions_are_runs_csv(real_study):
    runs = read_csv(real_study / "runs.csv")
    (t,) = [t for h, t in page_tables(real_study) if h == "Impact conditions of every run"]
    assert [c for c, _ in t[0]] == ["scenario", "case", "speed (km/h)", "v0 (m/s)", "d0 (m)", "impact time (s)",
                                    "impact speed error (m/s)", "end (s)", "at rest"]
    assert len(t) - 1 == len(runs) == 16
    for (sc, case, speed, v0, d0, ti, err, end, rest), r in zip(([c for c, _ in row] for row in t[1:]), runs):
        assert (sc, case, float(speed)) == (r["scenario"], r["case"], float(r["speed_kmh"]))
        assert float(v0) == pytest.approx(float(r["v0_m_s"]), abs=5e-5)
        assert float(d0) == pytest.approx(float(r["d0_m"]), abs=5e-5)
        assert float(ti) == pytest.approx(float(r["impact_time_s"]), abs=5e-7)
        assert float(err) == pytest.approx(float(r["impact_speed_error_m_s"]), abs=0.05 * abs(float(err)) + 1e-12)
        assert float(end) == pytest.approx(float(r["end_time_s"]), abs=5e-4)
        assert rest == "yes" if r["came_to_rest"] == "true" else rest.startswith("no"), (rest, r["came_to_rest"])


# ---- a study with failing runs ----
FAILING = ["--scenarios", "full,offset", "--cases", "free_rolling,under_pitch", "--speeds", RUN_SPEEDS,
           "--set", "suspension.pitch_error_range=0"]
# within the description's range (min 0), so the study starts; the FMU's
# own check refuses it when a run instantiates the suspension
REFUSAL = "pitch_error_range and pitch_rate_range must be"  # then "> 0" (escaped in HTML)


@pytest.fixture(scope="module")
def failing_study(study_bin, fmus_dir, tmp_path_factory):
    """Under-pitch runs fail: the suspension FMU refuses a zero fuzzy range at initialization (the
    description's min is 0, so the study's check before any run lets it pass); free rolling has no
    suspension and runs."""
    out = tmp_path_factory.mktemp("failing")
    return study(study_bin, fmus_dir, out, *FAILING), out


FAILED = ["%s under_pitch %s km/h" % (s, v) for s in ("full", "offset") for v in RUN_SPEEDS.split(",")]


def test_a_study_with_failing_runs_exits_non_zero_and_says_how_many(failing_study):
    r, _ = failing_study
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "study: 4 of 8 runs failed (listed in report.md)" in r.stderr
    for job in FAILED:
        assert "%s: FAILED: " % job in r.stdout and REFUSAL in r.stdout


def test_the_report_and_the_page_list_every_failed_run_with_its_reason(failing_study):
    _, out = failing_study
    md = (out / "report.md").read_text()
    section = md.split("## Failed runs\n\n", 1)[1].split("\n\n", 1)[0].splitlines()
    assert [line.split(":", 1)[0] for line in section] == ["- " + j for j in FAILED]
    assert all(REFUSAL in line for line in section), section
    page = (out / "index.html").read_text()
    items = re.findall(r'<li class="fail">([^<]*)</li>', page.split("<h2>Failed runs</h2>", 1)[1].split("</ul>")[0])
    assert [i.split(":", 1)[0] for i in items] == FAILED
    assert all(REFUSAL in i for i in items)


def test_the_runs_that_did_not_fail_have_all_their_outputs(failing_study):
    _, out = failing_study
    ok = {("full", "free_rolling", 25.0), ("full", "free_rolling", 70.0), ("offset", "free_rolling", 25.0),
          ("offset", "free_rolling", 70.0)}
    for name in ("study.csv", "runs.csv"):
        rows = read_csv(out / name)
        assert {(r["scenario"], r["case"], float(r["speed_kmh"])) for r in rows} == ok, name
        assert len(rows) == 4
    assert sorted(os.listdir(out / "histories")) == sorted("%s_%s_%gkmh.csv" % k for k in ok)
    assert sorted(os.listdir(out / "animations")) == sorted("%s_%s_%gkmh.svg" % k for k in ok)
    assert os.listdir(out / "ssp") == ["free_rolling.ssp"]  # no SSP of a case whose runs all failed
    prov = (out / "provenance.csv").read_text()
    assert "suspension.pitch_error_range" in prov
    # the page's tables: the runs that failed are "not run"
    page = (out / "index.html").read_text()
    assert "<h2>Failed runs</h2>" in page
    rows = {(r["scenario"], r["case"], float(r["speed_kmh"])): r for r in read_csv(out / "study.csv")}
    (deformation,) = [t for h, t in page_tables(out) if h == "max deformation (m)"]
    (under,) = [r for r in deformation[1:] if r[0][0] == "ABS + under-pitch"]
    assert all(NOT_RUN.match(text) for text, _ in under[1:])
    (free,) = [r for r in deformation[1:] if r[0][0] == "free rolling"]
    for (text, cls), v in zip(free[1:], PAGE_SPEEDS):
        check_cell(text, cls, rows.get(("full", "free_rolling", v)), "full", "free_rolling", "max_deformation_m")
