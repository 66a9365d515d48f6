//! The compiled model: variables, the evaluation order, and allocation-free evaluation.
//!
//! A [`Model`] is immutable once read. It holds every `variableDef` ([`Variable`]), the
//! model's inputs and outputs ([`Port`]) in file order, and the evaluation order: one step per
//! computed variable (a calculation or a function look-up), sorted so that every step reads
//! only inputs, constants and variables computed before it. A [`Workspace`] holds the values
//! of one evaluation; [`Model::evaluate`] fills it without allocating and without any string
//! or XML look-up.
//!
//! Values are in the file's own units (DAVE-ML files are usually imperial: ft, ft/s, deg,
//! lbf); each [`Port`] and [`Variable`] carries its `units` string. Converting to SI is the
//! caller's job, once, at the boundary.

use crate::check::StaticShot;
use crate::expr::Expr;
use crate::table::{Axis, Lookup};

/// One `variableDef`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// `varID`: the identifier calculations and functions use.
    pub var_id: String,
    /// `name` (AIAA S-119 standard names such as `trueAirspeed` where `is_std_aiaa`).
    pub name: String,
    /// `units` as written (`ft_s`, `deg`, `nd`, …; empty when absent).
    pub units: String,
    /// `initialValue`: the value of a constant, or an input's default.
    pub initial_value: Option<f64>,
    /// `minValue`: the variable's value is limited to at least this after it is set or
    /// computed.
    pub min_value: Option<f64>,
    /// `maxValue`: the variable's value is limited to at most this.
    pub max_value: Option<f64>,
    /// `<isInput/>` present.
    pub is_input_flag: bool,
    /// `<isOutput/>` present.
    pub is_output_flag: bool,
    /// `<isStdAIAA/>` present.
    pub is_std_aiaa: bool,
    /// What gives the variable its value.
    pub role: Role,
    /// Line of the `variableDef` in the file.
    pub line: u32,
}

/// What gives a variable its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Set by the caller: flagged `<isInput/>`, or neither computed nor given an
    /// `initialValue` (DAVE-ML 2.0's implicit input). Default: `initialValue`, else NaN.
    Input,
    /// Neither computed nor an input: its `initialValue`.
    Constant,
    /// Its `calculation`.
    Calculated,
    /// The dependent variable of a `function` (table look-up).
    Tabulated,
}

/// An input or output of the model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Port {
    /// `varID`.
    pub var_id: String,
    /// `name`.
    pub name: String,
    /// `units` as written in the file.
    pub units: String,
    /// Index of the variable in [`Model::variables`] (and in [`Workspace::values`]).
    pub variable: usize,
}

/// One step of the evaluation order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Step {
    /// `values[var] = expr(values)`.
    Calculate { var: usize, expr: Expr },
    /// `located[slot] = axes[slot].locate(values)`: an argument's segment and weight, once
    /// per evaluation for all the tables that share it (placed before the first of them).
    Locate { slot: usize },
    /// `values[var] = lookups[lookup](located)`.
    LookUp { var: usize, lookup: usize },
}

/// A compiled DAVE-ML model. Build with [`Model::from_file`] or [`Model::from_str`].
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub(crate) file: String,
    pub(crate) name: String,
    pub(crate) variables: Vec<Variable>,
    pub(crate) inputs: Vec<Port>,
    pub(crate) outputs: Vec<Port>,
    /// `(output position, variable)` of the outputs that are not constants (constants are
    /// written once, by [`Model::workspace`]).
    pub(crate) output_copies: Vec<(usize, usize)>,
    pub(crate) steps: Vec<Step>,
    pub(crate) lookups: Vec<Lookup>,
    /// The distinct table arguments (located-argument slots).
    pub(crate) axes: Vec<Axis>,
    /// `(variable, min, max)` for every variable with a `minValue` or `maxValue`.
    pub(crate) limits: Vec<Option<(f64, f64)>>,
    pub(crate) shots: Vec<StaticShot>,
}

/// The values of one evaluation: every variable, the inputs as set, the outputs as computed,
/// and the look-ups' scratch. Make one per model with [`Model::workspace`] and reuse it.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    values: Vec<f64>,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    located: Vec<(usize, f64)>,
}

impl Workspace {
    /// The inputs, in [`Model::inputs`] order, as they will be used by the next
    /// [`Model::evaluate_workspace`] (starting at each input's default).
    pub fn inputs_mut(&mut self) -> &mut [f64] {
        &mut self.inputs
    }

    /// The inputs, in [`Model::inputs`] order.
    pub fn inputs(&self) -> &[f64] {
        &self.inputs
    }

    /// The outputs of the last evaluation, in [`Model::outputs`] order.
    pub fn outputs(&self) -> &[f64] {
        &self.outputs
    }

    /// Every variable's value after the last evaluation, in [`Model::variables`] order
    /// (inputs after their `minValue`/`maxValue` limits).
    pub fn values(&self) -> &[f64] {
        &self.values
    }
}

#[inline]
fn limit(x: f64, limits: Option<(f64, f64)>) -> f64 {
    match limits {
        // Comparisons, not f64::max/min, so a NaN stays NaN.
        Some((lo, _)) if x < lo => lo,
        Some((_, hi)) if x > hi => hi,
        _ => x,
    }
}

impl Model {
    /// The file name the model was read from (as given).
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The `fileHeader`'s `name` (empty when absent).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every `variableDef`, in file order.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// Index into [`Model::variables`] of the variable with this varID, else this name.
    pub fn variable_index(&self, name_or_var_id: &str) -> Option<usize> {
        let v = &self.variables;
        v.iter()
            .position(|x| x.var_id == name_or_var_id)
            .or_else(|| v.iter().position(|x| x.name == name_or_var_id))
    }

    /// The inputs, in file order.
    pub fn inputs(&self) -> &[Port] {
        &self.inputs
    }

    /// The outputs (variables flagged `<isOutput/>`; when none is flagged, every computed
    /// or constant variable no other variable reads), in file order.
    pub fn outputs(&self) -> &[Port] {
        &self.outputs
    }

    /// Position in [`Model::inputs`] of the input with this varID, else this name.
    pub fn input_index(&self, name_or_var_id: &str) -> Option<usize> {
        port_index(&self.inputs, name_or_var_id)
    }

    /// Position in [`Model::outputs`] of the output with this varID, else this name.
    pub fn output_index(&self, name_or_var_id: &str) -> Option<usize> {
        port_index(&self.outputs, name_or_var_id)
    }

    /// The file's `checkData` static shots.
    pub fn check_cases(&self) -> &[StaticShot] {
        &self.shots
    }

    /// Number of evaluation steps (computed variables).
    pub fn step_count(&self) -> usize {
        self.steps.len()
    }

    /// A workspace for this model: constants set, inputs at their defaults (`initialValue`,
    /// else NaN), computed outputs NaN until the first evaluation.
    pub fn workspace(&self) -> Workspace {
        let values = self
            .variables
            .iter()
            .map(|v| match v.role {
                Role::Constant | Role::Input => v.initial_value.unwrap_or(f64::NAN),
                Role::Calculated | Role::Tabulated => f64::NAN,
            })
            .zip(&self.limits)
            .map(|(x, &l)| limit(x, l))
            .collect::<Vec<_>>();
        Workspace {
            inputs: self.inputs.iter().map(|p| values[p.variable]).collect(),
            outputs: self.outputs.iter().map(|p| values[p.variable]).collect(),
            values,
            located: vec![(0, 0.0); self.axes.len()],
        }
    }

    /// Evaluate with `inputs` in [`Model::inputs`] order; returns the outputs in
    /// [`Model::outputs`] order. Inputs beyond `inputs.len()` keep their value in the
    /// workspace (their default until set). Allocates nothing.
    ///
    /// A workspace made for another model is replaced by a fresh one of this model first.
    pub fn evaluate<'w>(&self, inputs: &[f64], ws: &'w mut Workspace) -> &'w [f64] {
        self.fit(ws);
        let n = inputs.len().min(ws.inputs.len());
        ws.inputs[..n].copy_from_slice(&inputs[..n]);
        self.run(ws);
        &ws.outputs
    }

    /// Evaluate with the inputs already in [`Workspace::inputs_mut`]; the outputs are in
    /// [`Workspace::outputs`]. Allocates nothing.
    pub fn evaluate_workspace(&self, ws: &mut Workspace) {
        self.fit(ws);
        self.run(ws);
    }

    fn fit(&self, ws: &mut Workspace) {
        if ws.values.len() != self.variables.len()
            || ws.inputs.len() != self.inputs.len()
            || ws.outputs.len() != self.outputs.len()
            || ws.located.len() != self.axes.len()
        {
            *ws = self.workspace();
        }
    }

    fn run(&self, ws: &mut Workspace) {
        for (port, &x) in self.inputs.iter().zip(&ws.inputs) {
            ws.values[port.variable] = limit(x, self.limits[port.variable]);
        }
        for step in &self.steps {
            let (var, x) = match step {
                Step::Calculate { var, expr } => (*var, expr.eval(&ws.values)),
                Step::Locate { slot } => {
                    let axis = &self.axes[*slot];
                    ws.located[*slot] = axis.locate(ws.values[axis.var]);
                    continue;
                }
                Step::LookUp { var, lookup } => (*var, self.lookups[*lookup].eval(&ws.located)),
            };
            ws.values[var] = limit(x, self.limits[var]);
        }
        for &(out, var) in &self.output_copies {
            ws.outputs[out] = ws.values[var];
        }
    }
}

fn port_index(ports: &[Port], key: &str) -> Option<usize> {
    ports
        .iter()
        .position(|p| p.var_id == key)
        .or_else(|| ports.iter().position(|p| p.name == key))
}
