//! The string of a mesh as the axial and torsional chains (one chain
//! element per mesh element, node 0 at the surface): EA and GJ of the
//! element's body, its mass per length from its weight in air (tool joints
//! included) and its polar mass moment ρJ; the buoyed weight's along-hole
//! component lumped at the nodes (the axial chain's gravity), and each
//! node's contact radius for wall friction torque.

use super::line::{Line, LineSection};
use crate::error::ModelError;
use crate::mesh::Mesh;

/// The axial and torsional chains of a string and what acts on their nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct StringChains {
    /// Axial chain (positions m, positive down-hole).
    pub axial: Line,
    /// Torsional chain (angles rad).
    pub torsion: Line,
    /// Buoyed weight's along-hole component at each free node, N (down-hole positive).
    pub gravity: Vec<f64>,
    /// Contact radius at each free node, m (the larger of the elements' on either side).
    pub contact_radius: Vec<f64>,
    /// MD of each free node, m.
    pub md: Vec<f64>,
}

/// The chains of `mesh`.
pub fn string_chains(mesh: &Mesh) -> Result<StringChains, ModelError> {
    let mut axial = Vec::with_capacity(mesh.elements.len());
    let mut torsion = Vec::with_capacity(mesh.elements.len());
    for e in &mesh.elements {
        let c = &mesh.components[e.component];
        let m = &c.spec.material;
        let mass = e.w_air / crate::GRAVITY;
        axial.push(LineSection { length: e.length, stiffness: m.youngs_modulus * e.area_body, inertia: mass, elements: 1 });
        torsion.push(LineSection { length: e.length, stiffness: c.gj, inertia: m.density * c.polar_inertia, elements: 1 });
    }
    let n = mesh.elements.len();
    let weight = |k: usize| {
        let e = &mesh.elements[k];
        0.5 * e.w_buoyed * (mesh.nodes[k + 1].position.tvd - mesh.nodes[k].position.tvd)
    };
    let gravity = (0..n).map(|k| weight(k) + if k + 1 < n { weight(k + 1) } else { 0.0 }).collect();
    let contact_radius = (0..n).map(|k| mesh.elements[k].contact_radius.max(mesh.elements.get(k + 1).map_or(0.0, |e| e.contact_radius))).collect();
    Ok(StringChains {
        axial: Line::new(&axial, 0.0)?,
        torsion: Line::new(&torsion, 0.0)?,
        gravity,
        contact_radius,
        md: mesh.nodes[1..].iter().map(|n| n.md).collect(),
    })
}
