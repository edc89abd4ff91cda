//! `drillstring ingest FILE… --db WELL.sqlite`: rig logs into the well's
//! embedded database.

use crate::cli::IngestArgs;
use anyhow::{Context, Result};
use rigdata::store::{Imported, Store};
use rigdata::{csv_log, las, witsml, ChannelMap, Log};

/// Reads one file into a log by its extension.
fn read_log(path: &std::path::Path, bytes: &[u8], map: &ChannelMap) -> Result<Vec<Log>> {
    let name = path.display().to_string();
    let text = std::str::from_utf8(bytes).with_context(|| format!("{name}: not UTF-8 text"))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    Ok(match ext.as_str() {
        "las" => vec![Log::from_las(&las::read(text, &name)?, map, &name)?],
        "xml" => witsml::read_logs(text, &name)?.iter().map(|l| Log::from_witsml(l, map, &name)).collect::<Result<_, _>>()?,
        "csv" => vec![Log::from_csv(&csv_log::read(text, &name)?, map, &name)?],
        _ => anyhow::bail!("{name}: unknown kind of file '.{ext}'; expected .las, .xml (WITSML log) or .csv"),
    })
}

pub fn run(a: &IngestArgs) -> Result<()> {
    let map = match &a.channels {
        Some(p) => {
            let name = p.display().to_string();
            ChannelMap::with_overrides(&std::fs::read_to_string(p).with_context(|| format!("{name}: cannot read"))?, &name)?
        }
        None => ChannelMap::new(),
    };
    let well = a.well.clone().unwrap_or_else(|| a.db.file_stem().map_or("well".into(), |s| s.to_string_lossy().into_owned()));
    let mut store = Store::open(&a.db)?;
    for path in &a.files {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).with_context(|| format!("{name}: cannot read"))?;
        for (k, log) in read_log(path, &bytes, &map)?.into_iter().enumerate() {
            for w in &log.warnings {
                eprintln!("warning: {w}");
            }
            let mapped: Vec<&str> = log.channels.iter().filter_map(|c| c.channel.map(|ch| ch.name())).collect();
            // A file's k-th log is known by the file's bytes and k.
            let mut fingerprint = bytes.clone();
            fingerprint.extend(k.to_le_bytes());
            match store.import(&well, &name, &fingerprint, &log)? {
                Imported::New { samples, .. } => {
                    outln!("{name}: {samples} samples × {} channels into well '{well}' (mapped: {})", log.channels.len(), mapped.join(", "))
                }
                Imported::AlreadyThere { .. } => outln!("{name}: already imported into well '{well}': nothing added"),
            }
        }
    }
    Ok(())
}
