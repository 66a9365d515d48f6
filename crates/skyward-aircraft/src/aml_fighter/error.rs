//! Lookups that leave the data's envelope (issue 11 item 6): the error names the table, the
//! argument and its value with the table's range, in the file's units.

/// Argument of an AML table lookup, with the unit used in messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableArgument {
    /// Altitude (tables in ft; message in ft).
    AltitudeFt,
    /// Mach number.
    Mach,
    /// Lift coefficient.
    LiftCoefficient,
}

impl TableArgument {
    /// Name as used in messages: `altitude`, `Mach`, `C_L`.
    pub fn name(self) -> &'static str {
        match self {
            Self::AltitudeFt => "altitude",
            Self::Mach => "Mach",
            Self::LiftCoefficient => "C_L",
        }
    }

    /// Unit suffix in messages (`" ft"` or empty).
    pub fn unit(self) -> &'static str {
        match self {
            Self::AltitudeFt => " ft",
            Self::Mach | Self::LiftCoefficient => "",
        }
    }
}

/// A lookup in an AML fighter table outside its grid (with `grids.out_of_range = "error"`),
/// or with an argument AERF4 refuses (negative Mach or altitude, legacy error exit 4), or not
/// finite.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{aircraft}: {} {value}{} is outside table '{table}' ({min}…{max}{})",
    argument.name(), argument.unit(), argument.unit()
)]
pub struct AmlTableError {
    /// Aircraft identifier (`reference.id`).
    pub aircraft: String,
    /// The table's field in the aircraft file, e.g. `load_factor.max_g`.
    pub table: &'static str,
    /// Which argument left the grid.
    pub argument: TableArgument,
    /// Its value, in the file's units (ft for altitude).
    pub value: f64,
    /// First breakpoint of the grid, file units.
    pub min: f64,
    /// Last breakpoint of the grid, file units.
    pub max: f64,
}
