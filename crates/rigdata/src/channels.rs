//! The drilling channels a log's mnemonics are mapped to, with the common
//! aliases of WITS0, WITSML (Volve), LAS and vendor exports
//! (`drilling-channels.md`), and an override file for the rest.

use crate::units::Quantity;
use std::collections::HashMap;

/// A channel the interpretation knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// Time stamp.
    Time,
    /// Bit depth (MD).
    BitDepth,
    /// Hole depth (MD of the bottom).
    HoleDepth,
    /// Block position (height).
    BlockPosition,
    /// Hookload.
    Hookload,
    /// Surface weight on bit.
    SurfaceWob,
    /// Surface torque.
    SurfaceTorque,
    /// Surface rotation speed.
    SurfaceRpm,
    /// Standpipe pressure.
    StandpipePressure,
    /// Flow in.
    FlowIn,
    /// Rate of penetration.
    Rop,
    /// Rig heave.
    Heave,
    /// The rig's own activity code.
    RigActivity,
    /// A downhole sub's true axial force (tension positive).
    DownholeTension,
    /// Bit (downhole) rotation speed.
    BitRpm,
}

impl Channel {
    /// Every channel.
    pub const ALL: [Channel; 15] = [
        Channel::Time,
        Channel::BitDepth,
        Channel::HoleDepth,
        Channel::BlockPosition,
        Channel::Hookload,
        Channel::SurfaceWob,
        Channel::SurfaceTorque,
        Channel::SurfaceRpm,
        Channel::StandpipePressure,
        Channel::FlowIn,
        Channel::Rop,
        Channel::Heave,
        Channel::RigActivity,
        Channel::DownholeTension,
        Channel::BitRpm,
    ];

    /// What the channel measures.
    pub fn quantity(self) -> Quantity {
        match self {
            Channel::Time => Quantity::Time,
            Channel::BitDepth | Channel::HoleDepth | Channel::BlockPosition | Channel::Heave => Quantity::Length,
            Channel::Hookload | Channel::SurfaceWob | Channel::DownholeTension => Quantity::Force,
            Channel::SurfaceTorque => Quantity::Torque,
            Channel::SurfaceRpm | Channel::BitRpm => Quantity::RotationSpeed,
            Channel::StandpipePressure => Quantity::Pressure,
            Channel::FlowIn => Quantity::FlowRate,
            Channel::Rop => Quantity::Speed,
            Channel::RigActivity => Quantity::Dimensionless,
        }
    }

    /// Its name in outputs and override files.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Time => "time",
            Channel::BitDepth => "bit_depth",
            Channel::HoleDepth => "hole_depth",
            Channel::BlockPosition => "block_position",
            Channel::Hookload => "hookload",
            Channel::SurfaceWob => "surface_wob",
            Channel::SurfaceTorque => "surface_torque",
            Channel::SurfaceRpm => "surface_rpm",
            Channel::StandpipePressure => "standpipe_pressure",
            Channel::FlowIn => "flow_in",
            Channel::Rop => "rop",
            Channel::Heave => "heave",
            Channel::RigActivity => "rig_activity",
            Channel::DownholeTension => "downhole_tension",
            Channel::BitRpm => "bit_rpm",
        }
    }

    /// The common mnemonics and column names (normalised by [`key`]).
    fn aliases(self) -> &'static [&'static str] {
        match self {
            Channel::Time => &["time", "datetime", "date time", "etim", "index", "timestamp", "time s", "datetime parsed"],
            Channel::BitDepth => &["bitdep", "dbtm", "deptbitm", "bit depth", "bitdepth", "bdep", "dbit"],
            Channel::HoleDepth => &["dmea", "deptmeas", "mdepth", "hole depth", "holedepth", "total depth", "tdep", "dept", "depth", "md"],
            Channel::BlockPosition => &["bpos", "blkpos", "blockcomp", "block position", "block height", "block ht", "blkh", "hkh"],
            Channel::Hookload => &["hkld", "hkla", "hkld avg", "hookload", "hook load", "total hookload", "hkl", "hkld_avg"],
            Channel::SurfaceWob => &["woba", "wob", "wob avg", "weight on bit", "swob", "wob_avg"],
            Channel::SurfaceTorque => &["tqa", "torqa", "torque", "torque avg", "surface torque", "average surface torque", "stor", "torque_avg"],
            Channel::SurfaceRpm => &["rpma", "surf rpm", "rpm", "rotary speed", "average rotary speed", "srpm", "surf_rpm"],
            Channel::StandpipePressure => &["sppa", "spp", "pump", "stand pipe pressure", "standpipe pressure", "pump pressure"],
            Channel::FlowIn => &["mfia", "flowin", "flow in", "mud flow in", "tfla"],
            Channel::Rop => &["ropa", "rop", "rop avg", "rate of penetration", "rop_avg"],
            Channel::Heave => &["heave", "rig heave", "righeave", "hve"],
            Channel::RigActivity => &["actc", "rigactivitycode", "rig activity code", "rig mode", "rigmode", "activity"],
            Channel::DownholeTension => &["dhtens", "dh tension", "downhole tension", "sub tension", "dtens", "tens dh"],
            Channel::BitRpm => &["bit rpm", "bitrpm", "dhrpm", "dh rpm", "downhole rpm", "brpm", "rpm dh"],
        }
    }
}

/// A mnemonic or column name normalised for matching: lower case, runs of
/// spaces, dots, dashes and underscores to one space, trimmed.
pub fn key(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for c in name.trim().chars().flat_map(char::to_lowercase) {
        if matches!(c, ' ' | '.' | '-' | '_' | '\t') {
            if !out.ends_with(' ') && !out.is_empty() {
                out.push(' ');
            }
        } else {
            out.push(c);
        }
    }
    out.trim_end().to_string()
}

/// Mnemonic → channel: the built-in aliases, then the user's overrides
/// (which win).
#[derive(Debug, Clone, Default)]
pub struct ChannelMap {
    overrides: HashMap<String, Option<Channel>>,
}

/// An override file: `[channels]` table of mnemonic = channel name, or
/// `"ignore"` to leave a column unmapped.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct OverrideFile {
    channels: HashMap<String, String>,
}

impl ChannelMap {
    /// The built-in aliases only.
    pub fn new() -> Self {
        ChannelMap::default()
    }

    /// Reads overrides from TOML text (`[channels]` with `MNEMONIC =
    /// "hookload"` or `"ignore"`); `source` names the file in errors.
    pub fn with_overrides(text: &str, source: &str) -> Result<Self, crate::RigDataError> {
        let file: OverrideFile = toml::from_str(text).map_err(|e| crate::RigDataError::Format { file: source.to_string(), line: 0, message: e.to_string() })?;
        let mut overrides = HashMap::new();
        for (mnemonic, target) in file.channels {
            let channel = if target == "ignore" {
                None
            } else {
                Some(Channel::ALL.into_iter().find(|c| c.name() == target).ok_or_else(|| crate::RigDataError::Format {
                    file: source.to_string(),
                    line: 0,
                    message: format!(
                        "channel '{target}' for '{mnemonic}' is not known; expected one of {} or \"ignore\"",
                        Channel::ALL.iter().map(|c| c.name()).collect::<Vec<_>>().join(", ")
                    ),
                })?)
            };
            overrides.insert(key(&mnemonic), channel);
        }
        Ok(ChannelMap { overrides })
    }

    /// The channel `mnemonic` stands for, if any.
    pub fn channel(&self, mnemonic: &str) -> Option<Channel> {
        let k = key(mnemonic);
        if let Some(c) = self.overrides.get(&k) {
            return *c;
        }
        Channel::ALL.into_iter().find(|c| c.aliases().iter().any(|a| key(a) == k))
    }
}
