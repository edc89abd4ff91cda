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

/// The seconds to add to `log`'s times: `--time-shift`, or with
/// `--align-to` minus the offset that best lines up the channel with the
/// same channel already stored for the well (None without either).
fn clock_shift(a: &IngestArgs, store: &Store, well: &str, log: &Log, name: &str) -> Result<Option<f64>> {
    let time_indexed = log.channels.first().and_then(|c| c.unit).is_some_and(|u| u.quantity == rigdata::Quantity::Time);
    if (a.time_shift.is_some() || a.align_to.is_some()) && !time_indexed {
        anyhow::bail!("{name}: --time-shift and --align-to need a time-indexed log");
    }
    if let Some(s) = a.time_shift {
        if !s.is_finite() {
            anyhow::bail!("--time-shift must be a number of seconds, got {s}");
        }
        return Ok(Some(s));
    }
    let Some(channel) = &a.align_to else { return Ok(None) };
    let Some(ours) = log.channels.iter().find(|c| c.channel.is_some_and(|ch| ch.name() == channel)) else {
        anyhow::bail!("{name}: --align-to {channel}: the file has no {channel} channel");
    };
    let stored = store.time_samples(well, channel, f64::NEG_INFINITY, f64::INFINITY)?;
    if stored.is_empty() {
        anyhow::bail!("{name}: --align-to {channel}: well '{well}' has no time-indexed {channel} to align to yet");
    }
    let (ta, va): (Vec<f64>, Vec<f64>) = stored.into_iter().unzip();
    let step = {
        let mut d: Vec<f64> = ta.windows(2).map(|w| w[1] - w[0]).filter(|d| *d > 0.0).collect();
        d.sort_by(f64::total_cmp);
        d.get(d.len() / 2).copied().unwrap_or(1.0)
    };
    let Some((shift, r)) = rigdata::align::estimate_shift(&ta, &va, &log.channels[0].values, &ours.values, a.max_shift, step) else {
        anyhow::bail!("{name}: --align-to {channel}: too little overlap with the stored log within ±{} s", a.max_shift);
    };
    outln!("{name}: clock offset {shift:+.2} s against the stored {channel} (correlation {r:.3})");
    Ok(Some(-shift))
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
        for (k, mut log) in read_log(path, &bytes, &map)?.into_iter().enumerate() {
            for w in &log.warnings {
                eprintln!("warning: {w}");
            }
            if let Some(shift) = clock_shift(a, &store, &well, &log, &name)? {
                if let Some(index) = log.channels.first_mut() {
                    index.values.iter_mut().for_each(|t| *t += shift);
                }
                outln!("{name}: times shifted by {shift:+.2} s");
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
