//! results/index.html: one static page (no server, no network, no script)
//! with the model-against-paper tables coloured by tolerance, the checks,
//! the impact conditions, every figure per impact speed and the animation
//! of every run. Built from the same rows, runs and checks as report.md.

use super::cases::{Case, Scenario, Who};
use super::checks::{self, Miss};
use super::paper::{TABLE2, TABLE2_SPEEDS, TABLE3_FREE_ROLLING};
use super::report::{
    headline_rows, headline_title, impact_cells, off_speed, off_speed_text, offset_rows,
    paper_value, relative_error, sig4, IMPACT_COLUMNS, OFFSET_COLUMNS, OFFSET_TABLE_TITLE,
};
use super::run::{RunResult, SPEED_REQUIRED};
use super::table::Row;

/// What the page shows; paths are relative to the page.
pub struct Page<'a> {
    pub rows: &'a [Row],
    pub runs: &'a [RunResult],
    pub failures: &'a [String],
    pub figures: &'a [String],
    pub animations: &'a [String],
    pub step: f64,
    pub wall_time_s: f64,
    /// The free-rolling rows in both of the plant's formulations.
    pub formulations: Option<&'a super::formulations::Comparison>,
    /// Which controllers ran (a user's FMU is labelled by its name).
    pub who: &'a Who,
}

/// Text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            _ => o.push(c),
        }
    }
    o
}

const STYLE: &str = "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:1.5em auto;max-width:1360px;padding:0 1em;color:#222;line-height:1.4}\
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.74em;display:block;overflow-x:auto;max-width:100%}th,td{border:1px solid #bbb;padding:.25em .5em;text-align:right}td span{white-space:nowrap}table.prov td{white-space:normal;word-break:break-all}th{white-space:nowrap}\
th:first-child,td:first-child{text-align:left}th{background:#eee}td.in{background:#d9f0d3}td.out{background:#f8c9c4}td.ref{background:#deebf7}\
td.free{background:#f4f4f4}td.none{color:#888}img{max-width:100%;border:1px solid #ddd;margin:.3em 0}\
details{margin:.4em 0}summary{cursor:pointer;font-weight:bold}.legend span{padding:0 .5em;margin-right:.5em}\
li.fail{color:#a50f15}.figs{display:grid;grid-template-columns:1fr 1fr;gap:.5em}\
.anims input{display:none}.anims label{cursor:pointer;padding:0 .4em;text-decoration:underline}\
.panels figure{display:none;margin:0}figcaption{font-size:.75em;color:#666}";

fn row_of<'a>(rows: &'a [Row], scenario: &str, case: Case, speed: f64) -> Option<&'a Row> {
    rows.iter()
        .find(|r| r.scenario == scenario && r.case == case.name() && r.speed_kmh == speed)
}

/// A model-against-paper cell, coloured by its tolerance; the two halves
/// ("model / paper" and "(error)") may wrap onto two lines, so that the
/// tables fit the window.
fn cell(model: Option<f64>, paper: f64, tolerance: Option<f64>) -> String {
    let Some(m) = model else {
        return format!("<td class=\"none\">not run / {}</td>", paper_value(paper));
    };
    let class = match tolerance {
        Some(t) if (m / paper - 1.0).abs() <= t => "in",
        Some(_) => "out",
        None => "free",
    };
    cell_text(class, m, paper, "")
}

fn cell_text(class: &str, m: f64, paper: f64, note: &str) -> String {
    format!(
        "<td class=\"{class}\"><span>{} / {}</span> <span>({}{note})</span></td>",
        sig4(m),
        paper_value(paper),
        relative_error(m, paper).replace(' ', "&nbsp;")
    )
}

/// A cell of a user's controller: the paper's value as a reference, not
/// coloured by the paper's tolerance.
fn reference_cell(model: Option<f64>, paper: f64) -> String {
    match model {
        Some(m) => cell_text("ref", m, paper, ", reference"),
        None => cell(None, paper, None),
    }
}

fn speed_header(first: &str) -> String {
    let mut s = format!("<tr><th>{first}</th>");
    for v in TABLE2_SPEEDS {
        s.push_str(&format!("<th>{v} km/h</th>"));
    }
    s.push_str("</tr>");
    s
}

fn table2(rows: &[Row], who: &Who) -> String {
    let mut s = String::from(
        "<h2>Full frontal impact against the paper's Table 2</h2>\
         <p class=\"legend\">Each cell: model / paper (relative error). \
         <span class=\"in\" style=\"background:#d9f0d3\">inside its tolerance</span>\
         <span style=\"background:#f8c9c4\">outside</span>\
         <span style=\"background:#f4f4f4\">no tolerance</span>",
    );
    if who.users().is_some() {
        s.push_str(
            "<span style=\"background:#deebf7\">a user's controller: the paper's value as a reference, not judged</span>",
        );
    }
    s.push_str(
        " (deformation and deceleration 3 %, maximum pitch 10 %, pitch acceleration 10 % for free rolling; \
         docs/paper-checks.md).</p>",
    );
    for (metric, paper) in TABLE2 {
        s.push_str(&format!(
            "<h3>{}</h3><table>{}",
            escape(metric.title()),
            speed_header("case")
        ));
        for (ci, case) in Case::ALL.into_iter().enumerate() {
            s.push_str(&format!("<tr><td>{}</td>", escape(&who.label(case))));
            for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
                let m = row_of(rows, "full", case, v).map(|r| r.value(metric));
                if who.is_users(case) {
                    s.push_str(&reference_cell(m, paper[ci][si]));
                } else {
                    s.push_str(&cell(m, paper[ci][si], checks::tolerance(case, metric)));
                }
            }
            s.push_str("</tr>");
        }
        s.push_str("</table>");
    }
    s
}

fn offset_row(rows: &[Row]) -> String {
    if !rows
        .iter()
        .any(|r| r.scenario == "offset" && r.case == Case::FreeRolling.name())
    {
        return String::new();
    }
    let mut s = String::from(
        "<h2>Offset frontal impact, free rolling, against the paper's Table 3</h2>\
         <p>Left side impacted; the deformation is the impacted side's (docs/paper-checks.md section 1). \
         Tolerances: deformation and deceleration 3 %, the others 10 %.</p><table>",
    );
    s.push_str(&speed_header("metric"));
    for (metric, paper) in TABLE3_FREE_ROLLING {
        let tol = checks::table3_tolerance(metric);
        s.push_str(&format!("<tr><td>{}</td>", escape(metric.offset_title())));
        for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
            let m = row_of(rows, "offset", Case::FreeRolling, v).map(|r| r.value(metric));
            s.push_str(&cell(m, paper[si], Some(tol)));
        }
        s.push_str("</tr>");
    }
    s.push_str("</table>");
    s
}

fn misses(s: &mut String, title: &str, misses: &[Miss], checked: usize, who: &Who) {
    if checked == 0 {
        return;
    }
    s.push_str(&format!(
        "<p>{}: <b>{} of {checked} cells inside</b>.</p>",
        escape(title),
        checked - misses.len()
    ));
    if misses.is_empty() {
        return;
    }
    s.push_str("<ul>");
    for m in misses {
        s.push_str(&format!(
            "<li class=\"fail\">outside: {} {}, {} km/h: {:.4} against {} ({:+.1} %)</li>",
            escape(&who.label(m.case)),
            escape(m.title()),
            m.speed_kmh,
            m.model,
            m.paper,
            100.0 * m.error()
        ));
    }
    s.push_str("</ul>");
}

fn ordering_items(s: &mut String, list: &[checks::Ordering]) {
    for o in list {
        s.push_str(&format!(
            "<li{}>{} {} {} km/h, {} ({:.4}, {:.4}, {:.4}, {:.4})</li>",
            if o.holds { "" } else { " class=\"fail\"" },
            if o.holds { "holds:" } else { "fails:" },
            o.scenario,
            o.speed_kmh,
            escape(o.rule),
            o.values[0],
            o.values[1],
            o.values[2],
            o.values[3]
        ));
    }
}

fn checks_section(rows: &[Row], who: &Who) -> String {
    let ord = checks::orderings(rows);
    let mut s = String::from("<h2>Checks</h2>");
    if !ord.is_empty() {
        let held = ord.iter().filter(|o| o.holds).count();
        s.push_str(&format!(
            "<p>Orderings of <a href=\"../docs/paper-checks.md\">docs/paper-checks.md</a> section 2 (values: {}): \
             <b>{held} of {} hold</b>.</p>",
            escape(&Case::ALL.map(|c| who.label(c)).join(", ")),
            ord.len()
        ));
        // the failing ones in view, all of them one click away
        let failing: Vec<_> = ord.iter().filter(|o| !o.holds).cloned().collect();
        for (list, title) in [
            (&failing, None),
            (&ord, Some("every ordering with its values")),
        ] {
            if list.is_empty() {
                continue;
            }
            if let Some(t) = title {
                s.push_str(&format!("<details><summary>{t}</summary>"));
            }
            s.push_str("<ul>");
            ordering_items(&mut s, list);
            s.push_str("</ul>");
            if title.is_some() {
                s.push_str("</details>");
            }
        }
    }
    let controlled = checks::judged_controlled(who);
    let (m, n) = checks::table2_misses(rows, &[Case::FreeRolling]);
    misses(&mut s, checks::FREE_TITLE, &m, n, who);
    let (m, n) = checks::table2_misses(rows, &controlled);
    misses(&mut s, checks::CONTROLLED_TITLE, &m, n, who);
    let (m, n) = checks::pitch_acc_misses_of(rows, &controlled);
    misses(&mut s, checks::PITCH_ACC_TITLE, &m, n, who);
    let (m, n) = checks::table3_misses(rows);
    misses(&mut s, checks::TABLE3_TITLE, &m, n, who);
    if let Some(note) = checks::reference_note(who) {
        s.push_str(&format!("<p>{}</p>", escape(&note)));
    }
    s
}

/// "## Summary" of report.md: what was run, how many cells and orderings hold.
fn summary_section(p: &Page) -> String {
    let mut s = String::from("<h2>Summary</h2><ul class=\"summary\">");
    for line in checks::summary(p.rows, p.runs.len(), p.failures.len(), p.who) {
        s.push_str(&format!("<li>{}</li>", escape(&line)));
    }
    s.push_str("</ul><p>What is checked and why: <a href=\"../docs/paper-checks.md\">docs/paper-checks.md</a> \
                (in the repository).</p>");
    s
}

/// The paper's headline: the reduction by ABS + under-pitch against free
/// rolling, model beside paper (as in report.md).
fn headline_section(rows: &[Row], who: &Who) -> String {
    let lines = headline_rows(rows);
    if lines.is_empty() {
        return String::new();
    }
    let mut s = format!(
        "<h2>{}</h2><table><tr><th>speed (km/h)</th><th>max pitch: model</th><th>paper</th>\
         <th>max pitch acc.: model</th><th>paper</th></tr>",
        escape(&headline_title(who))
    );
    s.push_str(&text_rows(&lines));
    s.push_str("</table>");
    s
}

/// Table rows of plain text cells, escaped.
fn text_rows<L: AsRef<[String]>>(lines: &[L]) -> String {
    let mut s = String::new();
    for l in lines {
        s.push_str("<tr>");
        for c in l.as_ref() {
            s.push_str(&format!("<td>{}</td>", escape(c)));
        }
        s.push_str("</tr>");
    }
    s
}

/// Every offset run's maxima (as in report.md).
fn offset_every_case(rows: &[Row], who: &Who) -> String {
    let lines = offset_rows(rows, who);
    if lines.is_empty() {
        return String::new();
    }
    let mut s = format!(
        "<h2>{OFFSET_TABLE_TITLE}</h2><p>The paper's controlled offset rows are held out as the check of \
         generalization (docs/paper-checks.md section 3): the orderings in the checks judge these rows.</p><table><tr>"
    );
    for c in OFFSET_COLUMNS {
        s.push_str(&format!("<th>{}</th>", escape(c)));
    }
    s.push_str("</tr>");
    s.push_str(&text_rows(&lines));
    s.push_str("</table>");
    s
}

fn problems(failures: &[String], runs: &[RunResult]) -> String {
    let mut s = String::new();
    if !failures.is_empty() {
        s.push_str("<h2>Failed runs</h2><ul>");
        for f in failures {
            s.push_str(&format!("<li class=\"fail\">{}</li>", escape(f)));
        }
        s.push_str("</ul>");
    }
    let off = off_speed(runs);
    if !off.is_empty() {
        s.push_str(&format!(
            "<h2>Runs outside the impact-speed requirement ({SPEED_REQUIRED} m/s)</h2><ul>"
        ));
        for r in off {
            s.push_str(&format!("<li>{}</li>", off_speed_text(r)));
        }
        s.push_str("</ul>");
    }
    s
}

fn impact_conditions(runs: &[RunResult]) -> String {
    let mut s = String::from("<h2>Impact conditions of every run</h2><table><tr>");
    for c in IMPACT_COLUMNS {
        s.push_str(&format!("<th>{c}</th>"));
    }
    s.push_str("</tr>");
    for r in runs {
        s.push_str("<tr>");
        for c in impact_cells(r) {
            s.push_str(&format!("<td>{c}</td>"));
        }
        s.push_str("</tr>");
    }
    s.push_str("</table>");
    s
}

/// Speeds the study ran, ascending.
fn speeds(runs: &[RunResult]) -> Vec<f64> {
    let mut v: Vec<f64> = runs.iter().map(|r| r.speed_kmh).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// One collapsible section per speed (70 km/h, the paper's figures, or
/// the first speed open), then the figures over the speeds.
fn figures_section(figures: &[String], runs: &[RunResult]) -> String {
    if figures.is_empty() {
        return String::new();
    }
    let mut s = String::from("<h2>Figures</h2>");
    let speeds = speeds(runs);
    let open = if speeds.contains(&70.0) {
        70.0
    } else {
        speeds.first().copied().unwrap_or(0.0)
    };
    for v in &speeds {
        let suffix = format!("_{v}kmh.png");
        let at: Vec<&String> = figures.iter().filter(|f| f.ends_with(&suffix)).collect();
        if at.is_empty() {
            continue;
        }
        s.push_str(&format!(
            "<details{}><summary>{v} km/h: the four cases ({} figures)</summary><div class=\"figs\">",
            if *v == open { " open" } else { "" },
            at.len()
        ));
        for f in at {
            s.push_str(&format!(
                "<img src=\"{0}\" alt=\"{0}\" loading=\"lazy\">",
                escape(f)
            ));
        }
        s.push_str("</div></details>");
    }
    let sweeps: Vec<&String> = figures
        .iter()
        .filter(|f| f.ends_with("_speeds.png"))
        .collect();
    if !sweeps.is_empty() {
        s.push_str(
            "<details open><summary>ABS + under-pitch at every speed</summary><div class=\"figs\">",
        );
        for f in sweeps {
            s.push_str(&format!(
                "<img src=\"{0}\" alt=\"{0}\" loading=\"lazy\">",
                escape(f)
            ));
        }
        s.push_str("</div></details>");
    }
    s
}

/// The animation of every run: per scenario a table of cases and speeds
/// whose cells pick the one animation shown (radio buttons and CSS, no
/// script; the hidden ones are lazy and not loaded); the ABS + under-pitch
/// run at 70 km/h, else the first, shown to begin with.
fn animations_section(animations: &[String], who: &Who) -> String {
    if animations.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "<h2>Animations</h2><p>Each run from the VDCS trigger until it is at rest, drawn from its history at the \
         plant's geometry; the crash window (20 ms before to 300 ms after the impact) plays 20 times slower. \
         Pick a run in the table. One animation alone: <code>study --animate full,under_pitch,70</code>.</p>",
    );
    let mut css = String::new();
    for scenario in Scenario::ALL {
        let of: Vec<(usize, &String)> = animations
            .iter()
            .enumerate()
            .filter(|(_, a)| a.starts_with(&format!("animations/{}_", scenario.name())))
            .collect();
        if of.is_empty() {
            continue;
        }
        let shown = of
            .iter()
            .position(|(_, a)| a.ends_with("under_pitch_70kmh.svg"))
            .unwrap_or(0);
        let group = scenario.name();
        s.push_str(&format!(
            "<div class=\"anims\"><h3>{} impact</h3>",
            escape(scenario_title(scenario))
        ));
        for (k, (i, _)) in of.iter().enumerate() {
            s.push_str(&format!(
                "<input type=\"radio\" name=\"{group}\" id=\"anim-{i}\"{}>",
                if k == shown { " checked" } else { "" }
            ));
            css.push_str(&format!(
                "#anim-{i}:checked~.panels .p-{i}{{display:block}}#anim-{i}:checked~table label[for=anim-{i}]{{background:#08519c;color:#fff}}"
            ));
        }
        s.push_str(&pick_table(&of, scenario, who));
        s.push_str("<div class=\"panels\">");
        for (i, a) in &of {
            s.push_str(&format!(
                "<figure class=\"p-{i}\"><img src=\"{0}\" alt=\"animation {0}\" loading=\"lazy\"><figcaption>{0}</figcaption></figure>",
                escape(a)
            ));
        }
        s.push_str("</div></div>");
    }
    format!("<style>{css}</style>{s}")
}

/// Rows: cases; columns: speeds; a cell is the label of its run's button.
fn pick_table(of: &[(usize, &String)], scenario: Scenario, who: &Who) -> String {
    let mut speeds: Vec<f64> = Vec::new();
    let mut cells: Vec<(Case, f64, usize)> = Vec::new();
    for (i, a) in of {
        let stem = a.trim_start_matches(&format!("animations/{}_", scenario.name()));
        let Some((case, speed)) = stem.trim_end_matches("kmh.svg").rsplit_once('_') else {
            continue;
        };
        let (Ok(case), Ok(speed)) = (Case::parse(case), speed.parse::<f64>()) else {
            continue;
        };
        if !speeds.contains(&speed) {
            speeds.push(speed);
        }
        cells.push((case, speed, *i));
    }
    speeds.sort_by(f64::total_cmp);
    let mut s = String::from("<table><tr><th>case</th>");
    for v in &speeds {
        s.push_str(&format!("<th>{v} km/h</th>"));
    }
    s.push_str("</tr>");
    for case in Case::ALL {
        if !cells.iter().any(|c| c.0 == case) {
            continue;
        }
        s.push_str(&format!("<tr><td>{}</td>", escape(&who.label(case))));
        for v in &speeds {
            match cells.iter().find(|c| c.0 == case && c.1 == *v) {
                Some((_, _, i)) => {
                    s.push_str(&format!("<td><label for=\"anim-{i}\">{v}</label></td>"))
                }
                None => s.push_str("<td></td>"),
            }
        }
        s.push_str("</tr>");
    }
    s.push_str("</table>");
    s
}

fn scenario_title(s: Scenario) -> &'static str {
    match s {
        Scenario::Full => "Full frontal",
        Scenario::Offset => "Offset frontal",
    }
}

/// Where the study's provenance (command line, overrides, FMUs with GUID
/// and hash, commit, date) goes: `provenance` is that block already
/// rendered as HTML; without it the page says it was not recorded.
pub fn provenance_section(provenance: Option<&str>) -> String {
    match provenance {
        Some(block) => format!("<h2>Provenance</h2>{block}"),
        None => "<h2>Provenance</h2><p>Not recorded by this version of the study.</p>".to_string(),
    }
}

/// The provenance block of the page: the study's provenance rows (command
/// line, overrides, a user's controller, every FMU with GUID and sha256,
/// commit, date) as a table, and the files in the output folder that this
/// run did not write.
pub fn provenance_table(rows: &[(String, String)], foreign: &[String]) -> String {
    let mut s = String::from("<table><tr><th>what</th><th>value</th></tr>");
    for (k, v) in rows {
        s.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td></tr>",
            escape(k),
            escape(v)
        ));
    }
    s.push_str("</table>");
    if !foreign.is_empty() {
        s.push_str(&format!(
            "<p>In the output folder but not written by this run: {}</p>",
            escape(&foreign.join(", "))
        ));
    }
    s
}

/// The provenance as readable tables: how the study was made (date,
/// command, commit, program, overrides), a user's controller with its
/// mapping, and one row per FMU (role, model, GUID, sha256, file).
pub fn provenance_html(p: &super::provenance::Provenance, foreign: &[String]) -> String {
    let mut s = String::from("<table class=\"prov\"><tr><th>what</th><th>value</th></tr>");
    let mut row = |k: &str, v: &str| {
        s.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td></tr>",
            escape(k),
            escape(v)
        ))
    };
    row("date (UTC)", &p.date_utc);
    row("command", &p.command());
    row("source commit", &p.commit);
    row("program", &p.tool);
    for (n, v) in &p.overrides {
        row("--set", &format!("{n}={v}"));
    }
    if let Some(c) = &p.controller {
        row(
            "user's controller",
            &format!(
                "{} ({}) in place of our {}",
                c.fmu.model_name,
                c.fmu.path.display(),
                c.replaces
            ),
        );
        for line in &c.mapping {
            row("its mapping", line);
        }
    }
    s.push_str("</table><h3>FMUs</h3><table class=\"prov\"><tr><th>role</th><th>model</th><th>GUID</th><th>sha256 of the .fmu</th><th>file</th></tr>");
    for f in &p.fmus {
        s.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td><code>{}</code></td><td><code>{}</code></td><td><code>{}</code></td></tr>",
            escape(&f.role),
            escape(&f.model_name),
            escape(&f.guid),
            escape(&f.sha256),
            escape(&f.path.display().to_string())
        ));
    }
    s.push_str("</table><p>The same as <a href=\"provenance.csv\">provenance.csv</a>.</p>");
    if !foreign.is_empty() {
        s.push_str(&format!(
            "<p>In the output folder but not written by this run: {}</p>",
            escape(&foreign.join(", "))
        ));
    }
    s
}

/// The page.
pub fn page(p: &Page, provenance: Option<&str>) -> String {
    let mut s = format!(
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Study results: vdcs_crash</title>\
         <style>{STYLE}</style></head><body><h1>{}</h1>\
         <p>{} runs, co-simulations of the packed FMUs by the project's {} (Jacobi coupling, \
         communication step {} ms); the impact speed is the speed at first contact at t = 1.5 s after the VDCS \
         trigger. Wall time of the study: {:.1} s. The same results as <a href=\"report.md\">report.md</a>, \
         <a href=\"study.csv\">study.csv</a> and <a href=\"runs.csv\">runs.csv</a>.</p>",
        super::report::TITLE,
        p.runs.len(),
        p.who.master(),
        p.step * 1e3,
        p.wall_time_s
    );
    // what the study shows against the paper, then look before reading
    s.push_str(&summary_section(p));
    s.push_str(&problems(p.failures, p.runs));
    s.push_str(&animations_section(p.animations, p.who));
    s.push_str(&table2(p.rows, p.who));
    s.push_str(&headline_section(p.rows, p.who));
    s.push_str(&offset_row(p.rows));
    s.push_str(&checks_section(p.rows, p.who));
    s.push_str(&offset_every_case(p.rows, p.who));
    if let Some(c) = p.formulations {
        s.push_str(&formulations_section(c));
    }
    s.push_str(&figures_section(p.figures, p.runs));
    s.push_str(&impact_conditions(p.runs));
    s.push_str(&provenance_section(provenance));
    s.push_str("</body></html>\n");
    s
}

/// "The paper's equations against rigid-body mechanics" (as in report.md).
fn formulations_section(c: &super::formulations::Comparison) -> String {
    use super::formulations::{Comparison, PAPER, RIGID_BODY};
    use super::paper::TABLE2_SPEEDS;
    let mut s = format!(
        "<h2 id=\"formulations\">The paper's equations against rigid-body mechanics</h2><p>{}</p>",
        escape(super::formulations::INTRO)
    );
    for scenario in [Scenario::Full, Scenario::Offset] {
        let (p_in, p_n) = c.count(PAPER, scenario);
        let (r_in, r_n) = c.count(RIGID_BODY, scenario);
        if p_n + r_n == 0 {
            continue;
        }
        s.push_str(&format!(
            "<h3>{} free rolling ({}): paper formulation {p_in} of {p_n} cells inside, rigid body {r_in} of {r_n}</h3>",
            if scenario == Scenario::Full { "Full frontal" } else { "Offset" },
            if scenario == Scenario::Full { "Table 2" } else { "Table 3" }
        ));
        s.push_str("<table><tr><th>metric</th><th>km/h</th><th>the paper</th><th>paper formulation</th><th>rigid body</th></tr>");
        for m in Comparison::metrics(scenario) {
            for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
                let cells: Vec<String> = [PAPER, RIGID_BODY]
                    .iter()
                    .map(|&code| match c.cell(code, scenario, m, si) {
                        Some(x) => format!(
                            "<td class=\"{}\">{} ({})</td>",
                            if x.inside { "in" } else { "out" },
                            super::report::sig4(x.model),
                            super::report::relative_error(x.model, x.paper)
                        ),
                        None => "<td class=\"none\">-</td>".to_string(),
                    })
                    .collect();
                let paper = c
                    .cell(PAPER, scenario, m, si)
                    .or_else(|| c.cell(RIGID_BODY, scenario, m, si))
                    .map_or("-".to_string(), |x| super::report::sig4(x.paper));
                s.push_str(&format!(
                    "<tr><td>{}</td><td>{v}</td><td>{paper}</td>{}</tr>",
                    escape(m.title()),
                    cells.join("")
                ));
            }
        }
        s.push_str("</table><table><tr><th>km/h</th><th>energy residual, paper formulation</th><th>rigid body</th></tr>");
        for v in TABLE2_SPEEDS {
            let pct = |code| match c.residual(code, scenario, v) {
                Some(x) if x.is_finite() => format!("{:.2} %", 100.0 * x),
                _ => "-".to_string(),
            };
            s.push_str(&format!(
                "<tr><td>{v}</td><td>{}</td><td>{}</td></tr>",
                pct(PAPER),
                pct(RIGID_BODY)
            ));
        }
        s.push_str("</table>");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(scenario: &'static str, case: Case, speed_kmh: f64, values: [f64; 7]) -> Row {
        Row {
            energy_residual: 0.0,
            scenario,
            case: case.name(),
            speed_kmh,
            values,
        }
    }

    #[test]
    fn cells_are_coloured_by_their_tolerance() {
        assert!(cell(Some(1.029), 1.0, Some(0.03)).starts_with("<td class=\"in\">"));
        assert!(cell(Some(0.969), 1.0, Some(0.03)).starts_with("<td class=\"out\">"));
        assert!(cell(Some(2.0), 1.0, None).starts_with("<td class=\"free\">"));
        assert_eq!(
            cell(None, 0.25, Some(0.03)),
            "<td class=\"none\">not run / 0.2500</td>"
        );
        assert!(cell(Some(0.8481), 0.8397, Some(0.03))
            .contains("<span>0.8481 / 0.8397</span> <span>(+1.0&nbsp;%)</span>"));
    }

    #[test]
    fn the_page_shows_the_tables_checks_figures_and_animations_of_the_runs() {
        // ABS 70 km/h: deformation inside, deceleration outside (-5 %),
        // pitch acceleration without tolerance
        let rows = vec![
            row(
                "full",
                Case::Abs,
                70.0,
                [0.8397, 35.7414 * 0.95, 20.5462, 9999.0, 0.0, 0.0, 0.0],
            ),
            row(
                "offset",
                Case::FreeRolling,
                70.0,
                [
                    1.0588,
                    25.9726,
                    12.2006,
                    1412.79,
                    106.3904 * 1.2,
                    0.0,
                    2514.02,
                ],
            ),
        ];
        let figures = vec![
            "figures/full_pitch_70kmh.png".to_string(),
            "figures/full_pitch_25kmh.png".to_string(),
            "figures/full_pitch_under_pitch_speeds.png".to_string(),
        ];
        let animations = vec![
            "animations/full_abs_70kmh.svg".to_string(),
            "animations/full_under_pitch_70kmh.svg".to_string(),
        ];
        let failures = vec!["offset abs 85 km/h: <boom>".to_string()];
        let p = Page {
            rows: &rows,
            runs: &[],
            failures: &failures,
            figures: &figures,
            animations: &animations,
            step: 1e-3,
            wall_time_s: 2.0,
            formulations: None,
            who: &Who::ours(),
        };
        let html = page(&p, None);
        assert!(
            html.contains("<td class=\"in\"><span>0.8397 / 0.8397"),
            "{html}"
        );
        assert!(html.contains("<td class=\"out\"><span>33.95 / 35.74</span> <span>(-5.0&nbsp;%)"));
        assert!(html.contains("<td class=\"free\"><span>9999 / 3276</span>"));
        assert!(html.contains("<td class=\"out\"><span>127.7 / 106.4</span> <span>(+20.0&nbsp;%)"));
        assert!(html.contains("outside: ABS max deceleration (g), 70 km/h"));
        assert!(html.contains("<li class=\"fail\">offset abs 85 km/h: &lt;boom&gt;</li>"));
        assert!(html.contains("<h2>Provenance</h2><p>Not recorded"));
        assert!(
            page(&p, Some("<p>commit abc</p>")).contains("<h2>Provenance</h2><p>commit abc</p>")
        );
        // no run at 25 km/h: its figure is not listed in a speed section
        // (there is none), the speed sweep is
        assert!(html.contains("src=\"figures/full_pitch_under_pitch_speeds.png\""));
        assert!(html.contains("src=\"animations/full_abs_70kmh.svg\""));
        assert_eq!(html.matches("<img ").count(), 3);
        // under-pitch at 70 km/h is the one shown first; each run has its cell
        assert!(html.contains("id=\"anim-1\" checked>"));
        assert!(html.contains("<tr><td>ABS</td><td><label for=\"anim-0\">70</label></td></tr>"));
        assert!(!html.contains("<script"));
    }

    #[test]
    fn text_is_escaped() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>"),
            "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;"
        );
    }
}
