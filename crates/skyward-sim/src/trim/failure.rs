//! Why a trim failed, in typed form: the residual that remains and the control at its limit.

use skyward_core::solve::BoundSide;

/// A trim residual (body axes). The order is the solver's residual slots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrimResidual {
    /// u̇, m/s² (along body x).
    UDot,
    /// ẇ, m/s² (along body z).
    WDot,
    /// q̇, rad/s² (pitch).
    QDot,
    /// v̇, m/s² (along body y).
    VDot,
    /// ṗ, rad/s² (roll).
    PDot,
    /// ṙ, rad/s² (yaw).
    RDot,
}

impl TrimResidual {
    /// The residuals in slot order `[u̇, ẇ, q̇, v̇, ṗ, ṙ]`.
    pub const SLOTS: [Self; 6] = [
        Self::UDot,
        Self::WDot,
        Self::QDot,
        Self::VDot,
        Self::PDot,
        Self::RDot,
    ];

    /// Symbol as printed ("u̇", "ẇ", …).
    pub fn symbol(self) -> &'static str {
        match self {
            Self::UDot => "u̇",
            Self::WDot => "ẇ",
            Self::QDot => "q̇",
            Self::VDot => "v̇",
            Self::PDot => "ṗ",
            Self::RDot => "ṙ",
        }
    }

    /// `true` for a linear acceleration (m/s², solved in g), `false` for an angular one.
    pub fn is_linear(self) -> bool {
        matches!(self, Self::UDot | Self::WDot | Self::VDot)
    }

    /// Unit of [`TrimFailure::residual_value`] for this residual.
    pub fn unit(self) -> &'static str {
        if self.is_linear() {
            "m/s²"
        } else {
            "rad/s²"
        }
    }
}

/// A trim unknown that can sit at a limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrimControl {
    /// Fuselage angle of attack, rad (the model's valid range).
    AngleOfAttack,
    /// Elevator, rad.
    Elevator,
    /// Throttle τ, 0…1.
    Throttle,
    /// Spoiler, rad (0 … blow-down limit).
    Spoiler,
    /// Flight-path angle γ, rad.
    FlightPath,
    /// Aileron, rad.
    Aileron,
    /// Rudder, rad.
    Rudder,
    /// Turn rate (rad/s, bank given) or bank (rad, turn rate given).
    Turn,
}

impl TrimControl {
    /// Name as printed.
    pub fn name(self) -> &'static str {
        match self {
            Self::AngleOfAttack => "angle of attack",
            Self::Elevator => "elevator",
            Self::Throttle => "throttle",
            Self::Spoiler => "spoiler",
            Self::FlightPath => "flight path",
            Self::Aileron => "aileron",
            Self::Rudder => "rudder",
            Self::Turn => "turn",
        }
    }

    /// What the limit on `side` is, in words (with the value's unit where it has one).
    pub fn limit_words(self, side: BoundSide) -> &'static str {
        match (self, side) {
            (Self::Throttle, BoundSide::Upper) => "max thrust",
            (Self::Throttle, BoundSide::Lower) => "idle",
            (Self::Spoiler, BoundSide::Upper) => "blow-down limit, rad",
            (Self::Spoiler, BoundSide::Lower) => "retracted",
            (Self::FlightPath, _) => "rad",
            (_, BoundSide::Upper) => "upper limit, rad",
            (_, BoundSide::Lower) => "lower limit, rad",
        }
    }
}

/// A control held at one of its limits when the trim stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitedControl {
    /// Which control.
    pub control: TrimControl,
    /// Which limit.
    pub side: BoundSide,
    /// Its value (= the limit), in the control's unit (see [`TrimControl`]).
    pub value: f64,
}

/// Why a trim failed: the residual that could not be zeroed and the control at its limit.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimFailure {
    /// The largest remaining residual.
    pub residual: TrimResidual,
    /// Its value, in [`TrimResidual::unit`] (m/s² or rad/s²).
    pub residual_value: f64,
    /// The first unknown (in solver order) that sits at a limit, if any.
    pub limited_control: Option<LimitedControl>,
    /// Altitude of the request, ft.
    pub altitude_ft: f64,
    /// Mach of the request.
    pub mach: f64,
    /// TAS of the request, kt.
    pub tas_kt: f64,
    /// Flight path of the request, deg.
    pub flight_path_deg: f64,
}

impl core::fmt::Display for TrimFailure {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "cannot trim: ")?;
        if let Some(l) = self.limited_control {
            write!(
                f,
                "{} at its limit {:.3} ({}) and ",
                l.control.name(),
                l.value,
                l.control.limit_words(l.side)
            )?;
        }
        write!(
            f,
            "{} residual {:.3} {} remains; the aircraft cannot hold {:.1}° flight path at Mach {:.2} ({:.0} KTAS) and {:.0} ft",
            self.residual.symbol(),
            self.residual_value,
            self.residual.unit(),
            self.flight_path_deg,
            self.mach,
            self.tas_kt,
            self.altitude_ft
        )
    }
}

impl std::error::Error for TrimFailure {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_names_control_limit_and_residual() {
        let f = TrimFailure {
            residual: TrimResidual::UDot,
            residual_value: -0.3125,
            limited_control: Some(LimitedControl {
                control: TrimControl::Throttle,
                side: BoundSide::Upper,
                value: 1.0,
            }),
            altitude_ft: 35_000.0,
            mach: 0.95,
            tas_kt: 547.4,
            flight_path_deg: 0.0,
        };
        assert_eq!(
            f.to_string(),
            "cannot trim: throttle at its limit 1.000 (max thrust) and u̇ residual -0.312 m/s² \
             remains; the aircraft cannot hold 0.0° flight path at Mach 0.95 (547 KTAS) and 35000 ft"
        );
        assert_eq!(TrimResidual::QDot.unit(), "rad/s²");
        assert_eq!(
            TrimControl::Elevator.limit_words(BoundSide::Lower),
            "lower limit, rad"
        );
    }
}
