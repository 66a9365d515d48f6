//! The pass rule of spec nesc-checkcases §7.4: for each case and each of the twelve compared
//! variables, the reference envelope of the core tools (sims 04, 05, 06) widened by the margin
//! m = max(S_core, F) — S_core the core tools' own spread over the case, F the variable's
//! floor — must contain our value at every 0.1-s grid time. The worst excursion outside the
//! envelope is reported as a fraction of the margin (0 = inside the core envelope, 1 = at the
//! edge of the bar, > 1 = fail). Angles are compared as differences to our value wrapped to
//! (−180°, 180°]. The all-tools envelope (m = max(S_all, F)) is reported for information.

use skyward_core::units::M_PER_FT;
use skyward_sim::EarthOutputs;

use crate::nesc::reference::ToolRun;

/// The core tools (spec §7.2).
pub const CORE_SIMS: [u32; 3] = [4, 5, 6];

/// One compared variable: NASA column name, unit, floor F (spec §7.4), whether it is an angle,
/// and its value from our outputs in the column's unit.
#[derive(Debug, Clone, Copy)]
pub struct Compared {
    /// NASA column name.
    pub column: &'static str,
    /// Unit of the column.
    pub unit: &'static str,
    /// Floor F of the margin, in `unit`.
    pub floor: f64,
    /// Compared on the circle (degrees).
    pub angle: bool,
    /// Our value in `unit`.
    pub value: fn(&EarthOutputs) -> f64,
}

fn ft(m: f64) -> f64 {
    m / M_PER_FT
}

/// The twelve variables of spec §2, in NASA's names and units, with their floors.
pub const COMPARED: [Compared; 12] = [
    Compared {
        column: "altitudeMsl_ft",
        unit: "ft",
        floor: 0.1,
        angle: false,
        value: |o| ft(o.geodetic.altitude_m),
    },
    Compared {
        column: "latitude_deg",
        unit: "deg",
        floor: 3e-7,
        angle: true,
        value: |o| o.geodetic.latitude_rad.to_degrees(),
    },
    Compared {
        column: "longitude_deg",
        unit: "deg",
        floor: 3e-7,
        angle: true,
        value: |o| o.geodetic.longitude_rad.to_degrees(),
    },
    Compared {
        column: "feVelocity_ft_s_X",
        unit: "ft/s",
        floor: 0.01,
        angle: false,
        value: |o| ft(o.velocity_ned_m_s.x),
    },
    Compared {
        column: "feVelocity_ft_s_Y",
        unit: "ft/s",
        floor: 0.01,
        angle: false,
        value: |o| ft(o.velocity_ned_m_s.y),
    },
    Compared {
        column: "feVelocity_ft_s_Z",
        unit: "ft/s",
        floor: 0.01,
        angle: false,
        value: |o| ft(o.velocity_ned_m_s.z),
    },
    Compared {
        column: "eulerAngle_deg_Yaw",
        unit: "deg",
        floor: 0.01,
        angle: true,
        value: |o| o.euler.yaw_rad.to_degrees(),
    },
    Compared {
        column: "eulerAngle_deg_Pitch",
        unit: "deg",
        floor: 0.01,
        angle: true,
        value: |o| o.euler.pitch_rad.to_degrees(),
    },
    Compared {
        column: "eulerAngle_deg_Roll",
        unit: "deg",
        floor: 0.01,
        angle: true,
        value: |o| o.euler.roll_rad.to_degrees(),
    },
    Compared {
        column: "bodyAngularRateWrtEi_deg_s_Roll",
        unit: "deg/s",
        floor: 0.001,
        angle: false,
        value: |o| o.omega_body_eci_rad_s.x.to_degrees(),
    },
    Compared {
        column: "bodyAngularRateWrtEi_deg_s_Pitch",
        unit: "deg/s",
        floor: 0.001,
        angle: false,
        value: |o| o.omega_body_eci_rad_s.y.to_degrees(),
    },
    Compared {
        column: "bodyAngularRateWrtEi_deg_s_Yaw",
        unit: "deg/s",
        floor: 0.001,
        angle: false,
        value: |o| o.omega_body_eci_rad_s.z.to_degrees(),
    },
];

/// `d` wrapped to (−180, 180] degrees.
pub fn wrap_deg(d: f64) -> f64 {
    let w = (d + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 {
        180.0
    } else {
        w
    }
}

/// The result for one variable of one case.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct VariableCheck {
    /// NASA column name.
    pub column: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Core tools' spread S_core over the case, in `unit`.
    pub s_core: f64,
    /// Margin m = max(S_core, F), in `unit`.
    pub margin: f64,
    /// Worst excursion outside the core envelope as a fraction of the margin (pass ≤ 1).
    pub worst_fraction: f64,
    /// Time of the worst excursion, s.
    pub worst_t_s: f64,
    /// Worst excursion outside the all-tools envelope as a fraction of max(S_all, F).
    pub worst_fraction_all: f64,
    /// Grid times compared.
    pub samples: usize,
    /// Passed §7.4.
    pub pass: bool,
}

/// The result for one case.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CaseCheck {
    /// NESC case number.
    pub case: u32,
    /// Tools present (sim numbers).
    pub sims: Vec<u32>,
    /// One entry per compared variable.
    pub variables: Vec<VariableCheck>,
    /// Every variable passed.
    pub pass: bool,
}

impl CaseCheck {
    /// The variable with the largest fraction of its margin.
    pub fn worst(&self) -> Option<&VariableCheck> {
        self.variables
            .iter()
            .max_by(|a, b| a.worst_fraction.total_cmp(&b.worst_fraction))
    }
}

/// Differences to our value at grid index k for every tool that has the column there.
fn diffs(runs: &[&ToolRun], col: &[Option<usize>], k: usize, ours: f64, angle: bool) -> Vec<f64> {
    let mut out = Vec::with_capacity(runs.len());
    for (r, c) in runs.iter().zip(col) {
        let Some(c) = c else { continue };
        if let Some((_, row)) = r.rows.iter().find(|(kk, _)| *kk == k) {
            let d = row[*c] - ours;
            out.push(if angle { wrap_deg(d) } else { d });
        }
    }
    out
}

/// Checks our samples (one per grid time k·0.1 s, index k) against the tools of one case.
pub fn check_case(case: u32, ours: &[(usize, EarthOutputs)], runs: &[ToolRun]) -> CaseCheck {
    let core: Vec<&ToolRun> = runs.iter().filter(|r| CORE_SIMS.contains(&r.sim)).collect();
    let all: Vec<&ToolRun> = runs.iter().collect();
    let mut variables = Vec::new();
    for v in &COMPARED {
        let core_col: Vec<Option<usize>> = core.iter().map(|r| r.column(v.column)).collect();
        let all_col: Vec<Option<usize>> = all.iter().map(|r| r.column(v.column)).collect();
        // Spreads: max over t of (max − min) of the differences (angles on the circle).
        let (mut s_core, mut s_all) = (0.0f64, 0.0f64);
        let mut per_k = Vec::with_capacity(ours.len());
        for (k, o) in ours {
            let y = (v.value)(o);
            let dc = diffs(&core, &core_col, *k, y, v.angle);
            let da = diffs(&all, &all_col, *k, y, v.angle);
            let span = |d: &[f64]| {
                d.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                    - d.iter().copied().fold(f64::INFINITY, f64::min)
            };
            if dc.len() >= 2 {
                s_core = s_core.max(span(&dc));
            }
            if da.len() >= 2 {
                s_all = s_all.max(span(&da));
            }
            per_k.push((*k, dc, da));
        }
        let margin = s_core.max(v.floor);
        let margin_all = s_all.max(v.floor);
        // Excursion: how far 0 (our value) lies outside [min d, max d].
        let excursion = |d: &[f64]| {
            if d.is_empty() {
                return 0.0;
            }
            let lo = d.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = d.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (lo.max(0.0)).max(-hi.min(0.0))
        };
        let (mut worst, mut worst_t, mut worst_all, mut samples) = (0.0f64, 0.0, 0.0f64, 0);
        for (k, dc, da) in &per_k {
            if dc.is_empty() {
                continue;
            }
            samples += 1;
            let f = excursion(dc) / margin;
            if f > worst || samples == 1 {
                if f > worst {
                    worst_t = *k as f64 * crate::nesc::reference::GRID_S;
                }
                worst = worst.max(f);
            }
            worst_all = worst_all.max(excursion(da) / margin_all);
        }
        variables.push(VariableCheck {
            column: v.column,
            unit: v.unit,
            s_core,
            margin,
            worst_fraction: worst,
            worst_t_s: worst_t,
            worst_fraction_all: worst_all,
            samples,
            pass: worst <= 1.0 && samples > 0,
        });
    }
    CaseCheck {
        case,
        sims: runs.iter().map(|r| r.sim).collect(),
        pass: variables.iter().all(|v| v.pass),
        variables,
    }
}

/// NASA-style difference series of one variable: each tool's value and ours minus the tools'
/// mean at every grid time (angles wrapped).
#[derive(Debug, Clone, PartialEq)]
pub struct Differences {
    /// NASA column name.
    pub column: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Grid times, s.
    pub t_s: Vec<f64>,
    /// Ours minus the mean.
    pub ours: Vec<f64>,
    /// (sim, that tool minus the mean; NaN where it has no row).
    pub tools: Vec<(u32, Vec<f64>)>,
}

/// Difference series of the twelve variables for one case.
pub fn differences(ours: &[(usize, EarthOutputs)], runs: &[ToolRun]) -> Vec<Differences> {
    let all: Vec<&ToolRun> = runs.iter().collect();
    COMPARED
        .iter()
        .map(|v| {
            let cols: Vec<Option<usize>> = all.iter().map(|r| r.column(v.column)).collect();
            let mut d = Differences {
                column: v.column,
                unit: v.unit,
                t_s: Vec::new(),
                ours: Vec::new(),
                tools: all
                    .iter()
                    .zip(&cols)
                    .filter(|(_, c)| c.is_some())
                    .map(|(r, _)| (r.sim, Vec::new()))
                    .collect(),
            };
            for (k, o) in ours {
                let y = (v.value)(o);
                // Each present tool's difference to ours, then the mean of those.
                let mut per_tool = Vec::new();
                for (r, c) in all.iter().zip(&cols) {
                    let Some(c) = c else { continue };
                    let x = r.rows.iter().find(|(kk, _)| kk == k).map(|(_, row)| {
                        let dd = row[*c] - y;
                        if v.angle {
                            wrap_deg(dd)
                        } else {
                            dd
                        }
                    });
                    per_tool.push(x.unwrap_or(f64::NAN));
                }
                let present: Vec<f64> =
                    per_tool.iter().copied().filter(|x| x.is_finite()).collect();
                if present.is_empty() {
                    continue;
                }
                let mean = present.iter().sum::<f64>() / present.len() as f64;
                d.t_s.push(*k as f64 * crate::nesc::reference::GRID_S);
                d.ours.push(-mean);
                for ((_, series), x) in d.tools.iter_mut().zip(&per_tool) {
                    series.push(x - mean);
                }
            }
            d
        })
        .collect()
}
