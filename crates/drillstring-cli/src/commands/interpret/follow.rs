//! `interpret --follow FILE`: a growing LAS or CSV log interpreted live.
//! Every half second the file is read again up to its last complete line;
//! the samples of the last HISTORY s are interpreted with the friction
//! calibrated on the database's log, and each sample is printed once it is
//! final: when the bit-speed window around it is complete (half the window
//! after it).

use super::Aligned;
use crate::display::{cell, Display};
use anyhow::{Context, Result};
use drillstring::interpret::pipeline::{interpret, Interpretation, Settings};
use drillstring::interpret::Well;
use rigdata::{csv_log, las, Channel, ChannelMap, Log};
use std::path::Path;

/// History interpreted before the first sample not yet printed, s.
const HISTORY: f64 = 600.0;

/// Poll interval.
const POLL: std::time::Duration = std::time::Duration::from_millis(500);

/// The file's complete lines as a log (None while it has no data row yet).
fn read(path: &Path) -> Result<Option<Log>> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).with_context(|| format!("{name}: cannot read"))?;
    let complete = bytes.iter().rposition(|&b| b == b'\n').map_or(&bytes[..0], |k| &bytes[..=k]);
    let text = std::str::from_utf8(complete).with_context(|| format!("{name}: not UTF-8 text"))?;
    let map = ChannelMap::new();
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let log = match ext.as_str() {
        "las" => {
            if !text.contains("~A") {
                return Ok(None);
            }
            Log::from_las(&las::read(text, &name)?, &map, &name)?
        }
        "csv" => {
            if text.lines().count() < 2 {
                return Ok(None);
            }
            Log::from_csv(&csv_log::read(text, &name)?, &map, &name)?
        }
        _ => anyhow::bail!("{name}: --follow reads .las or .csv files, not '.{ext}'"),
    };
    Ok(Some(log))
}

/// The log's channels (one file: one time base).
fn aligned(log: &Log, name: &str) -> Result<Aligned> {
    let get = |c: Channel| log.get(c).map(|ch| ch.values.clone());
    let need = |c: Channel| get(c).ok_or_else(|| anyhow::anyhow!("{name}: no {} channel", c.name()));
    Ok(Aligned {
        time: need(Channel::Time)?,
        bit_depth: need(Channel::BitDepth)?,
        hole_depth: need(Channel::HoleDepth)?,
        hookload: need(Channel::Hookload)?,
        torque: need(Channel::SurfaceTorque)?,
        rpm: need(Channel::SurfaceRpm)?,
        flow: get(Channel::FlowIn).unwrap_or_default(),
        rop: get(Channel::Rop).unwrap_or_default(),
        downhole_tension: get(Channel::DownholeTension).unwrap_or_default(),
        bit_rpm: get(Channel::BitRpm).unwrap_or_default(),
    })
}

/// The samples of `log` from index `from` on.
fn tail(log: &Aligned, from: usize) -> Aligned {
    let cut = |v: &Vec<f64>| if v.is_empty() { Vec::new() } else { v[from..].to_vec() };
    Aligned {
        time: cut(&log.time),
        bit_depth: cut(&log.bit_depth),
        hole_depth: cut(&log.hole_depth),
        hookload: cut(&log.hookload),
        torque: cut(&log.torque),
        rpm: cut(&log.rpm),
        flow: cut(&log.flow),
        rop: cut(&log.rop),
        downhole_tension: cut(&log.downhole_tension),
        bit_rpm: cut(&log.bit_rpm),
    }
}

fn print_line(d: &Display, log: &Aligned, r: &Interpretation, i: usize) -> Result<()> {
    outln!(
        "{:>10} {:>20} {:>9} {:>9} {:>9} {:>9} {:>9} {:>6}",
        cell(log.time[i], 1),
        r.state[i].name(),
        cell(d.force(log.hookload[i]), 1),
        cell(d.force(r.model_hookload[i]), 1),
        cell(d.force(r.surface_wob[i]), 1),
        cell(d.force(r.downhole_wob[i]), 1),
        cell(d.torque(r.bit_torque[i]), 2),
        cell(r.stick_slip_index[i], 2)
    );
    Ok(())
}

/// Follows `path` until `idle` s pass without new data (or for ever).
pub fn run(well: &Well, settings: &Settings, batch: &Interpretation, path: &Path, idle: Option<f64>, d: &Display) -> Result<()> {
    let name = path.display().to_string();
    let live = Settings { calibrate: false, ..*settings };
    outln!(
        "following {name}: {:>10} {:>20} {:>9} {:>9} {:>9} {:>9} {:>9} {:>6}",
        "time_s",
        "state",
        format!("HL {}", d.force.0),
        "model",
        "WOB surf",
        "WOB dh",
        format!("TOB {}", d.torque.0),
        "SSI"
    );
    let latency = settings.thresholds.velocity_window / 2.0;
    let mut printed = f64::NEG_INFINITY;
    let mut last_len = None;
    let mut quiet_since = std::time::Instant::now();
    loop {
        let len = std::fs::metadata(path).map(|m| m.len()).ok();
        if len != last_len {
            last_len = len;
            quiet_since = std::time::Instant::now();
            if let Some(log) = read(path)? {
                let all = aligned(&log, &name)?;
                let n = all.time.len();
                let newest = all.time.iter().copied().filter(|t| t.is_finite()).fold(f64::NEG_INFINITY, f64::max);
                let first_new = all.time.partition_point(|&t| t <= printed);
                if first_new < n {
                    let start = all.time.partition_point(|&t| t < all.time[first_new] - HISTORY);
                    let window = tail(&all, start);
                    let r = interpret(well, &window.samples(), &live, Some(&batch.calibration), &|_, _, _| {})
                        .map_err(|e| anyhow::anyhow!("{name}: interpret: {e}"))?;
                    for i in (first_new - start)..window.time.len() {
                        if window.time[i] > newest - latency {
                            break;
                        }
                        print_line(d, &window, &r, i)?;
                        printed = window.time[i];
                    }
                }
            }
        } else if idle.is_some_and(|s| quiet_since.elapsed().as_secs_f64() >= s) {
            return Ok(());
        }
        std::thread::sleep(POLL);
    }
}
