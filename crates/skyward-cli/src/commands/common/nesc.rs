//! NESC check-case output shared by `nesc run`, `nesc check` and `demo`: the CSV columns in
//! NASA's names and units (spec nesc-checkcases §2) and the NASA-style difference plots.

use std::path::{Path, PathBuf};

use skyward_core::units::{
    m_to_ft, KG_M3_PER_SLUG_FT3, M_PER_FT, N_PER_LBF, PA_PER_PSF, S_PER_MIN,
};
use skyward_sim::EarthOutputs;
use skyward_studies::nesc::Differences;

use crate::error::CliError;
use crate::writers::{write_svg, Columns, Figure, LineChart, SeriesStyle};

fn ft_s(m_s: f64) -> f64 {
    m_s / M_PER_FT
}

/// The columns of `nesc run --csv` (and the final state of `--json`): `time`, the twelve
/// compared variables, then the recommended extras, in NASA's names and units.
pub const NESC_COLUMNS: Columns<EarthOutputs> = &[
    ("time", |o| o.t_s),
    ("altitudeMsl_ft", |o| m_to_ft(o.geodetic.altitude_m)),
    ("latitude_deg", |o| o.geodetic.latitude_rad.to_degrees()),
    ("longitude_deg", |o| o.geodetic.longitude_rad.to_degrees()),
    ("feVelocity_ft_s_X", |o| ft_s(o.velocity_ned_m_s.x)),
    ("feVelocity_ft_s_Y", |o| ft_s(o.velocity_ned_m_s.y)),
    ("feVelocity_ft_s_Z", |o| ft_s(o.velocity_ned_m_s.z)),
    ("eulerAngle_deg_Yaw", |o| o.euler.yaw_rad.to_degrees()),
    ("eulerAngle_deg_Pitch", |o| o.euler.pitch_rad.to_degrees()),
    ("eulerAngle_deg_Roll", |o| o.euler.roll_rad.to_degrees()),
    ("bodyAngularRateWrtEi_deg_s_Roll", |o| {
        o.omega_body_eci_rad_s.x.to_degrees()
    }),
    ("bodyAngularRateWrtEi_deg_s_Pitch", |o| {
        o.omega_body_eci_rad_s.y.to_degrees()
    }),
    ("bodyAngularRateWrtEi_deg_s_Yaw", |o| {
        o.omega_body_eci_rad_s.z.to_degrees()
    }),
    ("eiPosition_ft_X", |o| m_to_ft(o.position_eci_m.x)),
    ("eiPosition_ft_Y", |o| m_to_ft(o.position_eci_m.y)),
    ("eiPosition_ft_Z", |o| m_to_ft(o.position_eci_m.z)),
    ("gePosition_ft_X", |o| m_to_ft(o.position_ecef_m.x)),
    ("gePosition_ft_Y", |o| m_to_ft(o.position_ecef_m.y)),
    ("gePosition_ft_Z", |o| m_to_ft(o.position_ecef_m.z)),
    ("eiVelocity_ft_s_X", |o| ft_s(o.velocity_eci_m_s.x)),
    ("eiVelocity_ft_s_Y", |o| ft_s(o.velocity_eci_m_s.y)),
    ("eiVelocity_ft_s_Z", |o| ft_s(o.velocity_eci_m_s.z)),
    ("localGravity_ft_s2", |o| ft_s(o.gravity_m_s2)),
    ("altitudeRateWrtMsl_ft_min", |o| {
        ft_s(o.altitude_rate_m_s) * S_PER_MIN
    }),
    ("speedOfSound_ft_s", |o| ft_s(o.air.speed_of_sound_m_s)),
    ("airDensity_slug_ft3", |o| {
        o.air.density_kg_m3 / KG_M3_PER_SLUG_FT3
    }),
    ("ambientPressure_lbf_ft2", |o| {
        o.air.pressure_pa / PA_PER_PSF
    }),
    ("ambientTemperature_dgR", |o| o.air.temperature_k * 1.8),
    ("aero_bodyForce_lbf_X", |o| {
        o.aero_force_body_n.x / N_PER_LBF
    }),
    ("aero_bodyForce_lbf_Y", |o| {
        o.aero_force_body_n.y / N_PER_LBF
    }),
    ("aero_bodyForce_lbf_Z", |o| {
        o.aero_force_body_n.z / N_PER_LBF
    }),
    ("aero_bodyMoment_ftlbf_L", |o| {
        o.moment_body_n_m.x / (N_PER_LBF * M_PER_FT)
    }),
    ("aero_bodyMoment_ftlbf_M", |o| {
        o.moment_body_n_m.y / (N_PER_LBF * M_PER_FT)
    }),
    ("aero_bodyMoment_ftlbf_N", |o| {
        o.moment_body_n_m.z / (N_PER_LBF * M_PER_FT)
    }),
    ("mach", |o| o.flow.mach),
    ("dynamicPressure_lbf_ft2", |o| o.flow.qbar_pa / PA_PER_PSF),
    ("trueAirspeed_nmi_h", |o| {
        skyward_core::units::m_s_to_kt(o.flow.tas_m_s)
    }),
];

/// Writes one difference plot: ours and each tool minus the tools' mean (NASA's difference
/// plots, spec §7.1), to `dir/case-NN-<column>.svg`; returns the figure for an index.
pub fn write_difference_plot(
    dir: &Path,
    case: u32,
    d: &Differences,
) -> Result<(PathBuf, Figure), CliError> {
    let file = format!("case-{case:02}-{}.svg", d.column);
    let mut chart = LineChart::new(
        &format!("Case {case}: {} minus the tools' mean", d.column),
        "time (s)",
        &format!("difference ({})", d.unit),
    );
    for (i, (sim, series)) in d.tools.iter().enumerate() {
        let pts = d.t_s.iter().copied().zip(series.iter().copied()).collect();
        chart = chart.with_series(
            &format!("sim {sim:02}"),
            pts,
            SeriesStyle::Dashed { color: i + 1 },
        );
    }
    let ours = d.t_s.iter().copied().zip(d.ours.iter().copied()).collect();
    chart = chart.with_series("Skyward", ours, SeriesStyle::Solid { color: 0 });
    let path = dir.join(&file);
    write_svg(&chart, &path)?;
    Ok((
        path,
        Figure {
            file,
            caption: format!("Case {case}, {} ({})", d.column, d.unit),
            explanation: format!(
                "Each tool's {} minus the mean of the tools that report it, every 0.1 s, \
                 and Skyward's (solid) the same way: where the solid line sits inside the \
                 dashed family, Skyward agrees with NASA's tools as closely as they agree with \
                 each other. Angles are wrapped differences.",
                d.column
            ),
        },
    ))
}
