//! The string of a mesh as the axial and torsional chains (node 0 at the
//! surface): each chain element one mesh element, or a run of consecutive
//! ones merged until it is at least `min_length` long (meshes split at
//! survey stations and component ends leave centimetre elements that would
//! set a microsecond stable step). A merged element keeps the run's
//! compliance (Σ h/EA, Σ h/GJ: springs in series), mass and polar mass
//! moment; the buoyed weight's along-hole component is lumped at the
//! nodes (half of each run's weight ΔTVD to each end), and each node
//! carries the largest contact radius of the mesh nodes lumped into it.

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
    /// The share of it lumped at the held surface node (half the first
    /// element's), N: the hookload is the first element's tension plus it.
    pub top_weight: f64,
    /// Contact radius at each free node, m.
    pub contact_radius: Vec<f64>,
    /// MD of each free node, m.
    pub md: Vec<f64>,
    /// For each free node, the last mesh node lumped into it (the node it
    /// sits on); it takes the mesh nodes after the previous one's.
    pub mesh_node: Vec<usize>,
}

impl StringChains {
    /// Sums a quantity given at every mesh node (a wall force, N) onto the
    /// chain's free nodes: each mesh node to the first chain node at or
    /// below it (the surface node's share is dropped: it is held).
    pub fn lumped(&self, per_mesh_node: &[f64]) -> Vec<f64> {
        let mut first = 1;
        self.mesh_node
            .iter()
            .map(|&last| {
                let sum = per_mesh_node.get(first..=last).map_or(0.0, |s| s.iter().sum());
                first = last + 1;
                sum
            })
            .collect()
    }
}

/// The chains of `mesh`, elements at least `min_length` m long where the
/// mesh allows (0 keeps the mesh's elements).
pub fn string_chains(mesh: &Mesh, min_length: f64) -> Result<StringChains, ModelError> {
    if mesh.elements.is_empty() {
        return Err(ModelError::Invalid { item: "dynamics chain".into(), message: "the mesh has no elements".into() });
    }
    // Runs of mesh elements [start, end) forming each chain element.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let (mut start, mut length) = (0, 0.0);
    for (k, e) in mesh.elements.iter().enumerate() {
        length += e.length;
        if length >= min_length {
            runs.push((start, k + 1));
            (start, length) = (k + 1, 0.0);
        }
    }
    if start < mesh.elements.len() {
        match runs.last_mut() {
            Some(last) => last.1 = mesh.elements.len(),
            None => runs.push((start, mesh.elements.len())),
        }
    }
    let mut axial = Vec::with_capacity(runs.len());
    let mut torsion = Vec::with_capacity(runs.len());
    let mut weight = Vec::with_capacity(runs.len());
    for &(a, b) in &runs {
        let (mut l, mut axial_compliance, mut torsion_compliance, mut mass, mut polar, mut w) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for k in a..b {
            let e = &mesh.elements[k];
            let c = &mesh.components[e.component];
            let m = &c.spec.material;
            l += e.length;
            axial_compliance += e.length / (m.youngs_modulus * e.area_body);
            torsion_compliance += e.length / c.gj;
            mass += e.w_air / crate::GRAVITY * e.length;
            polar += m.density * c.polar_inertia * e.length;
            w += e.w_buoyed * (mesh.nodes[k + 1].position.tvd - mesh.nodes[k].position.tvd);
        }
        axial.push(LineSection { length: l, stiffness: l / axial_compliance, inertia: mass / l, elements: 1 });
        torsion.push(LineSection { length: l, stiffness: l / torsion_compliance, inertia: polar / l, elements: 1 });
        weight.push(w);
    }
    let n = runs.len();
    let gravity = (0..n).map(|k| 0.5 * weight[k] + if k + 1 < n { 0.5 * weight[k + 1] } else { 0.0 }).collect();
    let mesh_node: Vec<usize> = runs.iter().map(|r| r.1).collect();
    let mut first = 1;
    let contact_radius = mesh_node
        .iter()
        .map(|&last| {
            // The elements touching mesh nodes first..=last.
            let r = (first - 1..=last.min(mesh.elements.len() - 1)).map(|k| mesh.elements[k].contact_radius).fold(0.0, f64::max);
            first = last + 1;
            r
        })
        .collect();
    Ok(StringChains {
        axial: Line::new(&axial, 0.0)?,
        torsion: Line::new(&torsion, 0.0)?,
        gravity,
        top_weight: 0.5 * weight[0],
        contact_radius,
        md: mesh_node.iter().map(|&i| mesh.nodes[i].md).collect(),
        mesh_node,
    })
}
