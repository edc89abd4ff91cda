//! What `simulate` and `sweep` share: the dynamics' own mesh, the checks of
//! the transient settings, the bit–rock law from the arguments, the
//! on-bottom model of a case at one WOB, and lists of set points.

use crate::case::Case;
use crate::cli::{BitArgs, BitLawKind, Controller, DynamicsArgs};
use crate::units::{parse, Quantity};
use anyhow::Result;
use drillstring::dynamics::bit_rock::BitLaw;
use drillstring::dynamics::bottom::RockContact;
use drillstring::dynamics::drilling::{Controls, Drilling, DrillingParameters, Stepping};
use drillstring::dynamics::string_chain::string_chains;
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::mesh::{Mesh, MeshOptions};
use drillstring::soft_string::{LoadCase, SoftStringModel, SoftStringResult};
use std::f64::consts::TAU;

/// Mass of the hook and top drive when the case gives no block weight, kg.
const DEFAULT_HOOK_MASS: f64 = 20e3;

/// Checks the shared settings.
pub fn check(d: &DynamicsArgs) -> Result<()> {
    if !(d.static_ratio.is_finite() && d.static_ratio >= 1.0) {
        anyhow::bail!("--static-ratio must be at least 1 (static friction is not below kinetic), got {}", d.static_ratio);
    }
    if !(d.element.is_finite() && d.element >= 0.5) {
        anyhow::bail!("--element must be at least 0.5 m, got {}", d.element);
    }
    for (v, name) in [(d.damping, "damping"), (d.axial_damping, "axial-damping"), (d.static_speed, "static-speed")] {
        if !(v.is_finite() && v >= 0.0) {
            anyhow::bail!("--{name} must be a non-negative number, got {v}");
        }
    }
    for (v, name) in [(d.top_drive_inertia, "top-drive-inertia"), (d.bandwidth, "bandwidth")] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("--{name} must be a positive number, got {v}");
        }
    }
    if let Some(f) = d.soft_torque_hz.filter(|f| !(f.is_finite() && *f > 0.0)) {
        anyhow::bail!("--soft-torque-hz must be a positive number, got {f}");
    }
    if !(d.soft_torque_rate.is_finite() && d.soft_torque_rate >= 0.0) {
        anyhow::bail!("--soft-torque-rate must be a non-negative number, got {}", d.soft_torque_rate);
    }
    if let Some(t) = d.torque_limit {
        if !(t.is_finite() && t > 0.0) {
            anyhow::bail!("--torque-limit must be a positive number, got {t}");
        }
    }
    Ok(())
}

/// The dynamics' own mesh of the case: elements of `--element` m, tool
/// joints smeared (a 0.5 m joint as its own element would set a 50 µs
/// stable step).
pub fn mesh(case: &Case, d: &DynamicsArgs) -> Result<Mesh> {
    let options = MeshOptions { step: d.element, joint_nodes: false };
    Mesh::build(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, case.bit_depth, &options).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))
}

/// The shortest chain element, m: the requested element (the mesh's
/// shorter elements, split at survey stations and component ends, are
/// merged until a chain element is at least this long).
pub fn chain_length(d: &DynamicsArgs) -> f64 {
    d.element
}

/// The bit–rock law of the arguments for a bit of `radius` m (the hole's
/// at the bit).
pub fn bit_law(b: &BitArgs, radius: f64) -> Result<BitLaw> {
    let law = match b.bit_law {
        BitLawKind::Friction => BitLaw::Friction {
            effective_radius: 2.0 / 3.0 * radius,
            mu_static: b.bit_mu_static,
            mu_kinetic: b.bit_mu_kinetic,
            decay: b.bit_decay_rpm / 60.0 * TAU,
            drillability: b.drillability_mm_per_kn * 1e-3 / 1e3,
        },
        BitLawKind::DepthOfCut => BitLaw::DepthOfCut {
            radius,
            energy: b.rock_energy_mpa * 1e6,
            zeta: b.zeta,
            contact_weight: b.contact_weight_kn * 1e3,
            contact_friction: b.contact_friction,
        },
    };
    law.validate().map_err(|m| anyhow::anyhow!("bit–rock law: {m}"))?;
    rock_contact(b).validate(&law).map_err(|m| anyhow::anyhow!("--rock-stiffness-mn-per-m, --blades, --flat-speed-mm-s: {m}"))?;
    Ok(law)
}

/// How the bit meets the rock: the rock spring on a flat bottom, or with
/// `--blades` the regenerative cut.
pub fn rock_contact(b: &BitArgs) -> RockContact {
    if b.blades == 0 {
        RockContact::Spring(b.rock_stiffness_mn_per_m * 1e6)
    } else {
        RockContact::Regenerative { blades: b.blades, flat_speed: b.flat_speed_mm_s * 1e-3 }
    }
}

/// The bit's radius, m: the hole's at the last element.
pub fn bit_radius(mesh: &Mesh) -> f64 {
    mesh.elements.last().map_or(0.1, |e| e.contact_radius + e.clearance)
}

/// The on-bottom model of the case drilling with `wob` N at `rpm`: the
/// wall forces the soft string's for rotary drilling with that weight, the
/// law's bit torque and rate of penetration; with that soft-string result.
pub fn drilling_at(case: &Case, mesh: &Mesh, wob: f64, rpm: f64, d: &DynamicsArgs, b: &BitArgs) -> Result<(Drilling, SoftStringResult)> {
    let named = |e: drillstring::error::ModelError| anyhow::anyhow!("{}: {e}", case.file);
    let law = bit_law(b, bit_radius(mesh))?;
    let omega = rpm / 60.0 * TAU;
    let load = LoadCase::rotary_drilling(wob, law.torque(wob, omega), rpm, law.rate_of_penetration(wob, omega));
    let soft = SoftStringModel::new(mesh, &case.soft).map_err(named)?.solve(&load).map_err(named)?;
    let radius = mesh.elements.iter().map(|e| e.contact_radius).sum::<f64>() / mesh.elements.len().max(1) as f64;
    let parameters = DrillingParameters {
        rock: rock_contact(b),
        axial_damping: d.axial_damping,
        torsional_damping: d.damping,
        static_ratio: d.static_ratio,
        static_speed: d.static_speed / 60.0 * TAU * radius,
    };
    Ok((Drilling::on_mesh(mesh, &soft, law, &parameters, chain_length(d)).map_err(named)?, soft))
}

/// The top drive of the arguments on `mesh`'s string, its motor limited
/// to --torque-limit (by default three times `torque` N·m). Soft torque
/// takes k_p as the torsional impedance ρcJ = J √(Gρ) of the top component.
pub fn top_drive(d: &DynamicsArgs, mesh: &Mesh, torque: f64) -> TopDrive {
    let limit = d.torque_limit.unwrap_or(3.0 * torque.abs().max(1e3));
    match d.controller {
        Controller::Stiff => TopDrive::stiff(d.top_drive_inertia, d.bandwidth, limit),
        Controller::SoftTorque => TopDrive::soft_torque(d.top_drive_inertia, top_impedance(mesh), d.soft_torque_rate, limit),
        Controller::SoftTorqueTuned => {
            let frequency = d.soft_torque_hz.map_or_else(|| first_torsional_frequency(mesh, d), |f| f * TAU);
            TopDrive::soft_torque_tuned(d.top_drive_inertia, top_impedance(mesh), frequency, limit)
        }
    }
}

/// The torsional impedance ρcJ = J √(Gρ) of the string's top component, N·m·s.
fn top_impedance(mesh: &Mesh) -> f64 {
    let spec = &mesh.components[mesh.elements.first().map_or(0, |e| e.component)].spec;
    let j = std::f64::consts::PI / 32.0 * (spec.od.powi(4) - spec.id.powi(4));
    j * (spec.material.shear_modulus * spec.material.density).sqrt()
}

/// The first torsional natural frequency of the string's chain with its
/// top held (the stick-slip mode soft torque is tuned to), rad/s; 1 rad/s
/// if the chain cannot be built (the run then reports why).
fn first_torsional_frequency(mesh: &Mesh, d: &DynamicsArgs) -> f64 {
    string_chains(mesh, chain_length(d)).ok().and_then(|c| c.torsion.natural_frequencies(1).first().copied()).map_or(1.0, |f| f * TAU)
}

/// The rig's set-up: the top drive of the arguments (see [`top_drive`]),
/// the hook's mass from the case's block weight (20 t when it gives none),
/// stepped explicitly.
pub fn controls(case: &Case, mesh: &Mesh, d: &DynamicsArgs, rpm: f64, wob: f64, perturbation: f64, torque: f64) -> Controls {
    let block = case.soft.block_weight / drillstring::GRAVITY;
    Controls {
        rpm,
        wob,
        top_drive: top_drive(d, mesh, torque),
        hook_mass: if block > 0.0 { block } else { DEFAULT_HOOK_MASS },
        perturbation,
        stepping: Stepping::Explicit,
    }
}

/// Set points: "first:last:step" or a list "a,b,c", each followed by a unit
/// when `q` is given (once, at the end: "10:40:10 klbf"); in SI.
pub fn set_points(text: &str, q: Option<Quantity>, what: &str) -> Result<Vec<f64>> {
    let t = text.trim();
    let (numbers, unit) = match q {
        Some(_) => {
            let split = t.rfind(|c: char| c.is_ascii_digit() || c == '.').map_or(0, |i| i + 1);
            (&t[..split], t[split..].trim())
        }
        None => (t, ""),
    };
    let value = |s: &str| -> Result<f64> {
        let s = s.trim();
        match q {
            Some(q) => parse(&format!("{s} {unit}"), q).map_err(|m| anyhow::anyhow!("--{what}: {m}")),
            None => s.parse::<f64>().map_err(|_| anyhow::anyhow!("--{what}: '{s}' is not a number")),
        }
    };
    let points: Vec<f64> = if numbers.contains(':') {
        let parts: Vec<&str> = numbers.split(':').collect();
        let [first, last, step] = parts[..] else {
            anyhow::bail!("--{what}: expected first:last:step, got '{t}'");
        };
        let (first, last, step) = (value(first)?, value(last)?, value(step)?);
        if !(step > 0.0 && last >= first) {
            anyhow::bail!("--{what}: the step must be positive and the last not below the first, got '{t}'");
        }
        let count = ((last - first) / step + 1e-9).floor() as usize + 1;
        if count > MAX_SET_POINTS {
            anyhow::bail!("--{what}: {count} set points, more than {MAX_SET_POINTS}");
        }
        (0..count).map(|k| first + k as f64 * step).collect()
    } else {
        numbers.split(',').map(value).collect::<Result<_>>()?
    };
    if points.is_empty() || points.len() > MAX_SET_POINTS || points.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        anyhow::bail!("--{what}: expected 1 to {MAX_SET_POINTS} positive values, got '{t}'");
    }
    Ok(points)
}

/// Most set points along one axis of a sweep.
const MAX_SET_POINTS: usize = 200;
