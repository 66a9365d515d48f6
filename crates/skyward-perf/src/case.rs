//! The three Cases of seed 001 (spec perf-tvc §10) and the constraints that limit a quantity
//! (spec §8), reported by name.

/// Which equations a quantity is computed with (spec §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// Case 1, the traditional equations (44)–(46), (76)–(80): α and the thrust angle ignored,
    /// T = F_N along the flight path, L = nW.
    Traditional,
    /// Case 2, the complete equations (20)–(26) without vectoring: δN = 0, the thrust still
    /// inclined by τ + α.
    Complete,
    /// Case 3, the complete equations at the optimum nozzle angle δN* for the quantity.
    Vectored,
}

impl Case {
    /// The seed's number of the Case (1, 2, 3).
    pub fn number(self) -> u8 {
        match self {
            Self::Traditional => 1,
            Self::Complete => 2,
            Self::Vectored => 3,
        }
    }

    /// The Case of number 1, 2 or 3.
    pub fn from_number(number: u8) -> Option<Self> {
        match number {
            1 => Some(Self::Traditional),
            2 => Some(Self::Complete),
            3 => Some(Self::Vectored),
            _ => None,
        }
    }
}

/// A constraint that limits a performance quantity (spec §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Constraint {
    /// The quantity is where thrust balances drag (a sustained quantity not capped by a limit).
    Thrust,
    /// The wing's C_Lmax (aerodynamic lift coefficient).
    ClMax,
    /// The structural load factor n_max.
    LoadFactor,
    /// The dynamic-pressure limit q_max.
    DynamicPressure,
    /// The Mach limit.
    Mach,
    /// The nozzle-deflection bound (hardware ±20°, or the unconstrained search range).
    Nozzle,
}

impl Constraint {
    /// The name used in reports and JSON (`limited_by`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Thrust => "thrust",
            Self::ClMax => "cl_max",
            Self::LoadFactor => "load_factor",
            Self::DynamicPressure => "dynamic_pressure",
            Self::Mach => "mach",
            Self::Nozzle => "nozzle",
        }
    }
}

impl core::fmt::Display for Constraint {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}
