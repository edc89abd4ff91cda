//! Command-line arguments.

use crate::display::UnitSystem;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Drillstring mechanics: well trajectories, torque & drag, buckling, stresses.
#[derive(Debug, Parser)]
#[command(name = "drillstring", version, about, long_about = None)]
pub struct Cli {
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// Commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Compute a survey's trajectory (minimum curvature): table, CSV, JSON, plots.
    Survey(SurveyArgs),
    /// Validate a case and print a summary of string, hole and warnings.
    Check(CaseArgs),
    /// Run the case's operations with the soft-string torque & drag model.
    Td(TdArgs),
    /// Hookload and torque vs bit depth for every friction pair (broomstick chart).
    Broomstick(BroomstickArgs),
    /// Print the embedded example case (seed 001 extended-reach well) as TOML.
    Example,
    /// Import rig logs (LAS 2.0, WITSML 1.4.1.1 log XML, CSV with units in
    /// the header) into a well's SQLite database; a file already imported
    /// adds nothing, an interrupted import leaves the database as it was.
    Ingest(IngestArgs),
    /// Write a case file (trajectory, string, hole) from a WITSML 1.4.1.1
    /// wellbore folder (its trajectory, tubular and wbGeometry objects).
    ImportWitsml(ImportWitsmlArgs),
    /// Write synthetic rig data (LAS 2.0 surface channels from the model:
    /// trips with connections, reaming, rotary drilling with a known WOB and
    /// a stick-slip stretch, sliding; noise and gaps) and its truth (CSV).
    Synth(SynthArgs),
    /// Interpret a well's time-indexed surface log from its database: rig
    /// state, friction calibrated on the trips (wellbore and by depth
    /// interval), model hookload, surface and downhole WOB, torque on bit,
    /// stick-slip; per-sample CSV and JSON, plots, and the results stored
    /// back; `--follow FILE` then interprets a growing log live.
    Interpret(InterpretArgs),
    /// Fit friction factors (wellbore and by depth interval, axial and
    /// rotational) to measured pickup, slackoff and rotating-off-bottom
    /// points of a stand table, with the model beside the measured and any
    /// reference (e.g. predicted) values: table, JSON, broomstick plots.
    Calibrate(CalibrateArgs),
    /// Transient dynamics of the case's string with the reduced
    /// axial–torsional model: rotating off bottom (torsion, the top drive
    /// started from rest) or drilling on bottom (`--on-bottom`: axial and
    /// torsional chains coupled by the wall's friction and a bit–rock law);
    /// top drive with PI speed control, wall friction static above
    /// kinetic; time series, envelopes, stick-slip index, WOB
    /// fluctuation, plots.
    Simulate(SimulateArgs),
    /// RPM × WOB sweep of on-bottom drilling runs in parallel: the stability
    /// map (stick-slip index, WOB fluctuation, friction torque), each pair
    /// classed safe, warning or danger, and the recommended RPM windows;
    /// table, CSV, JSON and a heat map.
    Sweep(SweepArgs),
}

/// `simulate` arguments.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The case.
    #[command(flatten)]
    pub source: CaseSource,
    /// Simulated time, s.
    #[arg(long, default_value_t = 60.0)]
    pub duration: f64,
    /// Top-drive set speed, rev/min.
    #[arg(long, default_value_t = 60.0)]
    pub rpm: f64,
    /// Drill on bottom (the bit–rock law; the reduced model from its steady state, the full model slacked off from hanging) instead of rotating off bottom.
    #[arg(long)]
    pub on_bottom: bool,
    /// Full model on bottom: the time from the start (the string rotating off bottom) to the slack-off onto the bit, s.
    #[arg(long, default_value_t = 5.0)]
    pub slack_off_from_s: f64,
    /// Full model on bottom: the time over which the hook slacks off from the hanging weight to the set WOB, s.
    #[arg(long, default_value_t = 5.0)]
    pub slack_off_s: f64,
    /// Set weight on bit on bottom, with its unit.
    #[arg(long, default_value = "20 klbf")]
    pub wob: String,
    /// The bit's speed at the start on bottom, as a share below the set speed (a perturbation of the steady state).
    #[arg(long, default_value_t = 0.1)]
    pub perturbation: f64,
    /// Trip a stand instead (axial chain, the block's stand profile, wall friction) with the surge or swab and the bottom-hole pressure.
    #[arg(long, conflicts_with = "on_bottom")]
    pub trip: bool,
    /// Stand length of the trip, with its unit.
    #[arg(long, default_value = "90 ft")]
    pub stand: String,
    /// The block's travel speed in the trip, with its unit (negative pulls out).
    #[arg(long, default_value = "-60 ft/min", allow_hyphen_values = true)]
    pub trip_speed: String,
    /// The block's acceleration and deceleration in the trip, m/s².
    #[arg(long, default_value_t = 0.3)]
    pub trip_accel: f64,
    /// The pipe's lower end is open (the displaced mud splits between annulus and bore); closed by default.
    #[arg(long)]
    pub open_end: bool,
    /// Mud viscosity (Newtonian) for surge and swab, mPa·s.
    #[arg(long, default_value_t = 30.0)]
    pub viscosity_mpa_s: f64,
    /// Interval of the written time series, s.
    #[arg(long, default_value_t = 0.05)]
    pub output_step: f64,
    /// Also write the time series as an Arrow IPC file (simulate.arrow: columnar, binary, for long runs).
    #[arg(long)]
    pub arrow: bool,
    /// Model: the reduced chains (off bottom the torsional chain), or the full model (the chains with the stiff string's lateral beam in time, wall contact), off or on bottom.
    #[arg(long, value_enum, default_value_t = DynamicsModel::Reduced)]
    pub model: DynamicsModel,
    /// Step of the full model's lateral integration, s (the chains' exchange with the beam; 20 ms resolves lateral motion to about 5 Hz — take 5–10 ms for whirl).
    #[arg(long, default_value_t = 0.02)]
    pub lateral_step: f64,
    /// Fatigue (full model): the S–N curve's exponent m in σᵐ N = C.
    #[arg(long, default_value_t = 3.0)]
    pub sn_m: f64,
    /// Fatigue (full model): the S–N curve's C, with σ in MPa (MPaᵐ).
    #[arg(long, default_value_t = 1e12)]
    pub sn_c_mpa: f64,
    /// Fatigue (full model): the endurance limit, MPa of stress range (ranges below it do no damage).
    #[arg(long, default_value_t = 0.0)]
    pub endurance_mpa: f64,
    /// Integrator (the reduced model off and on bottom; the full model steps explicitly).
    #[arg(long, value_enum, default_value_t = Integrator::Explicit)]
    pub integrator: Integrator,
    /// Step of the implicit integrators, s (the explicit one takes its stable step).
    #[arg(long, default_value_t = 0.005)]
    pub step: f64,
    /// The dynamics' settings.
    #[command(flatten)]
    pub dynamics: DynamicsArgs,
    /// The bit–rock law (on bottom).
    #[command(flatten)]
    pub bit: BitArgs,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `sweep` arguments.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The case.
    #[command(flatten)]
    pub source: CaseSource,
    /// Set speeds, rev/min: "first:last:step" or a list "40,60,80".
    #[arg(long, default_value = "40:200:20")]
    pub rpm: String,
    /// Set weights on bit with their unit: "first:last:step unit" or a list "10,20,30 klbf".
    #[arg(long, default_value = "10:40:10 klbf")]
    pub wob: String,
    /// Simulated time of each pair, s (statistics over its second half).
    #[arg(long, default_value_t = 30.0)]
    pub duration: f64,
    /// The bit's speed at the start, as a share below the set speed.
    #[arg(long, default_value_t = 0.1)]
    pub perturbation: f64,
    /// Largest stick-slip index of a safe pair.
    #[arg(long, default_value_t = 0.3)]
    pub max_stick_slip: f64,
    /// Model of each run: the reduced chains from their steady state, or the full model (the chains with the stiff string's lateral beam) from hanging still, slacked off onto the bit.
    #[arg(long, value_enum, default_value_t = DynamicsModel::Reduced)]
    pub model: DynamicsModel,
    /// Full model: step of the lateral integration, s (20 ms: about 5 Hz of lateral motion).
    #[arg(long, default_value_t = 0.02)]
    pub lateral_step: f64,
    /// Full model: the time from the start to the slack-off onto the bit, s.
    #[arg(long, default_value_t = 5.0)]
    pub slack_off_from_s: f64,
    /// Full model: the time over which the hook slacks off to the set WOB, s.
    #[arg(long, default_value_t = 5.0)]
    pub slack_off_s: f64,
    /// Largest WOB fluctuation (standard deviation over mean) of a safe pair.
    #[arg(long, default_value_t = 0.15)]
    pub max_wob_fluctuation: f64,
    /// The dynamics' settings.
    #[command(flatten)]
    pub dynamics: DynamicsArgs,
    /// The bit–rock law.
    #[command(flatten)]
    pub bit: BitArgs,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Settings of the transient models shared by `simulate` and `sweep`.
#[derive(Debug, Args)]
pub struct DynamicsArgs {
    /// Static over kinetic wall friction.
    #[arg(long, default_value_t = 1.0)]
    pub static_ratio: f64,
    /// Speed up to which the static friction holds, rev/min (on bottom, as a sliding speed at the pipe's contact radius).
    #[arg(long, default_value_t = 1.0)]
    pub static_speed: f64,
    /// Top-drive rotary inertia, kg·m².
    #[arg(long, default_value_t = 1000.0)]
    pub top_drive_inertia: f64,
    /// Element length of the dynamics mesh, m (tool joints smeared).
    #[arg(long, default_value_t = 5.0)]
    pub element: f64,
    /// Viscous fluid damping of the rotation, N·m·s per metre of string.
    #[arg(long, default_value_t = 0.2)]
    pub damping: f64,
    /// Viscous fluid damping of axial motion, N·s/m per metre of string (on bottom).
    #[arg(long, default_value_t = 5.0)]
    pub axial_damping: f64,
    /// Speed-controller bandwidth, rad/s.
    #[arg(long, default_value_t = 5.0)]
    pub bandwidth: f64,
    /// Motor torque limit, N·m (default three times the soft-string torque).
    #[arg(long)]
    pub torque_limit: Option<f64>,
    /// Speed controller of the top drive.
    #[arg(long, value_enum, default_value_t = Controller::Stiff)]
    pub controller: Controller,
    /// Soft torque's integral rate k_i/k_p, 1/s (well below the string's first torsional frequency).
    #[arg(long, default_value_t = 0.5)]
    pub soft_torque_rate: f64,
    /// Tuned soft torque's frequency, Hz (default the string's first torsional mode with the top held; the stick-slip period is longer).
    #[arg(long)]
    pub soft_torque_hz: Option<f64>,
}

/// A top-drive speed controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Controller {
    /// PI with both poles of the top drive's own loop at --bandwidth.
    Stiff,
    /// Soft torque: k_p the top pipe's torsional impedance ρcJ (waves arriving at the top absorbed), k_i = k_p × --soft-torque-rate.
    SoftTorque,
    /// Soft torque tuned to the string's first torsional mode (top held): k_p = ρcJ, k_i = J ω₀² (the top drive's inertia cancelled at ω₀, so the stick-slip mode's waves are absorbed).
    SoftTorqueTuned,
}

/// The bit–rock law and the rock under the bit.
#[derive(Debug, Args)]
pub struct BitArgs {
    /// Bit–rock law: friction (T = μ(Ω) r_e W, Stribeck decay) or depth-of-cut (Detournay–Defourny).
    #[arg(long, value_enum, default_value_t = BitLawKind::Friction)]
    pub bit_law: BitLawKind,
    /// Bit friction factor at rest (friction law).
    #[arg(long, default_value_t = 0.8)]
    pub bit_mu_static: f64,
    /// Bit friction factor sliding fast (friction law).
    #[arg(long, default_value_t = 0.5)]
    pub bit_mu_kinetic: f64,
    /// Decay speed of the bit's friction, rev/min (friction law).
    #[arg(long, default_value_t = 20.0)]
    pub bit_decay_rpm: f64,
    /// Depth of cut per revolution per kN of WOB, mm (friction law).
    #[arg(long, default_value_t = 0.05)]
    pub drillability_mm_per_kn: f64,
    /// Rock's intrinsic specific energy, MPa (depth-of-cut law).
    #[arg(long, default_value_t = 150.0)]
    pub rock_energy_mpa: f64,
    /// Cutters' force ratio ζ (depth-of-cut law).
    #[arg(long, default_value_t = 0.6)]
    pub zeta: f64,
    /// Weight the wear flats carry, kN (depth-of-cut law).
    #[arg(long, default_value_t = 20.0)]
    pub contact_weight_kn: f64,
    /// Wear flats' friction μγ (depth-of-cut law).
    #[arg(long, default_value_t = 0.5)]
    pub contact_friction: f64,
    /// Rock stiffness under the bit, MN/m (a flat bottom, `--blades 0`).
    #[arg(long, default_value_t = 100.0)]
    pub rock_stiffness_mn_per_m: f64,
    /// Blades of the bit for the regenerative cut (the depth from the surface the blade ahead left, Richard–Germay–Detournay); 0: a flat bottom on the rock spring, the cut from the present weight.
    #[arg(long, default_value_t = 0)]
    pub blades: u32,
    /// The bit's axial speed over which the wear flats' push rises from 0 to its whole (regenerative cut), mm/s.
    #[arg(long, default_value_t = 2.0)]
    pub flat_speed_mm_s: f64,
}

/// Which transient model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DynamicsModel {
    /// The torsional (off bottom) or axial–torsional chains.
    Reduced,
    /// The chains with the stiff string's lateral beam in time.
    Full,
}

/// A time integrator of the chains.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Integrator {
    /// Semi-implicit Euler at the stable step; static and kinetic friction with sticking.
    Explicit,
    /// Generalised-α (ρ∞ = 0.9) at --step; friction lagged, kinetic only.
    GeneralisedAlpha,
    /// Wilson-θ (θ = 1.4) at --step; friction lagged, kinetic only.
    WilsonTheta,
}

/// A bit–rock law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BitLawKind {
    /// Friction torque with a Stribeck decay; depth of cut proportional to WOB.
    Friction,
    /// Cutting and wear-flat contact (Detournay and Defourny).
    DepthOfCut,
}

/// The case of `interpret` and `calibrate`, with the rig's block weight.
#[derive(Debug, Args)]
pub struct RigCaseArgs {
    /// The case (well, string, hole, fluid, friction, block weight).
    #[arg(long, required_unless_present = "example")]
    pub case: Option<PathBuf>,
    /// Use the embedded example case instead of a file.
    #[arg(long, conflicts_with = "case")]
    pub example: bool,
    /// Weight of the travelling block and top drive, with its unit (default: the case's block_weight).
    #[arg(long)]
    pub block_weight: Option<String>,
}

/// How friction is calibrated.
#[derive(Debug, Args)]
pub struct FrictionArgs {
    /// Model grid along bit depth, m.
    #[arg(long, default_value_t = 10.0)]
    pub depth_step: f64,
    /// Incremental friction intervals, m (0: wellbore factors only).
    #[arg(long, default_value_t = 300.0)]
    pub interval: f64,
    /// Keep the casing's friction from the case (fit open hole only).
    #[arg(long)]
    pub hold_cased: bool,
}

/// `calibrate` arguments.
#[derive(Debug, Args)]
pub struct CalibrateArgs {
    /// The case.
    #[command(flatten)]
    pub rig: RigCaseArgs,
    /// Measured points (CSV: depth with its unit, hookload and/or torque
    /// with units, operation: pickup | slackoff | rotating; any other
    /// operation, e.g. "predicted pickup", is a reference drawn and tabled
    /// beside the fit).
    #[arg(long)]
    pub points: PathBuf,
    /// Calibration.
    #[command(flatten)]
    pub friction: FrictionArgs,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `interpret` arguments.
#[derive(Debug, Args)]
pub struct InterpretArgs {
    /// The case.
    #[command(flatten)]
    pub rig: RigCaseArgs,
    /// The well's database (written by `ingest`).
    #[arg(long)]
    pub db: PathBuf,
    /// The well's name in the database (default: the database's file stem).
    #[arg(long)]
    pub well: Option<String>,
    /// Calibration.
    #[command(flatten)]
    pub friction: FrictionArgs,
    /// Use the case's friction as it is (no calibration).
    #[arg(long)]
    pub no_calibrate: bool,
    /// Trailing window of the surface stick-slip index, s.
    #[arg(long, default_value_t = 10.0)]
    pub stick_slip_window: f64,
    /// Height of a downhole sub above the bit, m: its logged true tension
    /// (channel downhole_tension) is corrected to WOB beside the estimate.
    #[arg(long)]
    pub sub_height: Option<f64>,
    /// Rig-state thresholds (TOML, SI, the unit in every key, e.g.
    /// slips_enter_n, rotating_enter_rpm, min_duration_s; see docs/rig-data.md).
    #[arg(long)]
    pub thresholds: Option<PathBuf>,
    /// After the database's log, interpret this growing LAS or CSV file
    /// live, printing each new sample as it becomes final.
    #[arg(long)]
    pub follow: Option<PathBuf>,
    /// Stop following after this many seconds without new data (default: never).
    #[arg(long)]
    pub follow_idle: Option<f64>,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `synth` arguments.
#[derive(Debug, Args)]
pub struct SynthArgs {
    /// The case (its well, string, hole, fluid, friction and block weight; the plan ends at its bit depth).
    #[command(flatten)]
    pub source: CaseSource,
    /// Directory for synthetic.las and truth.csv.
    #[arg(long, default_value = "drillstring-out")]
    pub out: PathBuf,
    /// Seed of the noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Relative noise on hookload and torque.
    #[arg(long, default_value_t = 0.01)]
    pub noise: f64,
    /// Instead of the short plan, this many bit runs (trip in by stands,
    /// drill the case's last 40 % in stands with connections, trip out):
    /// long logs for benchmarks and demos.
    #[arg(long, default_value_t = 0)]
    pub runs: usize,
}

/// `import-witsml` arguments.
#[derive(Debug, Args)]
pub struct ImportWitsmlArgs {
    /// The wellbore's folder (searched for trajectory/, tubular/ and wbGeometry/ XML).
    pub dir: PathBuf,
    /// The case file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Which tubular (by its WITSML name) is the string (default: the longest).
    #[arg(long)]
    pub tubular: Option<String>,
    /// Fluid density (default seawater, "1025 kg/m3").
    #[arg(long, default_value = "1025 kg/m3")]
    pub density: String,
}

/// `ingest` arguments.
#[derive(Debug, Args)]
pub struct IngestArgs {
    /// Log files (.las, .xml, .csv).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// The database (created if missing).
    #[arg(long)]
    pub db: PathBuf,
    /// The well's name (default: the database's file stem).
    #[arg(long)]
    pub well: Option<String>,
    /// Channel overrides (TOML: [channels] MNEMONIC = "hookload" | "ignore").
    #[arg(long)]
    pub channels: Option<PathBuf>,
    /// Seconds added to the files' time index (a source whose clock is off
    /// by a known amount).
    #[arg(long, conflicts_with = "align_to", allow_negative_numbers = true)]
    pub time_shift: Option<f64>,
    /// Estimate each file's clock offset against this channel already in
    /// the well's database (e.g. hookload) by cross-correlation (seed 003)
    /// and remove it before storing.
    #[arg(long)]
    pub align_to: Option<String>,
    /// Largest offset searched by --align-to, s.
    #[arg(long, default_value_t = 600.0)]
    pub max_shift: f64,
}

/// Output options shared by the commands.
#[derive(Debug, Args)]
pub struct OutputArgs {
    /// Print JSON (SI units, unit in every key) to stdout instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Units of tables and plots.
    #[arg(long, value_enum, default_value_t = UnitSystem::Field)]
    pub units: UnitSystem,
    /// Directory for CSV, JSON and plot files.
    #[arg(long, default_value = "drillstring-out")]
    pub out: PathBuf,
    /// Do not write plots.
    #[arg(long)]
    pub no_plots: bool,
}

/// `survey` arguments.
#[derive(Debug, Args)]
pub struct SurveyArgs {
    /// Survey CSV with a header naming columns and units (md_ft,inc_deg,azi_deg or MD (m),Inc (deg),Azi (deg)).
    pub file: PathBuf,
    /// Vertical-section azimuth, degrees.
    #[arg(long, default_value_t = 0.0)]
    pub vs_azimuth_deg: f64,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Which case to use.
#[derive(Debug, Args)]
pub struct CaseSource {
    /// Case file (TOML, or JSON with a .json extension).
    #[arg(required_unless_present = "example")]
    pub case: Option<PathBuf>,
    /// Use the embedded example (seed 001 field case 1) instead of a file.
    #[arg(long, conflicts_with = "case")]
    pub example: bool,
}

/// `check` arguments.
#[derive(Debug, Args)]
pub struct CaseArgs {
    /// The case.
    #[command(flatten)]
    pub source: CaseSource,
    /// Units of the summary.
    #[arg(long, value_enum, default_value_t = UnitSystem::Field)]
    pub units: UnitSystem,
}

/// `td` arguments.
#[derive(Debug, Args)]
pub struct TdArgs {
    /// The case.
    #[command(flatten)]
    pub source: CaseSource,
    /// Which model: the soft string (default), the stiff string (the string
    /// as a beam in the hole with wall contact), the spline stiff string
    /// (continuous contact with bending shear), or all side by side.
    #[arg(long, value_enum, default_value_t = ModelChoice::Soft)]
    pub model: ModelChoice,
    /// How the stiff string's lateral statics are solved: Newton on the
    /// banded system (default), or damped dynamics integrated in time until
    /// at rest (seed 000's route, the slower reference).
    #[arg(long, value_enum, default_value_t = StiffRoute::Direct)]
    pub stiff_route: StiffRoute,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The torque & drag model of `td`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelChoice {
    /// Soft string.
    Soft,
    /// Stiff string.
    Stiff,
    /// Spline stiff string: continuous contact with bending shear (seed 001).
    SplineStiff,
    /// All three.
    All,
}

/// The stiff string's solution route.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StiffRoute {
    /// Newton on the banded system.
    Direct,
    /// Damped dynamics, generalised-α, until the kinetic energy is below 10⁻⁸ J.
    TimeIntegration,
}

/// `broomstick` arguments.
#[derive(Debug, Args)]
pub struct BroomstickArgs {
    /// The case.
    #[command(flatten)]
    pub source: CaseSource,
    /// Measured points CSV to overlay (depth_ft, hookload_klbf, torque_kft.lbf, operation).
    #[arg(long)]
    pub measured: Option<PathBuf>,
    /// Worker threads, 1 to 1024 (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=1024))]
    pub threads: Option<u16>,
    /// Which model: the soft string (default) or the stiff string (each
    /// depth's first friction pair started from the last depth's solution,
    /// in runs of eight depths whose first is solved cold; each further
    /// pair started from the last pair's solution on the same beam; a solve
    /// that does not converge from its start tried again cold; slow: a
    /// fraction of a second to seconds a solve on a long string).
    #[arg(long, value_enum, default_value_t = BroomstickModel::Soft)]
    pub model: BroomstickModel,
    /// Output options.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The model of `broomstick`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BroomstickModel {
    /// Soft string.
    Soft,
    /// Stiff string.
    Stiff,
}
