//! `drillstring survey FILE`.

use super::{out_dir, write_streamed};
use crate::cli::SurveyArgs;
use crate::display::{Display, Fixed};
use crate::plot::{self, Chart, Series, Style};
use anyhow::Result;
use serde::Serialize;
use std::io::Write;
use wellpath::csv_survey::parse_survey_csv;
use wellpath::units::{dls_deg_per_100ft, dls_deg_per_30m};
use wellpath::MinCurve;

pub fn run(a: &SurveyArgs) -> Result<()> {
    let name = a.file.display().to_string();
    let text = std::fs::read_to_string(&a.file).map_err(|e| anyhow::anyhow!("{name}: cannot read: {e}"))?;
    if !a.vs_azimuth_deg.is_finite() {
        anyhow::bail!("--vs-azimuth-deg must be a finite number of degrees");
    }
    let survey = parse_survey_csv(&text, &name, None)?;
    let mc = MinCurve::new(&survey);
    mc.check_below_surface().map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let vs_azi = a.vs_azimuth_deg.to_radians();
    let last = mc.points().last().expect("a survey has stations");
    let (closure, closure_azi) = last.closure();
    let d = Display::new(a.output.units);
    let l = d.length.0;
    out_dir(&a.output.out)?;
    // Files and stdout are streamed row by row: a survey of 10⁶ stations
    // never exists as text in memory.
    let csv_path = a.output.out.join("survey.csv");
    let write_csv = || {
        write_streamed(&csv_path, |w| {
            writeln!(w, "md_{l},inc_deg,azi_deg,tvd_{l},north_{l},east_{l},vs_{l},dls_{}", if d.field { "deg_per_100ft" } else { "deg_per_30m" })?;
            for p in mc.points() {
                let r = display_row(&d, p, vs_azi);
                let c = r.map(|v| Fixed(v, 4));
                writeln!(w, "{},{},{},{},{},{},{},{}", c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7])?;
            }
            Ok(())
        })
    };
    let header = JsonHeader { file: &name, vertical_section_azimuth_deg: a.vs_azimuth_deg, closure_m: closure, closure_azimuth_deg: closure_azi.to_degrees() };
    let json_path = a.output.out.join("survey.json");
    // The two files are independent: written on two cores.
    let (csv_written, json_written) = rayon::join(write_csv, || write_streamed(&json_path, |w| write_json(w, &header, &mc, vs_azi)));
    csv_written?;
    json_written?;
    if !a.output.no_plots {
        let pts = mc.points();
        let series = |label: &str, f: &dyn Fn(&wellpath::StationPoint) -> (f64, f64)| Series {
            label: label.into(),
            points: pts.iter().map(f).collect(),
            style: Style::Line,
            color: 0,
        };
        plot::write(
            &a.output.out.join("plan"),
            &Chart {
                title: "Plan view".into(),
                x_label: format!("East ({l})"),
                y_label: format!("North ({l})"),
                series: vec![series("well path", &|p| (d.len(p.position.east), d.len(p.position.north)))],
                y_down: false,
                equal_axes: true,
            },
        )
        .map_err(anyhow::Error::msg)?;
        plot::write(
            &a.output.out.join("vertical_section"),
            &Chart {
                title: format!("Vertical section at {:.1}°", a.vs_azimuth_deg),
                x_label: format!("Vertical section ({l})"),
                y_label: format!("TVD ({l})"),
                series: vec![series("well path", &|p| (d.len(p.vertical_section(vs_azi)), d.len(p.position.tvd)))],
                y_down: true,
                equal_axes: true,
            },
        )
        .map_err(anyhow::Error::msg)?;
        plot::write(
            &a.output.out.join("dls"),
            &Chart::depth(
                "Dogleg severity".into(),
                format!("DLS ({})", d.dls_label),
                format!("MD ({l})"),
                vec![series("DLS", &|p| (d.dls(p.dls), d.len(p.md)))],
            ),
        )
        .map_err(anyhow::Error::msg)?;
    }
    let stdout = std::io::stdout();
    let mut w = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    let written = if a.output.json {
        // The document just written, copied rather than formatted again.
        std::fs::File::open(&json_path).and_then(|mut f| std::io::copy(&mut f, &mut w)).and_then(|_| writeln!(w))
    } else {
        write_table(&mut w, &d, &mc, vs_azi)
            .and_then(|_| writeln!(w, "closure {:.2} {l} at {:.2}°; files in {}", d.len(closure), closure_azi.to_degrees(), a.output.out.display()))
    };
    written.and_then(|_| w.flush()).map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))?;
    Ok(())
}

/// The survey's scalar fields, written before its stations.
#[derive(Serialize)]
struct JsonHeader<'a> {
    file: &'a str,
    vertical_section_azimuth_deg: f64,
    closure_m: f64,
    closure_azimuth_deg: f64,
}

/// One station of `survey.json` (SI, unit in every key).
#[derive(Serialize)]
struct JsonStation {
    md_m: f64,
    inc_deg: f64,
    azi_deg: f64,
    tvd_m: f64,
    north_m: f64,
    east_m: f64,
    vertical_section_m: f64,
    dogleg_deg: f64,
    dls_deg_per_30m: f64,
    dls_deg_per_100ft: f64,
}

/// The JSON document: the header's fields, then `"stations": [...]`, one
/// station at a time.
fn write_json(w: &mut impl Write, header: &JsonHeader, mc: &MinCurve, vs_azi: f64) -> std::io::Result<()> {
    let head = serde_json::to_string(header).map_err(std::io::Error::other)?;
    write!(w, "{},\"stations\":[", &head[..head.len() - 1])?;
    for (k, p) in mc.points().iter().enumerate() {
        if k > 0 {
            w.write_all(b",")?;
        }
        // Lengths to the micrometre and angles to 10⁻⁹ degree, far below any
        // survey's accuracy, so that each number prints in few digits.
        let (m, deg) = (|v: f64| (v * 1e6).round() / 1e6, |v: f64| (v * 1e9).round() / 1e9);
        let st = JsonStation {
            md_m: m(p.md),
            inc_deg: deg(p.inc.to_degrees()),
            azi_deg: deg(p.azi.to_degrees()),
            tvd_m: m(p.position.tvd),
            north_m: m(p.position.north),
            east_m: m(p.position.east),
            vertical_section_m: m(p.vertical_section(vs_azi)),
            dogleg_deg: deg(p.dogleg.to_degrees()),
            dls_deg_per_30m: deg(dls_deg_per_30m(p.dls)),
            dls_deg_per_100ft: deg(dls_deg_per_100ft(p.dls)),
        };
        serde_json::to_writer(&mut *w, &st).map_err(std::io::Error::other)?;
    }
    w.write_all(b"]}")
}

/// A station in display units: MD, inc °, azi °, TVD, N, E, VS, DLS.
fn display_row(d: &Display, p: &wellpath::StationPoint, vs_azi: f64) -> [f64; 8] {
    [
        d.len(p.md),
        p.inc.to_degrees(),
        p.azi.to_degrees(),
        d.len(p.position.tvd),
        d.len(p.position.north),
        d.len(p.position.east),
        d.len(p.vertical_section(vs_azi)),
        d.dls(p.dls),
    ]
}

/// The station table printed by default.
fn write_table(w: &mut impl Write, d: &Display, mc: &MinCurve, vs_azi: f64) -> std::io::Result<()> {
    let l = d.length.0;
    writeln!(
        w,
        "{:>10} {:>7} {:>7} {:>10} {:>10} {:>10} {:>10} {:>8}",
        format!("MD {l}"),
        "Inc °",
        "Azi °",
        format!("TVD {l}"),
        format!("N {l}"),
        format!("E {l}"),
        format!("VS {l}"),
        format!("DLS {}", d.dls_label)
    )?;
    for p in mc.points() {
        let r = display_row(d, p, vs_azi);
        let c = r.map(|v| Fixed(v, 2));
        writeln!(w, "{:>10} {:>7} {:>7} {:>10} {:>10} {:>10} {:>10} {:>8}", c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7])?;
    }
    Ok(())
}
