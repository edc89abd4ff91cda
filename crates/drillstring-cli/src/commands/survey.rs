//! `drillstring survey FILE`.

use super::{out_dir, write_file};
use crate::cli::SurveyArgs;
use crate::display::Display;
use crate::plot::{self, Chart, Series, Style};
use anyhow::Result;
use serde_json::json;
use std::fmt::Write;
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
    let stations: Vec<serde_json::Value> = mc
        .points()
        .iter()
        .map(|p| {
            json!({
                "md_m": p.md, "inc_deg": p.inc.to_degrees(), "azi_deg": p.azi.to_degrees(),
                "tvd_m": p.position.tvd, "north_m": p.position.north, "east_m": p.position.east,
                "vertical_section_m": p.vertical_section(vs_azi), "dogleg_deg": p.dogleg.to_degrees(),
                "dls_deg_per_30m": dls_deg_per_30m(p.dls), "dls_deg_per_100ft": dls_deg_per_100ft(p.dls),
            })
        })
        .collect();
    let last = mc.points().last().expect("a survey has stations");
    let (closure, closure_azi) = last.closure();
    let doc = json!({ "file": name, "vertical_section_azimuth_deg": a.vs_azimuth_deg, "closure_m": closure, "closure_azimuth_deg": closure_azi.to_degrees(), "stations": stations });
    let d = Display::new(a.output.units);
    let l = d.length.0;
    let mut csv = format!("md_{l},inc_deg,azi_deg,tvd_{l},north_{l},east_{l},vs_{l},dls_{}\n", if d.field { "deg_per_100ft" } else { "deg_per_30m" });
    let mut table = format!(
        "{:>10} {:>7} {:>7} {:>10} {:>10} {:>10} {:>10} {:>8}\n",
        format!("MD {l}"),
        "Inc °",
        "Azi °",
        format!("TVD {l}"),
        format!("N {l}"),
        format!("E {l}"),
        format!("VS {l}"),
        format!("DLS {}", d.dls_label)
    );
    for p in mc.points() {
        let row = [
            d.len(p.md),
            p.inc.to_degrees(),
            p.azi.to_degrees(),
            d.len(p.position.tvd),
            d.len(p.position.north),
            d.len(p.position.east),
            d.len(p.vertical_section(vs_azi)),
            d.dls(p.dls),
        ];
        writeln!(csv, "{}", row.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(","))?;
        writeln!(
            table,
            "{:>10.2} {:>7.2} {:>7.2} {:>10.2} {:>10.2} {:>10.2} {:>10.2} {:>8.2}",
            row[0], row[1], row[2], row[3], row[4], row[5], row[6], row[7]
        )?;
    }
    out_dir(&a.output.out)?;
    write_file(&a.output.out.join("survey.csv"), &csv)?;
    write_file(&a.output.out.join("survey.json"), &serde_json::to_string_pretty(&doc)?)?;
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
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        print!("{table}");
        outln!("closure {:.2} {l} at {:.2}°; files in {}", d.len(closure), closure_azi.to_degrees(), a.output.out.display());
    }
    Ok(())
}
