//! The files' own check data: `checkData` / `staticShot` (DAVE-ML 2.0 §"checkData"), run
//! against the compiled model.
//!
//! A shot sets its `checkInputs` (by `signalName` = the variable's `name`, or by `varID`; any
//! input it does not name keeps its default), evaluates the model in a fresh workspace and
//! compares each `checkOutputs` signal with its `tol` (absolute, in the signal's units; a
//! signal without `tol` uses [`DEFAULT_TOLERANCE`]). `internalValues` are compared too, with
//! [`DEFAULT_TOLERANCE`], and reported apart: the standard's pass criterion is the outputs.

use crate::error::{DaveError, Problem};
use crate::model::{Model, Role};
use crate::xml::{child, elements, text_of, Source};
use roxmltree::Node;
use std::path::Path;

/// Tolerance of a check signal that gives no `tol` (absolute, in the signal's units).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// One expected value of a static shot.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpectedSignal {
    /// The signal as written (`signalName`, or `varID` for internal values).
    pub signal: String,
    /// Units as written (`signalUnits`; else the variable's).
    pub units: String,
    /// Index of the variable in [`Model::variables`].
    pub variable: usize,
    /// Expected value.
    pub expected: f64,
    /// Absolute tolerance.
    pub tolerance: f64,
}

/// One `staticShot`.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticShot {
    /// Its `name`.
    pub name: String,
    /// Line of the `staticShot` element.
    pub line: u32,
    /// `(index in Model::inputs, value)` for each `checkInputs` signal.
    pub inputs: Vec<(usize, f64)>,
    /// The `checkOutputs` signals.
    pub outputs: Vec<ExpectedSignal>,
    /// The `internalValues` signals.
    pub internal: Vec<ExpectedSignal>,
}

/// One compared signal.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalResult {
    /// The signal as written.
    pub signal: String,
    /// Units.
    pub units: String,
    /// Expected value.
    pub expected: f64,
    /// The model's value.
    pub actual: f64,
    /// Absolute tolerance.
    pub tolerance: f64,
}

impl SignalResult {
    /// |actual − expected| (NaN if the model gave NaN).
    pub fn error(&self) -> f64 {
        (self.actual - self.expected).abs()
    }

    /// Error as a fraction of the tolerance (≤ 1 passes; infinite for a NaN value or a
    /// non-zero error at zero tolerance).
    pub fn fraction_of_tolerance(&self) -> f64 {
        let e = self.error();
        if e.is_nan() {
            f64::INFINITY
        } else if e == 0.0 {
            0.0
        } else {
            e / self.tolerance
        }
    }

    /// Whether |actual − expected| ≤ tolerance.
    pub fn passed(&self) -> bool {
        self.error() <= self.tolerance
    }
}

/// The result of one static shot.
#[derive(Debug, Clone, PartialEq)]
pub struct ShotResult {
    /// The shot's name.
    pub name: String,
    /// Line of the `staticShot`.
    pub line: u32,
    /// The `checkOutputs` comparisons.
    pub outputs: Vec<SignalResult>,
    /// The `internalValues` comparisons (tolerance [`DEFAULT_TOLERANCE`]).
    pub internal: Vec<SignalResult>,
}

impl ShotResult {
    /// Whether every output is within its tolerance.
    pub fn passed(&self) -> bool {
        self.outputs.iter().all(SignalResult::passed)
    }

    /// The output with the largest error as a fraction of its tolerance.
    pub fn worst(&self) -> Option<&SignalResult> {
        worst(&self.outputs)
    }

    /// The internal value with the largest error as a fraction of [`DEFAULT_TOLERANCE`].
    pub fn worst_internal(&self) -> Option<&SignalResult> {
        worst(&self.internal)
    }
}

fn worst(signals: &[SignalResult]) -> Option<&SignalResult> {
    signals.iter().max_by(|a, b| {
        a.fraction_of_tolerance()
            .total_cmp(&b.fraction_of_tolerance())
    })
}

/// Every static shot of one file, run.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckReport {
    /// The file as given.
    pub file: String,
    /// The model's `fileHeader` name.
    pub model_name: String,
    /// One result per `staticShot`, in file order.
    pub shots: Vec<ShotResult>,
}

impl CheckReport {
    /// Whether every shot passed (vacuously true for a file without check data).
    pub fn passed(&self) -> bool {
        self.shots.iter().all(ShotResult::passed)
    }

    /// The worst output over all shots: `(shot, signal)`.
    pub fn worst(&self) -> Option<(&ShotResult, &SignalResult)> {
        self.shots
            .iter()
            .filter_map(|s| s.worst().map(|w| (s, w)))
            .max_by(|a, b| {
                a.1.fraction_of_tolerance()
                    .total_cmp(&b.1.fraction_of_tolerance())
            })
    }
}

/// Read the DAVE-ML file at `path` and run its static shots: the library side of
/// `skyward nesc dml check FILE`. Errors are the reader's (file, line, element).
pub fn check_file(path: impl AsRef<Path>) -> Result<CheckReport, DaveError> {
    let model = Model::from_file(path)?;
    Ok(CheckReport {
        file: model.file().to_string(),
        model_name: model.name().to_string(),
        shots: model.run_static_shots(),
    })
}

impl Model {
    /// Run every static shot of the file ([`Model::check_cases`]).
    pub fn run_static_shots(&self) -> Vec<ShotResult> {
        self.shots.iter().map(|s| self.run_static_shot(s)).collect()
    }

    /// Run one static shot in a fresh workspace.
    pub fn run_static_shot(&self, shot: &StaticShot) -> ShotResult {
        let mut ws = self.workspace();
        for &(input, value) in &shot.inputs {
            ws.inputs_mut()[input] = value;
        }
        self.evaluate_workspace(&mut ws);
        let compare = |list: &[ExpectedSignal]| {
            list.iter()
                .map(|e| SignalResult {
                    signal: e.signal.clone(),
                    units: e.units.clone(),
                    expected: e.expected,
                    actual: ws.values()[e.variable],
                    tolerance: e.tolerance,
                })
                .collect()
        };
        ShotResult {
            name: shot.name.clone(),
            line: shot.line,
            outputs: compare(&shot.outputs),
            internal: compare(&shot.internal),
        }
    }
}

/// How a check signal names its variable.
enum Key {
    Name(String),
    VarId(String),
}

/// A `signal`: its variable, units as written and value.
fn read_signal(src: Source, node: Node, model: &Model) -> Result<(usize, String, f64), DaveError> {
    let key = match (child(node, "signalName"), child(node, "varID")) {
        (Some(n), _) => Key::Name(text_of(n).trim().to_string()),
        (None, Some(n)) => Key::VarId(text_of(n).trim().to_string()),
        (None, None) => {
            return Err(src.error(
                node,
                Problem::MissingElement {
                    child: "signalName",
                },
            ))
        }
    };
    let vars = model.variables();
    let (variable, signal) = match &key {
        Key::Name(name) => (
            vars.iter()
                .position(|v| &v.name == name)
                .or_else(|| vars.iter().position(|v| &v.var_id == name)),
            name,
        ),
        Key::VarId(id) => (vars.iter().position(|v| &v.var_id == id), id),
    };
    let variable = variable.ok_or_else(|| {
        src.error(
            node,
            Problem::UnknownVariable {
                var_id: signal.clone(),
            },
        )
    })?;
    let units = match child(node, "signalUnits") {
        Some(u) => {
            let found = text_of(u).trim().to_string();
            let expected = &vars[variable].units;
            if !expected.is_empty() && &found != expected {
                return Err(src.error(
                    u,
                    Problem::UnitsMismatch {
                        signal: signal.clone(),
                        expected: expected.clone(),
                        found,
                    },
                ));
            }
            found
        }
        None => vars[variable].units.clone(),
    };
    let value = src.number(src.child(node, "signalValue")?)?;
    Ok((variable, units, value))
}

fn signal_name(model: &Model, node: Node, variable: usize) -> String {
    match child(node, "signalName") {
        Some(n) => text_of(n).trim().to_string(),
        None => model.variables()[variable].var_id.clone(),
    }
}

fn read_expected(
    src: Source,
    list: Node,
    model: &Model,
    default_tol: bool,
) -> Result<Vec<ExpectedSignal>, DaveError> {
    let mut out = Vec::new();
    for node in elements(list).filter(|n| n.tag_name().name() == "signal") {
        let (variable, units, expected) = read_signal(src, node, model)?;
        let tolerance = match (default_tol, child(node, "tol")) {
            (false, Some(t)) => src.number(t)?.abs(),
            _ => DEFAULT_TOLERANCE,
        };
        out.push(ExpectedSignal {
            signal: signal_name(model, node, variable),
            units,
            variable,
            expected,
            tolerance,
        });
    }
    Ok(out)
}

/// The static shots of a `checkData` element, resolved against `model`.
pub(crate) fn read_check_data(
    src: Source,
    node: Node,
    model: &Model,
) -> Result<Vec<StaticShot>, DaveError> {
    let mut shots = Vec::new();
    for shot in elements(node).filter(|n| n.tag_name().name() == "staticShot") {
        let mut inputs = Vec::new();
        if let Some(list) = child(shot, "checkInputs") {
            for signal in elements(list).filter(|n| n.tag_name().name() == "signal") {
                let (variable, _, value) = read_signal(src, signal, model)?;
                if model.variables()[variable].role != Role::Input {
                    return Err(src.error(
                        signal,
                        Problem::NotAnInput {
                            signal: signal_name(model, signal, variable),
                        },
                    ));
                }
                if let Some(input) = model.inputs().iter().position(|p| p.variable == variable) {
                    inputs.push((input, value));
                }
            }
        }
        let outputs = match child(shot, "checkOutputs") {
            Some(list) => read_expected(src, list, model, false)?,
            None => Vec::new(),
        };
        let internal = match child(shot, "internalValues") {
            Some(list) => read_expected(src, list, model, true)?,
            None => Vec::new(),
        };
        shots.push(StaticShot {
            name: shot.attribute("name").unwrap_or("").to_string(),
            line: src.line(shot),
            inputs,
            outputs,
            internal,
        });
    }
    Ok(shots)
}
