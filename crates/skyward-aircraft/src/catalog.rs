//! Finding and loading any aircraft file: bundled aircraft by name, or a TOML file by path,
//! dispatched on its `[aircraft] model` string.
//!
//! | `model` | schema | use |
//! |---|---|---|
//! | `point_mass` | [`PointMassAircraft`] | point-mass performance |
//! | `jet_transport_seed000` | [`crate::jet_transport::JetTransportFile`] | 6-DOF (seed 000 model form) |
//! | `fighter_tvc_simple` | [`crate::fighter_tvc::FighterTvcSimpleFile`] | point performance with thrust vectoring (seed 001 simple model) |
//! | `fighter_tvc` | [`crate::fighter_tvc::FighterTvcFile`] | point performance with thrust vectoring and canard trim (seed 001 tables, f15-stol) |
//! | `aml_fighter` | [`crate::aml_fighter::AmlFighterFile`] | AML air combat (seed 002 tables) |

use std::path::Path;

use serde::Deserialize;

use crate::aml_fighter::{self, AmlFighter};
use crate::fighter_tvc::simple::{self, FighterTvcSimple, FighterTvcSimpleFile};
use crate::fighter_tvc::tabular::{self, FighterTvc, FighterTvcFile};
use crate::jet_transport::{self, JetTransport};
use crate::performance::PerfAircraft;
use crate::point_mass::{self, PointMassAircraft, EXAMPLE_GLIDER_TOML};
use skyward_data::error::DataError;
use skyward_data::load::{parse_toml, parse_toml_unvalidated};

/// The aircraft bundled with Skyward: (name, file shown in messages, TOML text).
pub const BUNDLED: &[(&str, &str, &str)] = &[
    (
        "b707-320b",
        jet_transport::B707_320B_FILE,
        jet_transport::B707_320B_TOML,
    ),
    (
        "example-glider",
        "data/aircraft/example-glider.toml",
        EXAMPLE_GLIDER_TOML,
    ),
    ("f15-stol", tabular::F15_STOL_FILE, tabular::F15_STOL_TOML),
    ("f4e", aml_fighter::F4E_FILE, aml_fighter::F4E_TOML),
    (
        "f15-stol-simple",
        simple::F15_STOL_SIMPLE_FILE,
        simple::F15_STOL_SIMPLE_TOML,
    ),
    (
        "generic-fighter",
        aml_fighter::GENERIC_FIGHTER_FILE,
        aml_fighter::GENERIC_FIGHTER_TOML,
    ),
];

/// A loaded aircraft of any model form.
#[derive(Debug, Clone, PartialEq)]
pub enum Aircraft {
    /// A point-mass aircraft (lift curve + drag polar).
    PointMass(Box<PointMassAircraft>),
    /// A jet transport in the seed-000 6-DOF model form (the 707-320B).
    JetTransport(Box<JetTransport>),
    /// A fighter with thrust-vector control in the seed-001 simple model form.
    FighterTvcSimple(Box<FighterTvcSimple>),
    /// A fighter with thrust-vector control and canard trim in the tabular form (f15-stol).
    FighterTvc(Box<FighterTvc>),
    /// A fighter in the AML (seed 002) tabulated model form.
    AmlFighter(Box<AmlFighter>),
}

impl Aircraft {
    /// Display name.
    pub fn name(&self) -> &str {
        match self {
            Aircraft::PointMass(a) => &a.aircraft.name,
            Aircraft::JetTransport(a) => &a.name,
            Aircraft::FighterTvcSimple(a) => &a.name,
            Aircraft::FighterTvc(a) => &a.name,
            Aircraft::AmlFighter(a) => &a.name,
        }
    }

    /// This aircraft through its point-performance interface, if its model form implements
    /// [`crate::PointPerformance`] (`fighter_tvc_simple`, `fighter_tvc`, `aml_fighter`);
    /// `Err(self)` otherwise.
    ///
    /// # Errors
    /// The aircraft itself, unchanged, when its form has no point-performance model.
    pub fn into_point_performance(self) -> Result<PerfAircraft, Self> {
        match self {
            Aircraft::FighterTvcSimple(a) => Ok(a),
            Aircraft::FighterTvc(a) => Ok(a),
            Aircraft::AmlFighter(a) => Ok(a),
            other => Err(other),
        }
    }

    /// The model-form string of the file.
    pub fn model_form(&self) -> &'static str {
        match self {
            Aircraft::PointMass(_) => point_mass::MODEL_FORM,
            Aircraft::JetTransport(_) => jet_transport::MODEL_FORM,
            Aircraft::FighterTvcSimple(_) => simple::MODEL_FORM,
            Aircraft::FighterTvc(_) => tabular::MODEL_FORM,
            Aircraft::AmlFighter(_) => aml_fighter::MODEL_FORM,
        }
    }
}

#[derive(Deserialize)]
struct Header {
    aircraft: HeaderId,
}

#[derive(Deserialize)]
struct HeaderId {
    model: String,
}

/// The TOML text and display name of `name_or_path`: a bundled aircraft name (see
/// [`BUNDLED`]) or a file path. An existing file wins over a bundled name.
///
/// # Errors
/// [`DataError::Io`] if it is neither a readable file nor a bundled name;
/// [`DataError::TooLarge`] for a file above [`skyward_data::load::MAX_DATA_FILE_BYTES`].
pub fn aircraft_source(name_or_path: &str) -> Result<(String, String), DataError> {
    let path = Path::new(name_or_path);
    if !path.exists() {
        if let Some((_, file, text)) = BUNDLED.iter().find(|(n, _, _)| *n == name_or_path) {
            return Ok((file.to_string(), text.to_string()));
        }
    }
    let text = skyward_data::load::read_data_file(path)?;
    Ok((path.display().to_string(), text))
}

/// Parse, validate and build an aircraft of any model form from TOML text.
///
/// # Errors
/// [`DataError::Parse`] for TOML/schema errors (including an unknown `aircraft.model`),
/// [`DataError::Invalid`] with every physical problem at once.
pub fn parse_aircraft(text: &str, file: &str) -> Result<Aircraft, DataError> {
    let header: Header = parse_toml_unvalidated(text, file)?;
    match header.aircraft.model.as_str() {
        point_mass::MODEL_FORM => Ok(Aircraft::PointMass(Box::new(parse_toml(text, file)?))),
        jet_transport::MODEL_FORM => Ok(Aircraft::JetTransport(Box::new(JetTransport::from_toml(
            text, file,
        )?))),
        simple::MODEL_FORM => Ok(Aircraft::FighterTvcSimple(Box::new(
            parse_toml::<FighterTvcSimpleFile>(text, file)?.to_si(),
        ))),
        tabular::MODEL_FORM => {
            let model = parse_toml::<FighterTvcFile>(text, file)?
                .to_si()
                .map_err(|e| DataError::Parse {
                    file: file.to_string(),
                    line: 0,
                    column: 0,
                    field: "(tables)".into(),
                    message: e.to_string(),
                })?;
            Ok(Aircraft::FighterTvc(Box::new(model)))
        }
        aml_fighter::MODEL_FORM => Ok(Aircraft::AmlFighter(Box::new(AmlFighter::from_toml(
            text, file,
        )?))),
        other => {
            let (line, column) =
                skyward_data::load::locate(text, "aircraft.model").unwrap_or((0, 0));
            Err(DataError::Parse {
                file: file.to_string(),
                line,
                column,
                field: "aircraft.model".into(),
                message: format!(
                    "unknown model form \"{other}\", expected one of \"{}\", \"{}\", \"{}\", \"{}\", \"{}\"",
                    point_mass::MODEL_FORM,
                    jet_transport::MODEL_FORM,
                    simple::MODEL_FORM,
                    tabular::MODEL_FORM,
                    aml_fighter::MODEL_FORM
                ),
            })
        }
    }
}

/// [`aircraft_source`] then [`parse_aircraft`].
///
/// # Errors
/// As both.
pub fn load_aircraft(name_or_path: &str) -> Result<Aircraft, DataError> {
    let (file, text) = aircraft_source(name_or_path)?;
    parse_aircraft(&text, &file)
}

/// The model forms that implement [`crate::PointPerformance`].
pub const POINT_PERFORMANCE_FORMS: &[&str] = &[
    tabular::MODEL_FORM,
    simple::MODEL_FORM,
    aml_fighter::MODEL_FORM,
];

/// The bundled aircraft whose model form implements [`crate::PointPerformance`], by name.
pub fn bundled_point_performance_names() -> Vec<&'static str> {
    BUNDLED
        .iter()
        .filter(|(_, file, text)| {
            matches!(
                parse_aircraft(text, file).map(Aircraft::into_point_performance),
                Ok(Ok(_))
            )
        })
        .map(|(name, _, _)| *name)
        .collect()
}

/// Load any aircraft whose model form implements [`crate::PointPerformance`] (the resolver every
/// `skyward perf` command uses): a bundled name or a TOML file path.
///
/// # Errors
/// As [`load_aircraft`], plus [`DataError::Parse`] naming `aircraft.model` if the file is a
/// model form without point performance.
pub fn load_point_performance(name_or_path: &str) -> Result<PerfAircraft, DataError> {
    let (file, text) = aircraft_source(name_or_path)?;
    parse_point_performance(&text, &file)
}

/// [`parse_aircraft`] of TOML text (named `file` in messages) whose model form implements
/// [`crate::PointPerformance`].
///
/// # Errors
/// As [`parse_aircraft`], plus [`DataError::Parse`] naming `aircraft.model` for a model form
/// without point performance.
pub fn parse_point_performance(text: &str, file: &str) -> Result<PerfAircraft, DataError> {
    parse_aircraft(text, file)?
        .into_point_performance()
        .map_err(|other| {
            let (line, column) =
                skyward_data::load::locate(text, "aircraft.model").unwrap_or((0, 0));
            DataError::Parse {
                file: file.to_string(),
                line,
                column,
                field: "aircraft.model".into(),
                message: format!(
                    "\"{}\" has no point-performance model; expected one of \"{}\"",
                    other.model_form(),
                    POINT_PERFORMANCE_FORMS.join("\", \"")
                ),
            }
        })
}

/// Load an AML fighter (seed 002 model form) by bundled name (`f4e`, `generic-fighter`) or
/// path.
///
/// # Errors
/// As [`load_aircraft`], plus [`DataError::Parse`] naming `aircraft.model` if the file is
/// another model form.
pub fn load_aml_fighter(name_or_path: &str) -> Result<AmlFighter, DataError> {
    let (file, text) = aircraft_source(name_or_path)?;
    parse_aml_fighter(&text, &file)
}

/// Parse the TOML text of a `aml_fighter` aircraft file; `file` names it in errors (an
/// aircraft given inline in a scenario, or edited in memory).
///
/// # Errors
/// As [`load_aml_fighter`].
pub fn parse_aml_fighter(text: &str, file: &str) -> Result<AmlFighter, DataError> {
    match parse_aircraft(text, file)? {
        Aircraft::AmlFighter(a) => Ok(*a),
        other => Err(needs_model_form(
            file,
            "an",
            aml_fighter::MODEL_FORM,
            &other,
        )),
    }
}

/// "This command needs {article} `wanted` aircraft, found `found`'s form", at `aircraft.model`.
fn needs_model_form(file: &str, article: &str, wanted: &str, found: &Aircraft) -> DataError {
    DataError::Parse {
        file: file.to_string(),
        line: 0,
        column: 0,
        field: "aircraft.model".into(),
        message: format!(
            "this command needs {article} \"{wanted}\" aircraft, found \"{}\"",
            found.model_form()
        ),
    }
}

/// Load a jet transport (6-DOF) aircraft by bundled name or path.
///
/// # Errors
/// As [`load_aircraft`], plus [`DataError::Parse`] naming `aircraft.model` if the file is
/// another model form.
pub fn load_jet_transport(name_or_path: &str) -> Result<JetTransport, DataError> {
    let (file, text) = aircraft_source(name_or_path)?;
    parse_jet_transport(&text, &file)
}

/// Parse the TOML text of a `jet_transport` aircraft file; `file` names it in errors (an
/// aircraft given inline in a scenario, or edited in memory).
///
/// # Errors
/// As [`load_jet_transport`].
pub fn parse_jet_transport(text: &str, file: &str) -> Result<JetTransport, DataError> {
    match parse_aircraft(text, file)? {
        Aircraft::JetTransport(a) => Ok(*a),
        other => Err(needs_model_form(
            file,
            "a",
            jet_transport::MODEL_FORM,
            &other,
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_aircraft_load_by_name() {
        assert!(matches!(
            load_aircraft("b707-320b"),
            Ok(Aircraft::JetTransport(_))
        ));
        let glider = load_aircraft("example-glider").unwrap();
        assert_eq!(glider.name(), "Example 15 m glider");
        assert_eq!(glider.model_form(), "point_mass");
        let f15 = load_aircraft("f15-stol-simple").unwrap();
        assert_eq!(f15.model_form(), "fighter_tvc_simple");
        assert_eq!(f15.name(), "F-15 STOL/MTD simple model");
    }

    #[test]
    fn unknown_model_form_names_the_field_and_line() {
        let text = EXAMPLE_GLIDER_TOML.replace("model = \"point_mass\"", "model = \"rocket\"");
        match parse_aircraft(&text, "x.toml") {
            Err(DataError::Parse {
                field,
                line,
                message,
                ..
            }) => {
                assert_eq!(field, "aircraft.model");
                assert!(line > 0);
                assert!(message.contains("rocket"), "{message}");
            }
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    #[test]
    fn missing_file_is_an_io_error_naming_the_path() {
        let err = load_aircraft("no/such/plane.toml").unwrap_err();
        assert!(err.to_string().contains("no/such/plane.toml"), "{err}");
    }

    #[test]
    fn point_performance_resolver_takes_perf_forms_only() {
        let f15 = load_point_performance("f15-stol-simple").unwrap();
        assert_eq!(f15.name(), "F-15 STOL/MTD simple model");
        // 608 ft² (spec §4.3).
        assert!((f15.wing_area_m2() - 56.4851).abs() < 1e-4);
        let err = load_point_performance("b707-320b").unwrap_err();
        assert!(err.to_string().contains("fighter_tvc_simple"), "{err}");
        assert!(bundled_point_performance_names().contains(&"f15-stol-simple"));
        assert!(!bundled_point_performance_names().contains(&"b707-320b"));
    }

    #[test]
    fn jet_transport_loader_rejects_a_point_mass_file() {
        let err = load_jet_transport("example-glider").unwrap_err();
        assert!(err.to_string().contains("jet_transport_seed000"), "{err}");
    }
}
