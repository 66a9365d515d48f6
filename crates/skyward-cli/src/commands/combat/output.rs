//! What `combat run` writes while the engagement flies: the CSV columns of a sample, the ACMI
//! replay stream (with weapon-envelope entry events) and the printout writer.

use std::ops::ControlFlow;
use std::path::Path;

use skyward_core::units::M_PER_FT;
use skyward_studies::seed002::printouts::{
    aircraft_data_text, tactical_situation_text, trial_table_text,
};
use skyward_studies::seed002::{EngagementSample, Printout};
use skyward_studies::sink::Sink;

use crate::error::CliError;
use crate::output::Stdout;
use crate::writers::acmi::{AcmiHeader, AcmiObject, AcmiState, AcmiWriter};
use crate::writers::Columns;

/// The time-history columns (spec §8.5): time, range, then per aircraft (`a_` attacker, `t_`
/// target) position, velocity, attitude, Mach, load factor, throttle, cell number and value.
pub const COMBAT_COLUMNS: Columns<EngagementSample> = &[
    ("time_s", |s| s.t_s),
    ("range_ft", |s| s.range_m / M_PER_FT),
    ("range_rate_ft_s", |s| s.range_rate_m_s / M_PER_FT),
    ("a_x_ft", |s| s.sides[0].position_m[0] / M_PER_FT),
    ("a_y_ft", |s| s.sides[0].position_m[1] / M_PER_FT),
    ("a_altitude_ft", |s| -s.sides[0].position_m[2] / M_PER_FT),
    ("a_x_dot_ft_s", |s| s.sides[0].velocity_m_s[0] / M_PER_FT),
    ("a_y_dot_ft_s", |s| s.sides[0].velocity_m_s[1] / M_PER_FT),
    ("a_altitude_dot_ft_s", |s| {
        -s.sides[0].velocity_m_s[2] / M_PER_FT
    }),
    ("a_psi_deg", |s| s.sides[0].yaw_rad.to_degrees()),
    ("a_theta_deg", |s| s.sides[0].pitch_rad.to_degrees()),
    ("a_phi_deg", |s| s.sides[0].roll_rad.to_degrees()),
    ("a_mach", |s| s.sides[0].mach),
    ("a_load_factor_g", |s| s.sides[0].load_factor),
    ("a_throttle", |s| f64::from(s.sides[0].throttle)),
    ("a_cell_number", |s| f64::from(s.sides[0].cell_number)),
    ("a_cell_value", |s| s.sides[0].cell_value),
    ("a_offensive_time_s", |s| s.sides[0].offensive_time_s),
    ("t_x_ft", |s| s.sides[1].position_m[0] / M_PER_FT),
    ("t_y_ft", |s| s.sides[1].position_m[1] / M_PER_FT),
    ("t_altitude_ft", |s| -s.sides[1].position_m[2] / M_PER_FT),
    ("t_x_dot_ft_s", |s| s.sides[1].velocity_m_s[0] / M_PER_FT),
    ("t_y_dot_ft_s", |s| s.sides[1].velocity_m_s[1] / M_PER_FT),
    ("t_altitude_dot_ft_s", |s| {
        -s.sides[1].velocity_m_s[2] / M_PER_FT
    }),
    ("t_psi_deg", |s| s.sides[1].yaw_rad.to_degrees()),
    ("t_theta_deg", |s| s.sides[1].pitch_rad.to_degrees()),
    ("t_phi_deg", |s| s.sides[1].roll_rad.to_degrees()),
    ("t_mach", |s| s.sides[1].mach),
    ("t_load_factor_g", |s| s.sides[1].load_factor),
    ("t_throttle", |s| f64::from(s.sides[1].throttle)),
    ("t_cell_number", |s| f64::from(s.sides[1].cell_number)),
    ("t_cell_value", |s| s.sides[1].cell_value),
    ("t_offensive_time_s", |s| s.sides[1].offensive_time_s),
];

/// The two replayed aircraft: attacker blue (id 101), target red (id 102).
pub fn acmi_objects(ids: [&str; 2]) -> Vec<AcmiObject> {
    vec![
        AcmiObject {
            id: 0x101,
            name: format!("{} (attacker)", ids[0]),
            color: "Blue",
            kind: "Air+FixedWing",
            coalition: "Allies",
        },
        AcmiObject {
            id: 0x102,
            name: format!("{} (target)", ids[1]),
            color: "Red",
            kind: "Air+FixedWing",
            coalition: "Enemies",
        },
    ]
}

/// The samples as ACMI frames, with a `Message` event when an aircraft enters or leaves a
/// weapon's envelope or the offensive cone.
pub struct AcmiStream {
    writer: Option<AcmiWriter>,
    previous: Option<[[bool; 4]; 2]>,
    error: Option<CliError>,
}

impl AcmiStream {
    /// A stream to `path` (`None`: nothing written).
    pub fn new(path: Option<&Path>, title: &str, ids: [&str; 2]) -> Result<Self, CliError> {
        let writer = match path {
            Some(p) => Some(AcmiWriter::create(
                p,
                &AcmiHeader {
                    title: title.to_owned(),
                    reference_time: "2000-01-01T00:00:00Z".into(),
                    // NASA Langley, home of the DMS the report's real-time AML flew in.
                    reference_latitude_deg: 37.0829,
                    reference_longitude_deg: -76.3606,
                },
                acmi_objects(ids),
            )?),
            None => None,
        };
        Ok(Self {
            writer,
            previous: None,
            error: None,
        })
    }

    fn write(&mut self, s: &EngagementSample) -> Result<(), CliError> {
        let Some(w) = self.writer.as_mut() else {
            return Ok(());
        };
        let states: Vec<AcmiState> = s
            .sides
            .iter()
            .map(|a| AcmiState {
                north_m: a.position_m[0],
                east_m: a.position_m[1],
                altitude_m: -a.position_m[2],
                roll_deg: a.roll_rad.to_degrees(),
                pitch_deg: a.pitch_rad.to_degrees(),
                yaw_deg: a.yaw_rad.to_degrees(),
            })
            .collect();
        w.frame(s.t_s, &states)?;
        let now: [[bool; 4]; 2] = std::array::from_fn(|i| {
            let a = &s.sides[i];
            [a.offensive, a.weapons[0], a.weapons[1], a.weapons[2]]
        });
        if let Some(before) = self.previous {
            for (i, id) in [0x101u64, 0x102].into_iter().enumerate() {
                for (k, what) in [
                    "offensive cone",
                    "W1 envelope",
                    "W2 envelope",
                    "W3 envelope",
                ]
                .iter()
                .enumerate()
                {
                    if now[i][k] != before[i][k] {
                        let verb = if now[i][k] { "entered" } else { "left" };
                        w.message(id, &format!("{what} {verb}"))?;
                    }
                }
            }
        }
        self.previous = Some(now);
        Ok(())
    }

    /// Flush and close; the first write error.
    pub fn finish(self) -> Result<(), CliError> {
        if let Some(e) = self.error {
            return Err(e);
        }
        if let Some(w) = self.writer {
            w.finish()?;
        }
        Ok(())
    }
}

impl Sink<EngagementSample> for AcmiStream {
    fn sample(&mut self, s: &EngagementSample) -> ControlFlow<()> {
        match self.write(s) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}

/// Two sample sinks fed the same samples (CSV and ACMI).
pub struct Tee<A, B>(pub A, pub B);

impl<S, A: Sink<S>, B: Sink<S>> Sink<S> for Tee<A, B> {
    fn sample(&mut self, s: &S) -> ControlFlow<()> {
        let a = self.0.sample(s);
        let b = self.1.sample(s);
        if a.is_break() || b.is_break() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
    fn stop_requested(&self) -> bool {
        self.0.stop_requested() || self.1.stop_requested()
    }
}

/// `--print`: the printouts on stdout as they come (off: discarded).
pub struct Printer<'a> {
    /// Where to print (`None`: `--print` not given).
    pub out: Option<&'a mut Stdout>,
    /// The aircraft identifiers of the column headers.
    pub ids: [String; 2],
    /// The first write error.
    pub error: Option<CliError>,
}

impl Sink<Printout> for Printer<'_> {
    fn sample(&mut self, p: &Printout) -> ControlFlow<()> {
        let Some(out) = self.out.as_deref_mut() else {
            return ControlFlow::Continue(());
        };
        let ids = [self.ids[0].as_str(), self.ids[1].as_str()];
        let text = match p {
            Printout::Situation {
                t_s,
                aircraft,
                situation,
            } => format!(
                "{}\n{}",
                aircraft_data_text(*t_s, ids, [&aircraft[0], &aircraft[1]]),
                tactical_situation_text(*t_s, ids, situation)
            ),
            Printout::Trials(t) => trial_table_text(t),
        };
        match out.line(&text) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}
