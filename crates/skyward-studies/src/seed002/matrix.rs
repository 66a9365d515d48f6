//! The standard initial geometries for a pair of aircraft (issue 11 item 4, `combat matrix`):
//! offensive, defensive, neutral and head-on, each at two energies, flown with the tactics'
//! nominal values (randomisation off, so each cell is one deterministic engagement).
//!
//! Aircraft A is the attacker, at the origin heading north; B is placed relative to it:
//!
//! | geometry | B relative to A | headings A / B |
//! |---|---|---|
//! | offensive | 6,000 ft ahead | 0° / 0° |
//! | defensive | 6,000 ft behind | 0° / 0° |
//! | neutral | 9,000 ft abeam (right) | 0° / 0° |
//! | head-on | 30,000 ft ahead, 3,000 ft right | 0° / 180° |
//!
//! Energies: low = 15,000 ft at Mach 0.6, high = 25,000 ft at Mach 0.9 (both aircraft).
//! These are Skyward's choices (the report defines no standard set).

use std::path::Path;

use serde::Serialize;

use super::error::EngagementError;
use super::file::{
    AtmosphereSection, EngagementFile, InitialSection, RunSection, SideSection, SpeedSection,
};
use super::run::run_engagement;
use super::setup::EngagementSetup;
use crate::sink::RunEnd;

/// One standard geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Geometry {
    /// B ahead of A.
    Offensive,
    /// B behind A.
    Defensive,
    /// Line abreast.
    Neutral,
    /// Opposite headings, offset.
    HeadOn,
}

impl Geometry {
    /// All four, in table order.
    pub const ALL: [Geometry; 4] = [
        Geometry::Offensive,
        Geometry::Defensive,
        Geometry::Neutral,
        Geometry::HeadOn,
    ];

    /// Name as printed.
    pub fn name(self) -> &'static str {
        match self {
            Geometry::Offensive => "offensive",
            Geometry::Defensive => "defensive",
            Geometry::Neutral => "neutral",
            Geometry::HeadOn => "head-on",
        }
    }

    /// B's position (x north, y east, ft) and heading (deg) relative to A at the origin
    /// heading north.
    pub fn placement(self) -> (f64, f64, f64) {
        match self {
            Geometry::Offensive => (6000.0, 0.0, 0.0),
            Geometry::Defensive => (-6000.0, 0.0, 0.0),
            Geometry::Neutral => (0.0, 9000.0, 0.0),
            Geometry::HeadOn => (30000.0, 3000.0, 180.0),
        }
    }
}

/// One of the two energies: altitude, ft, and Mach of both aircraft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Energy {
    /// Name as printed.
    pub name: &'static str,
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// Mach.
    pub mach: f64,
}

/// The two energies of the matrix.
pub const ENERGIES: [Energy; 2] = [
    Energy {
        name: "low",
        altitude_ft: 15_000.0,
        mach: 0.6,
    },
    Energy {
        name: "high",
        altitude_ft: 25_000.0,
        mach: 0.9,
    },
];

/// Duration of each matrix engagement, s.
pub const MATRIX_DURATION_S: f64 = 120.0;

/// The outcome of one cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatrixCell {
    /// Geometry.
    pub geometry: Geometry,
    /// Energy name.
    pub energy: &'static str,
    /// Simulated duration, s (less than 120 s when the run stopped early).
    pub duration_s: f64,
    /// A's offensive time, s.
    pub a_offensive_time_s: f64,
    /// B's offensive time, s.
    pub b_offensive_time_s: f64,
    /// A's share of the offensive time, `A / (A + B)` (`None` when neither was offensive).
    pub a_offensive_share: Option<f64>,
    /// A's first time inside a weapon envelope, s.
    pub a_first_weapon_time_s: Option<f64>,
    /// B's first time inside a weapon envelope, s.
    pub b_first_weapon_time_s: Option<f64>,
    /// Why the run stopped early (an aircraft left its data's envelope), if it did.
    pub stopped: Option<String>,
}

/// The engagement file of one cell (both aircraft at `weight_lb`).
pub fn cell_file(
    a: &str,
    b: &str,
    weight_lb: [f64; 2],
    geometry: Geometry,
    energy: &Energy,
) -> EngagementFile {
    let (x, y, heading) = geometry.placement();
    let side =
        |aircraft: &str, weight_lb: f64, x_ft: f64, y_ft: f64, heading_deg: f64| SideSection {
            aircraft: aircraft.to_owned(),
            aircraft_data: None,
            weight_lb,
            blackout_model: false,
            initial: InitialSection {
                x_ft,
                y_ft,
                altitude_ft: energy.altitude_ft,
                speed: SpeedSection {
                    mach: Some(energy.mach),
                    ..SpeedSection::default()
                },
                heading_deg,
                pitch_deg: 0.0,
                bank_deg: 0.0,
            },
            tactics: Default::default(),
            questions: Default::default(),
            recovery: Default::default(),
        };
    EngagementFile {
        title: format!("{a} vs {b}, {}, {} energy", geometry.name(), energy.name),
        seed: 0,
        randomize: false,
        atmosphere: AtmosphereSection::default(),
        run: RunSection::ending_at(MATRIX_DURATION_S),
        attacker: side(a, weight_lb[0], 0.0, 0.0, 0.0),
        target: side(b, weight_lb[1], x, y, heading),
    }
}

/// The matrix of `a` against `b` (bundled stems or paths relative to `dir`), at `weight_lb`.
///
/// # Errors
/// An aircraft that does not load (bad input).
pub fn run_matrix(
    a: &str,
    b: &str,
    weight_lb: [f64; 2],
    dir: &Path,
) -> Result<Vec<MatrixCell>, EngagementError> {
    let mut cells = Vec::new();
    for energy in &ENERGIES {
        for geometry in Geometry::ALL {
            let file = cell_file(a, b, weight_lb, geometry, energy);
            let setup = EngagementSetup::new(&file, dir)?;
            let run = run_engagement(
                &setup,
                &mut <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0),
                (),
                (),
            );
            let s = &run.summary;
            let (ta, tb) = (s.attacker.offensive_time_s, s.target.offensive_time_s);
            cells.push(MatrixCell {
                geometry,
                energy: energy.name,
                duration_s: s.duration_s,
                a_offensive_time_s: ta,
                b_offensive_time_s: tb,
                a_offensive_share: (ta + tb > 0.0).then(|| ta / (ta + tb)),
                a_first_weapon_time_s: s.attacker.first_weapon_time_s,
                b_first_weapon_time_s: s.target.first_weapon_time_s,
                stopped: match run.outcome {
                    Ok(RunEnd::Completed) => None,
                    Ok(RunEnd::Stopped { t_s }) => Some(format!("stopped at t = {t_s} s")),
                    Err(e) => Some(e.to_string()),
                },
            });
        }
    }
    Ok(cells)
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::Validate;

    #[test]
    fn cell_files_are_valid_and_place_b_as_the_table_says() {
        let f = cell_file(
            "generic-fighter",
            "f4e",
            [40870.0, 40870.0],
            Geometry::HeadOn,
            &ENERGIES[1],
        );
        let mut r = skyward_data::ValidationReport::new();
        f.validate(&mut r);
        assert!(r.is_empty(), "{r:?}");
        assert_eq!(
            (f.target.initial.x_ft, f.target.initial.heading_deg),
            (30000.0, 180.0)
        );
        assert_eq!(f.attacker.initial.speed.mach, Some(0.9));
        assert_eq!(f.run.dt_s, 0.0625);
        assert!(!f.randomize);
    }

    #[test]
    fn a_generic_fighter_starting_behind_its_twin_is_offensive_and_the_mirror_is_defensive() {
        let cells = run_matrix(
            "generic-fighter",
            "generic-fighter",
            [40870.0; 2],
            Path::new("."),
        )
        .unwrap();
        assert_eq!(cells.len(), 8);
        let share = |g, e| {
            cells
                .iter()
                .find(|c| c.geometry == g && c.energy == e)
                .unwrap()
                .clone()
        };
        for e in ["low", "high"] {
            let off = share(Geometry::Offensive, e);
            let def = share(Geometry::Defensive, e);
            // Identical aircraft: the defensive cell is the offensive one mirrored.
            assert_eq!(off.a_offensive_time_s, def.b_offensive_time_s, "{e}");
            assert_eq!(off.b_offensive_time_s, def.a_offensive_time_s, "{e}");
            assert!(
                off.a_offensive_time_s > off.b_offensive_time_s,
                "{e}: {off:?}"
            );
        }
    }
}
