//! `drillstring import-witsml DIR --out case.toml`: a case file from a
//! WITSML 1.4.1.1 wellbore's trajectory, tubular and wbGeometry objects.

use crate::cli::ImportWitsmlArgs;
use anyhow::{Context, Result};
use rigdata::witsml::{read_geometry, read_trajectory, read_tubulars, GeometrySection, Station, TubularComponent};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// XML files in folders named `kind` below `dir`.
fn object_files(dir: &Path, kind: &str, out: &mut Vec<PathBuf>) -> Result<()> {
    for entry in std::fs::read_dir(dir).with_context(|| format!("{}: cannot read the folder", dir.display()))? {
        let p = entry?.path();
        if p.is_dir() {
            object_files(&p, kind, out)?;
        } else if p.extension().is_some_and(|e| e == "xml") && p.parent().and_then(|d| d.file_name()).is_some_and(|n| n == kind) {
            out.push(p);
        }
    }
    out.sort();
    Ok(())
}

/// Our component kind for a WITSML `typeTubularComp`.
fn kind_of(witsml: &str) -> &'static str {
    match witsml.to_ascii_lowercase().as_str() {
        "bit" | "bit core diamond" | "bit pdc fixed cutter" | "bit roller cone" => "bit",
        "drill pipe" | "drill pipe tapered" => "drill_pipe",
        "heavy weight drill pipe" | "drill pipe heavy weight" => "hwdp",
        "drill collar" | "non-magnetic collar" => "drill_collar",
        "stabilizer" | "stabilizer inline" | "stabilizer near bit" => "stabilizer",
        "jar" => "jar",
        "mud motor" | "motor" => "motor",
        "mwd" | "mwd tool" | "lwd tool" => "mwd",
        "casing" => "casing",
        "liner" => "liner",
        _ => "other",
    }
}

fn case_text(dir: &Path, stations: &[Station], name: &str, string: &[TubularComponent], hole: &[GeometrySection], density: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Written by `drillstring import-witsml` from {}", dir.display());
    let _ = writeln!(s, "# (WITSML trajectory, tubular '{name}' and wbGeometry). Friction factors,");
    let _ = writeln!(s, "# fluid and operations are defaults to edit: they are not in WITSML.");
    let _ = writeln!(s, "title = {:?}\n", format!("{} (from WITSML)", dir.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned())));
    let _ = writeln!(s, "[well]\nstations = {{ md_unit = \"m\", angle_unit = \"deg\", rows = [");
    for st in stations {
        let _ = writeln!(s, "  [{}, {:.6}, {:.6}],", st.md, st.inc.to_degrees(), st.azi.to_degrees().rem_euclid(360.0));
    }
    let _ = writeln!(s, "] }}\n\n[hole]\nsections = [");
    for g in hole {
        let cased = !g.kind.to_ascii_lowercase().contains("open");
        let _ = writeln!(
            s,
            "  {{ type = \"{}\", bottom = \"{} m\", diameter = \"{} m\", friction = {} }},  # {}",
            if cased { "cased" } else { "open" },
            g.md_bottom,
            g.id,
            if cased { 0.25 } else { 0.30 },
            g.kind
        );
    }
    let _ = writeln!(s, "]\n\n[fluid]\ndensity = {density:?}\n");
    for c in string {
        let _ = writeln!(s, "[[string]]\nkind = \"{}\"\nname = {:?}\nod = \"{} m\"", kind_of(&c.kind), c.kind, c.od);
        if c.id > 0.0 {
            let _ = writeln!(s, "id = \"{} m\"", c.id);
        }
        let _ = writeln!(s, "length = \"{} m\"\n", c.length);
    }
    let length: f64 = string.iter().map(|c| c.length).sum();
    let td = hole.last().map_or(f64::INFINITY, |g| g.md_bottom).min(stations.last().map_or(f64::INFINITY, |s| s.md));
    let _ = writeln!(s, "[settings]\n# The string hangs from surface: the bit at its length (or TD).\nbit_depth = \"{} m\"\n", length.min(td));
    let _ = writeln!(s, "[[operations]]\nname = \"Pickup\"\nkind = \"trip_out\"\nspeed = \"0.3 m/s\"\n");
    let _ = writeln!(s, "[[operations]]\nname = \"Slackoff\"\nkind = \"trip_in\"\nspeed = \"0.3 m/s\"");
    s
}

pub fn run(a: &ImportWitsmlArgs) -> Result<()> {
    let read = |p: &Path| std::fs::read_to_string(p).with_context(|| format!("{}: cannot read", p.display()));
    let mut files = Vec::new();
    object_files(&a.dir, "trajectory", &mut files)?;
    let mut stations = Vec::new();
    for f in &files {
        stations.extend(read_trajectory(&read(f)?, &f.display().to_string())?);
    }
    stations.sort_by(|x, y| x.md.total_cmp(&y.md));
    stations.dedup_by(|x, y| (x.md - y.md).abs() < 1e-6);
    if stations.len() < 2 {
        anyhow::bail!("{}: no trajectory with two or more stations under it (trajectory/*.xml)", a.dir.display());
    }
    let mut files = Vec::new();
    object_files(&a.dir, "tubular", &mut files)?;
    let mut tubulars = Vec::new();
    for f in &files {
        tubulars.extend(read_tubulars(&read(f)?, &f.display().to_string())?);
    }
    let chosen = match &a.tubular {
        Some(name) => tubulars.iter().find(|t| &t.0 == name).with_context(|| {
            format!("{}: no tubular named '{name}'; there are: {}", a.dir.display(), tubulars.iter().map(|t| t.0.as_str()).collect::<Vec<_>>().join(", "))
        })?,
        None => tubulars
            .iter()
            .max_by(|x, y| x.1.iter().map(|c| c.length).sum::<f64>().total_cmp(&y.1.iter().map(|c| c.length).sum::<f64>()))
            .with_context(|| format!("{}: no tubular under it (tubular/*.xml)", a.dir.display()))?,
    };
    let mut files = Vec::new();
    object_files(&a.dir, "wbGeometry", &mut files)?;
    let mut hole = Vec::new();
    for f in &files {
        hole.extend(read_geometry(&read(f)?, &f.display().to_string())?);
    }
    if hole.is_empty() {
        anyhow::bail!("{}: no wbGeometry sections under it (wbGeometry/*.xml)", a.dir.display());
    }
    let text = case_text(&a.dir, &stations, &chosen.0, &chosen.1, &hole, &a.density);
    std::fs::write(&a.out, text).with_context(|| format!("{}: cannot write", a.out.display()))?;
    outln!(
        "{}: {} stations, tubular '{}' ({} components, {:.1} m), {} hole sections",
        a.out.display(),
        stations.len(),
        chosen.0,
        chosen.1.len(),
        chosen.1.iter().map(|c| c.length).sum::<f64>(),
        hole.len()
    );
    Ok(())
}
