//! `drillstring check CASE`.

use super::{case_model_mesh, load_case};
use crate::cli::CaseArgs;
use crate::display::Display;
use anyhow::Result;
use drillstring::hole::HoleKind;

pub fn run(a: &CaseArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    // Every validation the models run (loading the case validated its
    // operations and trip schedule): the mesh and model at the bit depth
    // (passage through the hole, floating pipe, solver settings).
    let mesh = case_model_mesh(&case)?;
    let d = Display::new(a.units);
    let (l, f) = (d.length.0, d.force.0);
    outln!("case: {} ({})", if case.title.is_empty() { "untitled" } else { &case.title }, case.file);
    let st = case.survey.stations();
    let (md0, md1) = wellpath::Trajectory::md_range(case.trajectory.as_dyn());
    let mc = wellpath::MinCurve::new(&case.survey);
    let max_dls = mc.points().iter().fold((0.0f64, 0.0f64), |acc, p| if p.dls > acc.0 { (p.dls, p.md) } else { acc });
    let last = mc.points().last().expect("survey has stations");
    outln!(
        "well: {} stations, MD {:.1}–{:.1} {l}, TVD at TD {:.1} {l}, max DLS {:.2} {} at {:.1} {l}, trajectory model {}",
        st.len(),
        d.len(md0),
        d.len(md1),
        d.len(last.position.tvd),
        d.dls(max_dls.0),
        d.dls_label,
        d.len(max_dls.1),
        case.trajectory.name()
    );
    let (closure, closure_azi) = last.closure();
    outln!(
        "  vertical section at TD {:.1} {l} (azimuth {:.1}°), closure {:.1} {l} at {:.1}°",
        d.len(last.vertical_section(case.vs_azimuth)),
        case.vs_azimuth.to_degrees(),
        d.len(closure),
        closure_azi.to_degrees()
    );
    outln!("hole:");
    let mut top = 0.0;
    for s in case.hole.sections() {
        let kind = if s.kind == HoleKind::Cased { "cased" } else { "open " };
        outln!(
            "  {kind} {:>9.1}–{:<9.1} {l}  diameter {:.3} in  friction axial {:.2} rotational {:.2}",
            d.len(top),
            d.len(s.bottom_md),
            s.diameter / 0.0254,
            s.mu_axial,
            s.mu_rotational
        );
        top = s.bottom_md;
    }
    outln!(
        "fluid: inside {:.2} ppg ({:.0} kg/m³), annulus {:.2} ppg ({:.0} kg/m³)",
        case.fluid.inside_density / 119.826_427,
        case.fluid.inside_density,
        case.fluid.annulus_density / 119.826_427,
        case.fluid.annulus_density
    );
    outln!("string (bit up):");
    outln!(
        "  {:<34} {:>8} {:>8} {:>10} {:>10} {:>12} {:>12}",
        "component",
        "OD in",
        "ID in",
        format!("length {l}"),
        "w lb/ft",
        format!("air {f}"),
        format!("buoyed {f}")
    );
    for c in case.string.components() {
        let wb = c.buoyed_weight_per_length(case.fluid.inside_density, case.fluid.annulus_density);
        outln!(
            "  {:<34} {:>8.3} {:>8.3} {:>10.1} {:>10.2} {:>12.2} {:>12.2}",
            c.spec.name,
            c.spec.od / 0.0254,
            c.spec.id / 0.0254,
            d.len(c.spec.length),
            c.weight_per_length / 14.593_903,
            d.force(c.weight_per_length * c.spec.length),
            d.force(wb * c.spec.length)
        );
    }
    outln!(
        "  total length {:.1} {l}; weight in air {:.2} {f}; buoyed {:.2} {f}",
        d.len(case.string.length()),
        d.force(case.string.weight_in_air()),
        d.force(case.string.buoyed_weight(&case.fluid))
    );
    outln!(
        "bit depth {:.1} {l}; mesh step {:.3} m ({} elements); block weight {:.2} {f}; buckling on the {} clearance",
        d.len(case.bit_depth),
        case.mesh.step,
        mesh.len(),
        d.force(case.soft.block_weight),
        case.soft.clearance.name().replace('_', " ")
    );
    outln!("operations: {}", case.operations.iter().map(|o| o.name.as_str()).collect::<Vec<_>>().join(", "));
    for w in &case.warnings {
        outln!("warning: {w}");
    }
    outln!("ok");
    Ok(())
}
