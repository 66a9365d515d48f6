//! `skyward demo`: a short tour of what is built, on the bundled defaults: atmosphere and
//! airspeeds, the 707 against Table 5-1, test 1A in closed loop, and the thrust-vectoring
//! fighter's energy-maneuverability charts (seed 001).

use skyward_atmos::{Airspeeds, AtmosphereModel};
use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};

use std::path::Path;

use skyward_sim::{trim, Environment, JetTransportSim, SimSettings, TransportModel};
use skyward_studies::seed000::closed_loop::scenario::TEST_1A_TOML;
use skyward_studies::seed000::closed_loop::NavScenario;
use skyward_studies::seed000::decel::table_5_1;
use skyward_studies::sink::RunEnd;

use skyward_aircraft::{load_point_performance, PowerSetting};
use skyward_perf::doghouse::{doghouse, DoghouseSpec};
use skyward_perf::grid::{ps_grid, Axis, PointSettings, PsGridSpec};
use skyward_perf::{Case, OptimiserSettings};

use crate::args::DemoArgs;
use crate::commands::common::atmosphere::air_at;
use crate::commands::common::nav_run::{fly_scenario, history_stream, write_plots, NavRunReport};
use crate::commands::common::paths::prepare_output_dir;
use crate::commands::common::perf_charts::{case_label, doghouse_chart, ps_map_chart};
use crate::error::{CliError, RunError};
use crate::interrupt::Interrupt;
use crate::output::Stdout;
use crate::writers::{
    write_bar_svg, write_index, write_svg, BarChart, Figure, LegendCorner, LineChart, SeriesStyle,
};

/// Run `skyward demo`: the atmosphere and airspeed tour, the 707 against the thesis' Table
/// 5-1, and thesis test 1A in closed loop; plots and an `index.html` go to `--out`.
pub fn run(args: &DemoArgs) -> Result<(), CliError> {
    // The output directory is checked before the runs (exit 2 naming --out).
    prepare_output_dir("--out", &args.out)?;
    let mut out = Stdout::new();
    tour(&mut out)?;
    let mut figures = b707_section(&mut out, &args.out)?;
    figures.extend(nav_section(&mut out, &args.out)?);
    figures.extend(perf_section(&mut out, &args.out)?);
    figures.extend(nesc_section(&mut out, &args.out)?);
    figures.extend(combat_section(&mut out, &args.out)?);
    let index = write_index(
        &args.out,
        "Skyward demo",
        "Skyward runs the systems of its seed documents on their bundled defaults. Here: the \
         Boeing 707-320B six-degree-of-freedom model of the 1974 MIT thesis against the thesis' \
         deceleration table, and the thesis' time-controlled 4-D descent (test 1A: 35,000 ft, \
         125 nmi out, arrive at 10,000 ft and 250 KIAS at 22+00) flown in closed loop by the \
         controller and a bug-following autopilot; the energy-maneuverability charts of the \
         thrust-vectoring F-15 STOL/MTD of seed 001 (turn rates at 10,000 ft, specific excess \
         power with and without vectoring); NASA's NESC check-case 9 (a cannonball \
         fired east along the equator over the rotating WGS-84 earth) against NASA's tools; and \
         an air-combat engagement of the 1975 Adaptive Maneuvering Logic (NASA CR-2583): two \
         fighters, each flown by the same tactical logic.",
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

/// The aircraft of the performance section.
const PERF_DEMO_AIRCRAFT: &str = "f15-stol-simple";
/// Load factor of the demo's P_s maps.
const PERF_DEMO_LOAD_FACTOR: f64 = 3.0;
/// Altitude of the demo's doghouse, ft.
const PERF_DEMO_DOGHOUSE_FT: f64 = 10_000.0;

/// Section 5: point performance with thrust vectoring (seed 001) on a small grid, so the demo
/// stays quick: the doghouse at 10,000 ft (Cases 1–3) and the P_s map at 3 g without (Case 2)
/// and with (Case 3) vectoring.
fn perf_section(out: &mut Stdout, dir: &Path) -> Result<Vec<Figure>, CliError> {
    let aircraft = load_point_performance(PERF_DEMO_AIRCRAFT)?;
    let limits = aircraft.limits();
    let settings = PointSettings {
        power: PowerSetting::MaxAfterburner,
        weight_n: aircraft.weight_n(),
        optimiser: OptimiserSettings::default(),
    };
    let axis = |name, lo, hi, n| Axis::new(name, lo, hi, n).map_err(RunError::Perf);
    let cases = [Case::Traditional, Case::Complete, Case::Vectored];
    let dog = doghouse(
        &*aircraft,
        DoghouseSpec {
            pressure_altitude_m: ft_to_m(PERF_DEMO_DOGHOUSE_FT),
            mach: axis("mach", 0.1, 1.6, 60)?,
            turn_rate_count: 40,
            cases: cases.to_vec(),
            settings,
        },
        None,
    )
    .map_err(RunError::Perf)?;
    let grid = ps_grid(
        &*aircraft,
        PsGridSpec {
            mach: axis("mach", 0.1, limits.mach_max, 48)?,
            pressure_altitude_m: axis("pressure_altitude_m", 0.0, ft_to_m(70_000.0), 36)?,
            load_factors: vec![PERF_DEMO_LOAD_FACTOR],
            cases: vec![Case::Complete, Case::Vectored],
            settings,
        },
        None,
    )
    .map_err(RunError::Perf)?;
    out.line("")?;
    out.line(&format!(
        "5. Point performance with thrust vectoring (seed 001): {}, max A/B, {:.0} lb",
        aircraft.name(),
        settings.weight_n / skyward_core::units::N_PER_LBF
    ))?;
    out.line(&format!(
        "   at {PERF_DEMO_DOGHOUSE_FT:.0} ft: max sustained turn rate, corner speed, per Case"
    ))?;
    for cd in &dog.cases {
        let best = cd
            .points
            .iter()
            .filter(|p| p.outside.is_none())
            .max_by(|a, b| {
                a.sustained
                    .turn_rate_rad_s
                    .total_cmp(&b.sustained.turn_rate_rad_s)
            });
        out.line(&format!(
            "     {:<26} {:>6.2} deg/s at M {:.2}; corner {}",
            case_label(cd.case),
            best.map_or(0.0, |p| p.sustained.turn_rate_rad_s.to_degrees()),
            best.map_or(f64::NAN, |p| p.mach),
            cd.corner.map_or("none".to_string(), |k| format!(
                "M {:.3}, {:.1} deg/s",
                k.mach,
                k.turn_rate_rad_s.to_degrees()
            ))
        ))?;
    }
    let gain_fps = (0..grid.spec.pressure_altitude_m.count)
        .flat_map(|a| (0..grid.spec.mach.count).map(move |m| (a, m)))
        .filter(|&(a, m)| grid.sample(a, m, 0, 0).attainable())
        .map(|(a, m)| grid.sample(a, m, 0, 1).ps_m_s - grid.sample(a, m, 0, 0).ps_m_s)
        .fold(0.0_f64, f64::max)
        / skyward_core::units::M_PER_FT;
    out.line(&format!(
        "   P_s at {PERF_DEMO_LOAD_FACTOR} g: vectoring (Case 3) gains up to {gain_fps:.1} ft/s over Case 2"
    ))?;
    let tail = format!("{}, max-ab", aircraft.name());
    let dog_file = "perf_doghouse_10000ft.svg";
    let dog_path = dir.join(dog_file);
    let dog_chart = doghouse_chart(
        &dog_path,
        &format!("Turn rate vs Mach at {PERF_DEMO_DOGHOUSE_FT:.0} ft: {tail}"),
        &dog,
    )?;
    write_svg(&dog_chart, &dog_path)?;
    let mut figures = vec![Figure {
        file: dog_file.into(),
        caption: dog_chart.title.clone(),
        explanation: "The doghouse of an energy-maneuverability chart: how fast the fighter can \
            turn at each Mach number, 10,000 ft, full afterburner. The thick lines are the \
            sustained turn (thrust equals drag, P_s = 0): dotted Case 1 (the traditional \
            equations, thrust along the flight path), dashed Case 2 (complete equations, no \
            vectoring), solid Case 3 (the nozzle at its optimum angle). Above them the aircraft \
            bleeds energy: the thin lines are P_s isolines every 200 ft/s (labelled, negative \
            above the sustained line), bounded on the left by the lift limit (C_Lmax 1.6, plus \
            the thrust lift in Cases 2–3) and on top by the 9 g structural limit; the diamonds \
            are the corner speeds where the two meet, the dashed vertical line is the 2131 \
            lb/ft² dynamic-pressure limit. Vectoring adds a little sustained turn rate at low \
            speed and moves the corner to a lower speed with a higher turn rate. The aircraft is \
            the seed's simple model (linear lift, parabolic polar, constant thrust)."
            .into(),
    }];
    for (c, case, what) in [
        (0, Case::Complete, "without vectoring (Case 2)"),
        (1, Case::Vectored, "with the nozzle at its optimum (Case 3)"),
    ] {
        let file = format!("perf_ps_map_3g_case{}.svg", case.number());
        let path = dir.join(&file);
        let chart = ps_map_chart(
            &path,
            &format!("P_s at {PERF_DEMO_LOAD_FACTOR} g {what}: {tail}"),
            &grid,
            0,
            c,
            &limits,
        )?;
        write_svg(&chart, &path)?;
        figures.push(Figure {
            file,
            caption: chart.title.clone(),
            explanation: format!(
                "Specific excess power P_s = V·(T − D)/W in a sustained 3 g level turn, over Mach \
                 number and pressure altitude, {what}. Blue isolines: the aircraft still \
                 accelerates or climbs (P_s > 0, ft/s); orange: it loses energy; the red line \
                 P_s = 0 is the 3 g sustained envelope. Left of the purple dashed line 3 g needs \
                 more than C_Lmax; right of the grey dashed line the dynamic pressure exceeds \
                 its 2131 lb/ft² limit; Mach 2.5 is the Mach limit. Compare the two maps: \
                 vectoring widens the 3 g envelope slightly (up to {gain_fps:.1} ft/s more P_s \
                 on this grid), most at low speed where the angle of attack is high."
            ),
        });
    }
    Ok(figures)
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

/// NESC check-case 9 (the eastward cannonball over the rotating WGS-84 earth, J2): its end
/// state and, when the reference data are beside the repository, the core-envelope check and
/// the altitude difference plot.
fn nesc_section(out: &mut Stdout, dir: &Path) -> Result<Vec<Figure>, CliError> {
    use skyward_studies::nesc::reference::{default_data_dir, load_case};
    use skyward_studies::nesc::{bundled_case, check_case, differences, run_on_grid};
    let ours = run_on_grid(&bundled_case(9)?)?;
    out.line("")?;
    out.line("5. NASA NESC check-case 9: cannonball fired east along the equator (examples/nesc/case-09.toml)")?;
    if let Some((_, o)) = ours.last() {
        out.line(&format!(
            "   at 30 s: altitude {:.2} ft, longitude {:.7}°, V_E {:.3} ft/s, V_D {:.3} ft/s (NASA tools' median 10,160.10 ft, 0.0616451°, 610.709, 181.775)",
            skyward_core::units::m_to_ft(o.geodetic.altitude_m),
            o.geodetic.longitude_rad.to_degrees(),
            o.velocity_ned_m_s.y / skyward_core::units::M_PER_FT,
            o.velocity_ned_m_s.z / skyward_core::units::M_PER_FT
        ))?;
    }
    let runs = load_case(&default_data_dir(), 9)?;
    if runs.is_empty() {
        out.line("   (reference trajectories not found beside the repository: skyward nesc check --data DIR)")?;
        return Ok(Vec::new());
    }
    let c = check_case(9, &ours, &runs);
    if let Some(w) = c.worst() {
        out.line(&format!(
            "   against NASA's core tools: {} (worst: {} at {:.1} % of its margin)",
            if c.pass { "PASS" } else { "FAIL" },
            w.column,
            w.worst_fraction * 100.0
        ))?;
    }
    let mut figures = Vec::new();
    for d in differences(&ours, &runs)
        .iter()
        .filter(|d| d.column == "altitudeMsl_ft")
    {
        figures.push(crate::commands::common::nesc::write_difference_plot(dir, 9, d)?.1);
    }
    Ok(figures)
}

/// The air-combat part: the bundled offensive engagement, its ground track, altitudes,
/// offensive times and the Tacview replay.
fn combat_section(out: &mut Stdout, dir: &Path) -> Result<Vec<Figure>, CliError> {
    use crate::commands::combat::output::{AcmiStream, Tee};
    use skyward_studies::seed002::file::EngagementFile;
    use skyward_studies::seed002::{run_engagement, EngagementSample, EngagementSetup};
    const FILE: &str = "examples/combat/offensive.toml";
    let text = include_str!("../../../../examples/combat/offensive.toml");
    let file = EngagementFile::parse(text, FILE)?;
    let setup = EngagementSetup::new(&file, Path::new("."))?;
    let ids = [
        setup.sides[0].aircraft.id.clone(),
        setup.sides[1].aircraft.id.clone(),
    ];
    let acmi_path = dir.join("engagement.acmi");
    let acmi = AcmiStream::new(Some(&acmi_path), &setup.title, [&ids[0], &ids[1]])?;
    let mut kept: Vec<EngagementSample> = Vec::new();
    let mut tee = Tee(&mut kept, acmi);
    let run = run_engagement(
        &setup,
        &mut skyward_batch::rng_for_run(setup.seed, 0),
        &mut tee,
        (),
    );
    let Tee(_, acmi) = tee;
    acmi.finish()?;
    if let Err(e) = run.outcome {
        return Err(CliError::run_failed_keeping(
            RunError::Combat(Box::new(e)),
            run.samples,
            "samples",
        ));
    }
    let s = &run.summary;
    out.line("")?;
    out.line(&format!(
        "6. Air combat, Adaptive Maneuvering Logic (seed 002, {FILE})"
    ))?;
    out.line(&format!(
        "   {} s: attacker offensive {:.1} s, target {:.1} s; closest approach {:.0} ft; {} decisions",
        s.duration_s, s.attacker.offensive_time_s, s.target.offensive_time_s, s.min_range_ft, s.decisions
    ))?;
    let ft = |m: f64| m / skyward_core::units::M_PER_FT;
    let names = ["attacker", "target"];
    let mut track = LineChart::new(
        "AML engagement, ground track (the attacker starts at the origin, the target 6,000 ft north of it)",
        "east, ft",
        "north, ft",
    );
    let mut altitude = LineChart::new("AML engagement, altitude", "time, s", "altitude, ft");
    for (i, name) in names.into_iter().enumerate() {
        let style = SeriesStyle::Solid { color: i };
        track = track.with_series(
            name,
            kept.iter()
                .map(|k| (ft(k.sides[i].position_m[1]), ft(k.sides[i].position_m[0])))
                .collect(),
            style,
        );
        altitude = altitude.with_series(
            name,
            kept.iter()
                .map(|k| (k.t_s, -ft(k.sides[i].position_m[2])))
                .collect(),
            style,
        );
    }
    let mut figures = Vec::new();
    for (name, chart, explanation) in [
        ("ground_track.svg", &track, "Both aircraft seen from above. The attacker starts 6,000 ft behind a slower target that is turning away; each aircraft decides about once a second which of its trial maneuvers (turns in planes around its velocity, or straight flight) scores best on fifteen yes/no questions about the predicted geometry, and flies it. The Tacview replay of the same run is engagement.acmi (open it in Tacview)."),
        ("altitude.svg", &altitude, "Altitude of both aircraft over the engagement: the logic trades speed for height and back as it turns, within the aircraft data's Mach range."),
    ] {
        write_svg(chart, &dir.join(name))?;
        figures.push(Figure {
            file: name.into(),
            caption: chart.title.clone(),
            explanation: explanation.into(),
        });
    }
    // The offensive-time bars: both bundled engagements, the neutral one flown for its summary.
    let neutral = combat_summary(
        "examples/combat/neutral.toml",
        include_str!("../../../../examples/combat/neutral.toml"),
    )?;
    let runs = [("offensive start", s), ("neutral head-on pass", &neutral)];
    let mut bars = BarChart::new(
        "AML engagements, offensive time of each aircraft (|deviation| and |angle off| < 60°)",
        "bundled engagement (examples/combat/), initial geometry",
        "offensive time, s",
        runs.iter()
            .map(|(name, r)| format!("{name}, {} s", r.duration_s))
            .collect(),
    );
    for (i, name) in names.into_iter().enumerate() {
        let side = |r: &skyward_studies::seed002::summary::EngagementSummary| {
            [r.attacker.offensive_time_s, r.target.offensive_time_s][i]
        };
        bars = bars.with_series(name, runs.iter().map(|(_, r)| side(r)).collect(), i);
    }
    write_bar_svg(&bars, &dir.join("offensive_time.svg"))?;
    figures.push(Figure {
        file: "offensive_time.svg".into(),
        caption: bars.title.clone(),
        explanation: "Offensive time of each aircraft (MEINTL) in the two bundled engagements: time with the opponent within 60° of its velocity and itself within 60° of the opponent's tail. Each bar is run 0 of the file's seed. From the offensive start the attacker keeps the advantage it starts with (over 10,000 randomised runs, combat batch --seed 1: 90.4 s against 11.5 s on average); after the neutral head-on pass, flown with the same logic and aircraft on both sides, neither gets behind the other in this run (10,000 runs: 3.2 s each on average, up to 80 s).".into(),
    });
    Ok(figures)
}

/// The summary of one bundled engagement (seed run 0), its failure exit 1.
fn combat_summary(
    file: &str,
    text: &str,
) -> Result<skyward_studies::seed002::summary::EngagementSummary, CliError> {
    use skyward_studies::seed002::file::EngagementFile;
    use skyward_studies::seed002::{run_engagement, EngagementSetup};
    let setup = EngagementSetup::new(&EngagementFile::parse(text, file)?, Path::new("."))?;
    let run = run_engagement(
        &setup,
        &mut skyward_batch::rng_for_run(setup.seed, 0),
        (),
        (),
    );
    match run.outcome {
        Ok(_) => Ok(run.summary),
        Err(e) => Err(CliError::run_failed_keeping(
            RunError::Combat(Box::new(e)),
            0,
            "samples",
        )),
    }
}
