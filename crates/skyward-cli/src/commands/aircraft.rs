//! `skyward aircraft list|check`: the bundled aircraft and validation of any aircraft file.

use skyward_aircraft::catalog::BUNDLED;
use skyward_aircraft::{load_aircraft, Aircraft};
use skyward_core::units::{kg_to_lb, m_to_ft, N_PER_LBF};

use crate::args::AircraftCommand;
use crate::error::CliError;
use crate::output::Stdout;

/// Run `skyward aircraft …`.
pub fn run(cmd: &AircraftCommand) -> Result<(), CliError> {
    let mut out = Stdout::new();
    match cmd {
        AircraftCommand::List => {
            out.line("name             file")?;
            for (name, file, _) in BUNDLED {
                out.line(&format!("{name:<16} {file}"))?;
            }
        }
        AircraftCommand::Check { file } => {
            let aircraft = load_aircraft(file)?;
            out.line(&format!(
                "{file}: ok — \"{}\" (model {})",
                aircraft.name(),
                aircraft.model_form()
            ))?;
            match &aircraft {
                Aircraft::PointMass(a) => {
                    let g = a.geometry.to_si();
                    out.line(&format!(
                        "  wing area {:.2} m², span {:.2} m, weight {:.0} lb",
                        g.wing_area_m2, g.span_m, a.mass.weight_lb
                    ))?;
                }
                Aircraft::JetTransport(a) => {
                    out.line(&format!(
                        "  wing area {:.1} m², span {:.2} ft, mass {:.0} lb, {} engines",
                        a.geometry.wing_area_m2,
                        m_to_ft(a.geometry.span_m),
                        kg_to_lb(a.mass.mass_kg),
                        a.engines.count
                    ))?;
                }
                Aircraft::FighterTvcSimple(a) => {
                    out.line(&format!(
                        "  wing area {:.2} m², weight {:.0} lb, thrust mil {:.0} / max A/B {:.0} lbf",
                        a.wing_area_m2,
                        a.weight_n / N_PER_LBF,
                        a.thrust_mil_n / N_PER_LBF,
                        a.thrust_max_ab_n / N_PER_LBF
                    ))?;
                }
                Aircraft::FighterTvc(a) => {
                    let mach = &a.max_afterburner.range;
                    out.line(&format!(
                        "  wing area {:.2} m², weight {:.0} lb, tables Mach {}…{} (max A/B), canard trim on",
                        a.wing_area_m2,
                        a.weight_n / N_PER_LBF,
                        mach.mach_min,
                        mach.mach_max
                    ))?;
                }
                Aircraft::AmlFighter(a) => {
                    out.line(&format!(
                        "  AML fighter \"{}\": wing area {:.2} m², reference weight {:.0} lb, {} engines",
                        a.id,
                        a.wing_area_m2,
                        a.reference_weight_n / N_PER_LBF,
                        a.engine_count
                    ))?;
                }
            }
        }
    }
    out.finish()
}
