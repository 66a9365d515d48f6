//! The two deflection schedules of the AML aircraft model, in SI: SBDEF, the permissible
//! speed-brake fraction (spec aml-combat §4.18), and SLAPDF, the slat/flap fraction (§4.19).
//! Both are functions of Mach and altitude returning a fraction of full deflection in [0, 1].

use skyward_core::table::{OutOfRange, Table1D};
use skyward_core::units::M_PER_FT;
use skyward_core::TableError;

use super::file::{BoundaryLine, SlatSection, SpeedBrakeSection};

/// Altitude where the SBDEF lines change slope: 30,000 ft (seed, §4.18), m.
pub const SBDEF_PIVOT_ALTITUDE_M: f64 = 30_000.0 * M_PER_FT;

/// One SBDEF boundary line in SI: `M = m_pivot + slope·(H − 9144 m)` with the slope per metre
/// above or below the pivot altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachLine {
    /// Mach number at the pivot altitude (30,000 ft).
    pub mach_at_pivot: f64,
    /// Slope above the pivot, per m.
    pub slope_above_per_m: f64,
    /// Slope below the pivot, per m.
    pub slope_below_per_m: f64,
}

impl MachLine {
    fn from_file(line: &BoundaryLine) -> Self {
        Self {
            mach_at_pivot: line.m30,
            slope_above_per_m: line.slope_hi_per_ft / M_PER_FT,
            slope_below_per_m: line.slope_lo_per_ft / M_PER_FT,
        }
    }

    /// Mach number on the line at `altitude_m`.
    #[inline]
    pub fn mach_at(&self, altitude_m: f64) -> f64 {
        let dh = altitude_m - SBDEF_PIVOT_ALTITUDE_M;
        let slope = if dh > 0.0 {
            self.slope_above_per_m
        } else {
            self.slope_below_per_m
        };
        self.mach_at_pivot + slope * dh
    }
}

/// SBDEF (spec §4.18, `[DESIGN PROPOSAL]` for the missing Figure 5): fraction 1 at or below
/// the M_m line, linear to `fraction_at_mc` on the M_c line, linear to 0 on the M_0 line,
/// 0 at or above M_0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedBrakeSchedule {
    /// No deflection at or above this line (M_0).
    pub zero: MachLine,
    /// Full deflection at or below this line (M_m).
    pub full: MachLine,
    /// Slope change (M_c).
    pub change: MachLine,
    /// Fraction on the M_c line.
    pub fraction_at_change: f64,
}

impl SpeedBrakeSchedule {
    /// From the file's `[speed_brake]` lines.
    pub fn from_file(s: &SpeedBrakeSection) -> Self {
        Self {
            zero: MachLine::from_file(&s.m0),
            full: MachLine::from_file(&s.mm),
            change: MachLine::from_file(&s.mc),
            fraction_at_change: s.fraction_at_mc,
        }
    }

    /// Permissible speed-brake fraction at `mach`, `altitude_m` (SBDEF), in [0, 1].
    #[doc(alias = "SBDEF")]
    #[inline]
    pub fn fraction(&self, mach: f64, altitude_m: f64) -> f64 {
        let m_full = self.full.mach_at(altitude_m);
        let m_zero = self.zero.mach_at(altitude_m);
        if mach <= m_full {
            return 1.0;
        }
        if mach >= m_zero {
            return 0.0;
        }
        let m_change = self.change.mach_at(altitude_m);
        let fc = self.fraction_at_change;
        if mach <= m_change {
            1.0 + (fc - 1.0) * (mach - m_full) / (m_change - m_full)
        } else {
            fc * (m_zero - mach) / (m_zero - m_change)
        }
    }
}

/// SLAPDF (spec §4.19, `[DESIGN PROPOSAL]` for the missing Figure 6): the full- and
/// zero-deflection boundaries M_full(H), M_zero(H) as piecewise-linear curves (held constant
/// beyond their end points); fraction 0 at or above M_zero, 1 at or below M_full, linear in
/// Mach between.
#[derive(Debug, Clone, PartialEq)]
pub struct SlatSchedule {
    /// M_full(H), altitude axis in m.
    pub full: Table1D,
    /// M_zero(H), altitude axis in m.
    pub zero: Table1D,
}

impl SlatSchedule {
    /// From the file's `[slats]` points (ft → m).
    ///
    /// # Errors
    /// A boundary with fewer than two points or altitudes not increasing (validated before).
    pub fn from_file(s: &SlatSection) -> Result<Self, TableError> {
        let curve = |pts: &[[f64; 2]]| {
            Table1D::new(
                pts.iter().map(|p| p[0] * M_PER_FT).collect(),
                pts.iter().map(|p| p[1]).collect(),
                OutOfRange::Clamp,
            )
        };
        Ok(Self {
            full: curve(&s.full_boundary)?,
            zero: curve(&s.zero_boundary)?,
        })
    }

    /// Slat/flap fraction at `mach`, `altitude_m` (SLAPDF), in [0, 1]. An aircraft without
    /// slats (both boundaries at Mach 0) always gives 0.
    #[doc(alias = "SLAPDF")]
    #[inline]
    pub fn fraction(&self, mach: f64, altitude_m: f64) -> f64 {
        // Clamped curves with finite points never fail for a finite altitude.
        let m_zero = self.zero.eval(altitude_m).unwrap_or(0.0);
        if mach >= m_zero {
            return 0.0;
        }
        let m_full = self.full.eval(altitude_m).unwrap_or(0.0);
        if mach <= m_full {
            return 1.0;
        }
        (m_zero - mach) / (m_zero - m_full)
    }
}
