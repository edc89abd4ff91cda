//! Rig operations as load cases: bit loads and the string's speeds, from
//! which the friction is split by the direction of the sliding velocity.

use crate::error::ModelError;

/// The rig operation a load case represents.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OperationKind {
    /// Tripping out (pickup): string moving up, no rotation.
    TripOut,
    /// Tripping in (slackoff): string moving down, no rotation.
    TripIn,
    /// Rotating off bottom, no axial motion.
    RotateOffBottom,
    /// Rotary drilling: WOB, bit torque, rotation, moving down at the ROP.
    RotaryDrilling,
    /// Sliding (motor) drilling: WOB, no string rotation, moving down at the ROP.
    SlideDrilling,
    /// Reaming: rotating while running in.
    Reaming,
    /// Back-reaming: rotating while pulling out.
    BackReaming,
    /// Static: no motion, so no friction is mobilised (frictionless equilibrium).
    Static,
}

impl OperationKind {
    /// All kinds, in report order.
    pub const ALL: [OperationKind; 8] =
        [Self::TripOut, Self::TripIn, Self::RotateOffBottom, Self::RotaryDrilling, Self::SlideDrilling, Self::Reaming, Self::BackReaming, Self::Static];
    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            Self::TripOut => "trip_out",
            Self::TripIn => "trip_in",
            Self::RotateOffBottom => "rotate_off_bottom",
            Self::RotaryDrilling => "rotary_drilling",
            Self::SlideDrilling => "slide_drilling",
            Self::Reaming => "reaming",
            Self::BackReaming => "back_reaming",
            Self::Static => "static",
        }
    }
    /// Parses a case-file name (also the common aliases pickup, slackoff, rob).
    pub fn parse(s: &str) -> Option<Self> {
        let s = s.trim().to_ascii_lowercase().replace(['-', ' '], "_");
        Self::ALL.into_iter().find(|k| k.name() == s).or(match s.as_str() {
            "pickup" | "pick_up" | "pu" => Some(Self::TripOut),
            "slackoff" | "slack_off" | "so" => Some(Self::TripIn),
            "rob" | "rotating_off_bottom" => Some(Self::RotateOffBottom),
            "drilling" | "rd" => Some(Self::RotaryDrilling),
            "sliding" => Some(Self::SlideDrilling),
            _ => None,
        })
    }
    /// True for operations with the bit on bottom (WOB applies).
    pub fn on_bottom(self) -> bool {
        matches!(self, Self::RotaryDrilling | Self::SlideDrilling)
    }
}

/// One load case: what the bit carries and how the string moves.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCase {
    /// Name shown in reports.
    pub name: String,
    /// The operation.
    pub kind: OperationKind,
    /// Weight on bit, N (compression at the bit; on-bottom operations only).
    pub wob: f64,
    /// Torque at the bit, N·m.
    pub bit_torque: f64,
    /// String rotation, rev/min.
    pub rpm: f64,
    /// Axial speed of the string, m/s, positive moving out of the hole.
    pub axial_speed: f64,
}

impl LoadCase {
    fn new(kind: OperationKind, wob: f64, bit_torque: f64, rpm: f64, axial_speed: f64) -> Self {
        LoadCase { name: kind.name().to_string(), kind, wob, bit_torque, rpm, axial_speed }
    }
    /// Tripping out at `speed` m/s.
    pub fn trip_out(speed: f64) -> Self {
        Self::new(OperationKind::TripOut, 0.0, 0.0, 0.0, speed)
    }
    /// Tripping in at `speed` m/s.
    pub fn trip_in(speed: f64) -> Self {
        Self::new(OperationKind::TripIn, 0.0, 0.0, 0.0, -speed)
    }
    /// Rotating off bottom at `rpm`.
    pub fn rotate_off_bottom(rpm: f64) -> Self {
        Self::new(OperationKind::RotateOffBottom, 0.0, 0.0, rpm, 0.0)
    }
    /// Rotary drilling with `wob` N, `bit_torque` N·m, `rpm` and `rop` m/s.
    pub fn rotary_drilling(wob: f64, bit_torque: f64, rpm: f64, rop: f64) -> Self {
        Self::new(OperationKind::RotaryDrilling, wob, bit_torque, rpm, -rop)
    }
    /// Sliding with `wob` N and `rop` m/s; `bit_torque` is carried by the
    /// motor and reacted by the string (N·m).
    pub fn slide_drilling(wob: f64, bit_torque: f64, rop: f64) -> Self {
        Self::new(OperationKind::SlideDrilling, wob, bit_torque, 0.0, -rop)
    }
    /// Reaming in at `speed` m/s while rotating at `rpm`.
    pub fn reaming(rpm: f64, speed: f64) -> Self {
        Self::new(OperationKind::Reaming, 0.0, 0.0, rpm, -speed)
    }
    /// Back-reaming out at `speed` m/s while rotating at `rpm`.
    pub fn back_reaming(rpm: f64, speed: f64) -> Self {
        Self::new(OperationKind::BackReaming, 0.0, 0.0, rpm, speed)
    }
    /// Static, no motion.
    pub fn static_case() -> Self {
        Self::new(OperationKind::Static, 0.0, 0.0, 0.0, 0.0)
    }
    /// The Coulomb friction split by the sliding velocity of a contact at
    /// radius `contact_radius` (m): (v_a / |v|, r v_t / |v|) with v_t = ω r,
    /// the axial share (signed, positive pulling out) and the torque arm per
    /// unit friction factor and wall force, m. No motion, no friction.
    pub fn friction_split(&self, contact_radius: f64) -> (f64, f64) {
        let v_t = self.rpm * std::f64::consts::TAU / 60.0 * contact_radius;
        let v = self.axial_speed.hypot(v_t);
        if v == 0.0 {
            (0.0, 0.0)
        } else {
            (self.axial_speed / v, v_t / v * contact_radius)
        }
    }

    /// Renamed copy.
    pub fn named(mut self, name: &str) -> Self {
        self.name = name.to_string();
        self
    }

    /// Checks the numbers are finite, WOB and RPM non-negative, and the
    /// motion matches the operation (e.g. tripping out moves up).
    pub fn validate(&self) -> Result<(), ModelError> {
        let item = format!("operation '{}'", self.name);
        for (field, v) in [("WOB", self.wob), ("bit torque", self.bit_torque), ("RPM", self.rpm), ("axial speed", self.axial_speed)] {
            if !v.is_finite() {
                return Err(ModelError::Invalid { item, message: format!("{field} is not a finite number") });
            }
        }
        if self.wob < 0.0 || self.rpm < 0.0 {
            return Err(ModelError::Invalid { item, message: "WOB and RPM must not be negative".into() });
        }
        use OperationKind::*;
        let ok = match self.kind {
            TripOut => self.axial_speed > 0.0 && self.rpm == 0.0,
            BackReaming => self.axial_speed > 0.0 && self.rpm > 0.0,
            TripIn => self.axial_speed < 0.0 && self.rpm == 0.0,
            Reaming => self.axial_speed < 0.0 && self.rpm > 0.0,
            RotateOffBottom => self.axial_speed == 0.0 && self.rpm > 0.0,
            RotaryDrilling => self.axial_speed <= 0.0 && self.rpm > 0.0,
            SlideDrilling => self.axial_speed <= 0.0 && self.rpm == 0.0,
            Static => self.axial_speed == 0.0 && self.rpm == 0.0,
        };
        if !ok {
            return Err(ModelError::Invalid {
                item,
                message: format!(
                    "{} needs {}",
                    self.kind.name(),
                    match self.kind {
                        TripOut => "a positive trip speed and no rotation",
                        BackReaming => "a positive trip speed and rotation",
                        TripIn => "a positive trip speed (running in) and no rotation",
                        Reaming => "a positive trip speed (running in) and rotation",
                        RotateOffBottom => "rotation and no axial motion",
                        RotaryDrilling => "rotation and a non-negative ROP",
                        SlideDrilling => "no rotation and a non-negative ROP",
                        Static => "no motion",
                    }
                ),
            });
        }
        if !self.kind.on_bottom() && self.wob != 0.0 {
            return Err(ModelError::Invalid { item, message: "WOB applies only to drilling operations".into() });
        }
        Ok(())
    }
}
