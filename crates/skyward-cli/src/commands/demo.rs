//! `skyward demo`: a short tour of what is built, on the bundled defaults.

use skyward_atmos::{Airspeeds, AtmosphereModel};
use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};

use std::path::Path;

use skyward_sim::{trim, Environment, JetTransportSim, SimSettings, TransportModel};
use skyward_studies::seed000::closed_loop::scenario::TEST_1A_TOML;
use skyward_studies::seed000::closed_loop::NavScenario;
use skyward_studies::seed000::decel::table_5_1;
use skyward_studies::sink::RunEnd;

use crate::args::DemoArgs;
use crate::commands::common::atmosphere::air_at;
use crate::commands::common::nav_run::{fly_scenario, history_stream, write_plots, NavRunReport};
use crate::commands::common::paths::prepare_output_dir;
use crate::error::{CliError, RunError};
use crate::interrupt::Interrupt;
use crate::output::Stdout;
use crate::writers::{write_index, write_svg, Figure, LegendCorner, LineChart, SeriesStyle};

/// Run `skyward demo`: the atmosphere and airspeed tour, the 707 against the thesis' Table
/// 5-1, and thesis test 1A in closed loop; plots and an `index.html` go to `--out`.
pub fn run(args: &DemoArgs) -> Result<(), CliError> {
    // The output directory is checked before the runs (exit 2 naming --out).
    prepare_output_dir("--out", &args.out)?;
    let mut out = Stdout::new();
    tour(&mut out)?;
    let mut figures = b707_section(&mut out, &args.out)?;
    figures.extend(nav_section(&mut out, &args.out)?);
    let index = write_index(
        &args.out,
        "Skyward demo",
        "Skyward runs the systems of its seed documents on their bundled defaults. Here: the \
         Boeing 707-320B six-degree-of-freedom model of the 1974 MIT thesis against the thesis' \
         deceleration table, and the thesis' time-controlled 4-D descent (test 1A: 35,000 ft, \
         125 nmi out, arrive at 10,000 ft and 250 KIAS at 22+00) flown in closed loop by the \
         controller and a bug-following autopilot.",
        &figures,
    )?;
    out.line("")?;
    out.line(&format!("Plots and index written to {}", index.display()))?;
    out.finish()
}

/// The 707 part: a cruise trim and Table 5-1 beside the thesis, with its chart.
fn b707_section(out: &mut Stdout, dir: &Path) -> Result<Vec<Figure>, CliError> {
    let model = JetTransportSim::b707_320b()?;
    let (env, settings) = (Environment::seed000(), SimSettings::seed000());
    out.line("")?;
    out.line("3. Boeing 707-320B 6-DOF model (seed 000)")?;
    let t = trim(
        &model,
        &env,
        &settings,
        &skyward_sim::models::cruise_request(),
    )?;
    out.line(&format!(
        "   trim at FL350, M 0.78: α {:.2}°, elevator {:.2}°, throttle {:.3}, thrust {:.0} lbf",
        t.alpha_rad.to_degrees(),
        t.elevator_rad.to_degrees(),
        t.throttle_norm,
        skyward_core::units::n_to_lbf(t.thrust_n)
    ))?;
    let rows = table_5_1(&model, &env, &settings, &model.autopilot_gains())?;
    out.line("   Table 5-1 idle deceleration, total time ours / thesis MIT simulator:")?;
    let mut chart = LineChart::new(
        "707-320B level idle deceleration: ours (lines) vs thesis MIT simulator (dots), Table 5-1",
        "true airspeed, kt",
        "cumulative time, s",
    );
    chart.x_reversed = true;
    chart.legend = LegendCorner::UpperLeft;
    for (i, (case, result)) in rows.iter().enumerate() {
        let last = result.times_s.len() - 1;
        out.line(&format!(
            "     {:>6.0} ft  {:>4.0} → {:>3.0} kt: {:>6.1} s / {:>4.0} s ({:+.1} %)",
            case.altitude_ft,
            case.tas_kt[0],
            case.tas_kt[last],
            result.times_s[last],
            case.mit_s[last],
            100.0 * (result.times_s[last] / case.mit_s[last] - 1.0)
        ))?;
        let label = format!("{:.0} ft", case.altitude_ft);
        chart = chart
            .with_series(
                &format!("{label} ours"),
                case.tas_kt
                    .iter()
                    .copied()
                    .zip(result.times_s.iter().copied())
                    .collect(),
                SeriesStyle::Solid { color: i },
            )
            .with_series(
                &format!("{label} thesis"),
                case.tas_kt
                    .iter()
                    .copied()
                    .zip(case.mit_s.iter().copied())
                    .collect(),
                SeriesStyle::Points { color: i },
            );
    }
    write_svg(&chart, &dir.join("table_5_1.svg"))?;
    Ok(vec![Figure {
        file: "table_5_1.svg".into(),
        caption: chart.title.clone(),
        explanation: "The thesis measured how fast its 707 model slows down in level flight \
            with the throttles at idle, at six altitudes (Table 5-1). Each line is Skyward's \
            6-DOF 707 flying the same test with the autopilot holding altitude; the dots are the \
            thesis' MIT-simulator times at the same speeds. All but one point lie within 8 %; \
            the first 35,000-ft interval is 11 % slower, a known discrepancy of the thesis' \
            manually flown data (VALIDATION.md)."
            .into(),
    }])
}

/// The 4-D navigation part: thesis test 1A in closed loop, with its plots and history.
fn nav_section(out: &mut Stdout, dir: &Path) -> Result<Vec<Figure>, CliError> {
    let scenario = NavScenario::parse(TEST_1A_TOML, "examples/nav/test-1a.toml")?;
    let mut stream =
        history_stream(Some(&dir.join("test-1a.csv")), Interrupt::never())?.keep_samples();
    let mut run = fly_scenario(&scenario, Path::new("."), &mut stream)?;
    let ata_s = scenario.waypoint.assigned_time_s;
    let v = NavRunReport::new(&run, ata_s);
    out.line("")?;
    out.line("4. Time-controlled 4-D descent, thesis test 1A (examples/nav/test-1a.toml)")?;
    let nan = f64::NAN;
    out.line(&format!(
        "   EPTA {:.0} s, LPTA {:.0} s (thesis 1030 / 1570); ATA {:.0} s",
        v.epta_s, v.lpta_s, ata_s
    ))?;
    out.line(&format!(
        "   arrival error {:+.2} s (thesis pilot +26 s), arrival {:.1} KCAS, {:.0} ft",
        v.arrival_error_s.unwrap_or(nan),
        v.arrival_cas_kt.unwrap_or(nan),
        v.arrival_altitude_ft.unwrap_or(nan)
    ))?;
    let (_, history) = stream.finish()?;
    if let Err(e) = std::mem::replace(&mut run.outcome, Ok(RunEnd::Completed)) {
        return Err(CliError::run_failed_keeping(e, run.samples, "history rows"));
    }
    write_plots(dir, &history, &run, ata_s)
}

/// Sections 1 and 2: atmosphere and airspeeds.
fn tour(out: &mut Stdout) -> Result<(), CliError> {
    let std_day = AtmosphereModel::default();
    let fast = AtmosphereModel::Seed000Fast;
    out.line("Skyward demo")?;
    out.line("")?;
    out.line("1. US Standard Atmosphere 1976 vs the 707 thesis' fast fit (seed 000 eqs 3-2, 3-4)")?;
    out.line("   altitude_ft  temperature_k  pressure_pa  density_kg_m3  seed000_density  error_%  speed_of_sound_m_s  seed000_sound  error_%")?;
    for alt_ft in (0..=45_000).step_by(5_000) {
        let h = ft_to_m(alt_ft as f64);
        let a = air_at(&std_day, h)?;
        let f = air_at(&fast, h)?;
        out.line(&format!(
            "   {:>11}  {:>13.3}  {:>11.1}  {:>13.6}  {:>15.6}  {:>7.2}  {:>18.3}  {:>13.3}  {:>7.2}",
            alt_ft,
            a.temperature_k,
            a.pressure_pa,
            a.density_kg_m3,
            f.density_kg_m3,
            100.0 * (f.density_kg_m3 / a.density_kg_m3 - 1.0),
            a.speed_of_sound_m_s,
            f.speed_of_sound_m_s,
            100.0 * (f.speed_of_sound_m_s / a.speed_of_sound_m_s - 1.0),
        ))?;
    }
    out.line("")?;
    out.line("2. Airspeeds (US 1976): a 707 descent schedule, 280 KCAS / Mach 0.78")?;
    out.line("   altitude_ft  cas_kt   eas_kt   tas_kt    mach    qbar_pa")?;
    // (altitude_ft, given speed: Mach if `is_mach`, else CAS in kt)
    for (alt_ft, is_mach, value) in [
        (35_000.0, true, 0.78),
        (30_000.0, false, 280.0),
        (20_000.0, false, 280.0),
        (10_000.0, false, 250.0),
        (0.0, false, 250.0),
    ] {
        let air = air_at(&std_day, ft_to_m(alt_ft))?;
        let v = if is_mach {
            Airspeeds::from_mach(value, &air)
        } else {
            Airspeeds::from_cas(kt_to_m_s(value), &air)
        }
        .map_err(RunError::from)?;
        out.line(&format!(
            "   {:>11.0}  {:>6.1}  {:>7.1}  {:>7.1}  {:>6.4}  {:>9.1}",
            alt_ft,
            m_s_to_kt(v.cas_m_s),
            m_s_to_kt(v.eas_m_s),
            m_s_to_kt(v.tas_m_s),
            v.mach,
            v.qbar_pa
        ))?;
    }
    Ok(())
}
