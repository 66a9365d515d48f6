//! DAVE-ML 2.0 document → [`Model`]: the variables are read, every reference resolved to an
//! index (tables and functions in `function`), the computed variables put in their evaluation
//! order (`order`), and the inputs, outputs and steps assembled.

use crate::check::read_check_data;
use crate::error::{DaveError, Problem};
use crate::expr::Expr;
use crate::function::{check_increasing, read_function, read_table, TableDef};
use crate::mathml::{calculation_of, MathReader};
use crate::model::{Model, Port, Role, Step, Variable};
use crate::order::topological_order;
use crate::table::Axis;
use crate::xml::{self, child, elements, Source};
use roxmltree::Node;
use std::collections::HashMap;
use std::path::Path;

impl Model {
    /// Read and compile the DAVE-ML file at `path`. Errors name the file (as given), line and
    /// element.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Model, DaveError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| DaveError::Io {
            file: file.clone(),
            source,
        })?;
        Model::from_str(&text, &file)
    }

    /// Read and compile DAVE-ML `text`; `file_name` is used in error messages.
    pub fn from_str(text: &str, file_name: &str) -> Result<Model, DaveError> {
        let doc = xml::parse(text, file_name)?;
        let src = Source {
            doc: &doc,
            file: file_name,
        };
        read_model(src)
    }
}

/// What computes a variable.
enum Definition {
    Calculation(Expr),
    Function { lookup: usize, name: String },
}

impl Definition {
    fn describe(&self) -> String {
        match self {
            Definition::Calculation(_) => "its calculation".to_string(),
            Definition::Function { name, .. } => format!("function `{name}`"),
        }
    }
}

fn read_model(src: Source) -> Result<Model, DaveError> {
    let root = src.doc.root_element();
    if root.tag_name().name() != "DAVEfunc" {
        return Err(src.error(
            root,
            Problem::NotDaveFunc {
                found: root.tag_name().name().to_string(),
            },
        ));
    }
    let mut name = String::new();
    let mut var_nodes = Vec::new();
    let mut bp_nodes = Vec::new();
    let mut table_nodes = Vec::new();
    let mut function_nodes = Vec::new();
    let mut check_nodes = Vec::new();
    for node in elements(root) {
        match node.tag_name().name() {
            "fileHeader" => name = node.attribute("name").unwrap_or("").to_string(),
            "variableDef" => var_nodes.push(node),
            "breakpointDef" => bp_nodes.push(node),
            "griddedTableDef" => table_nodes.push(node),
            "function" => function_nodes.push(node),
            "checkData" => check_nodes.push(node),
            other => {
                return Err(src.error(
                    node,
                    Problem::UnsupportedElement {
                        name: other.to_string(),
                    },
                ))
            }
        }
    }

    // Variables and their ids.
    let mut variables = Vec::with_capacity(var_nodes.len());
    let mut index: HashMap<&str, usize> = HashMap::new();
    for &node in &var_nodes {
        let v = read_variable(src, node)?;
        if let Some(&first) = index.get(v.var_id.as_str()) {
            return Err(src.error(
                node,
                Problem::Duplicate {
                    kind: "varID",
                    id: v.var_id,
                    first_line: variables_line(&variables, first),
                },
            ));
        }
        index.insert(src.attribute(node, "varID")?, variables.len());
        variables.push(v);
    }
    let lookup_var = |id: &str| index.get(id).copied();

    // Breakpoint sets, then tables (top-level and nested in functions, by gtID).
    let mut breakpoints: HashMap<&str, (Vec<f64>, u32)> = HashMap::new();
    for &node in &bp_nodes {
        let id = src.attribute(node, "bpID")?;
        if let Some((_, first_line)) = breakpoints.get(id) {
            return Err(src.error(
                node,
                Problem::Duplicate {
                    kind: "bpID",
                    id: id.to_string(),
                    first_line: *first_line,
                },
            ));
        }
        let points = src.numbers(src.child(node, "bpVals")?)?;
        check_increasing(src, node, id, &points)?;
        breakpoints.insert(id, (points, src.line(node)));
    }
    for function in &function_nodes {
        if let Some(defn) = child(*function, "functionDefn") {
            table_nodes.extend(elements(defn).filter(|n| n.tag_name().name() == "griddedTableDef"));
        }
    }
    let mut tables: HashMap<&str, (TableDef, u32)> = HashMap::new();
    for &node in &table_nodes {
        let Some(id) = node.attribute("gtID") else {
            // No reference can reach it; checked all the same (a function reads its own).
            read_table(src, node, &breakpoints)?;
            continue;
        };
        if let Some((_, first_line)) = tables.get(id) {
            return Err(src.error(
                node,
                Problem::Duplicate {
                    kind: "gtID",
                    id: id.to_string(),
                    first_line: *first_line,
                },
            ));
        }
        tables.insert(id, (read_table(src, node, &breakpoints)?, src.line(node)));
    }

    // What computes each variable.
    let mut definitions: Vec<Option<Definition>> = (0..variables.len()).map(|_| None).collect();
    let math = MathReader {
        src,
        lookup: &lookup_var,
    };
    for (i, &node) in var_nodes.iter().enumerate() {
        if let Some(calc) = calculation_of(node) {
            definitions[i] = Some(Definition::Calculation(math.calculation(calc)?));
        }
    }
    let mut lookups = Vec::new();
    for &node in &function_nodes {
        let (var, lookup) = read_function(src, node, &lookup_var, &breakpoints, &tables)?;
        let name = node.attribute("name").unwrap_or("").to_string();
        let def = Definition::Function {
            lookup: lookups.len(),
            name,
        };
        if let Some(first) = &definitions[var] {
            return Err(src.error(
                node,
                Problem::ComputedTwice {
                    var_id: variables[var].var_id.clone(),
                    first: first.describe(),
                    second: def.describe(),
                },
            ));
        }
        definitions[var] = Some(def);
        lookups.push(lookup);
    }

    for (v, def) in variables.iter_mut().zip(&definitions) {
        v.role = match def {
            Some(Definition::Calculation(_)) => Role::Calculated,
            Some(Definition::Function { .. }) => Role::Tabulated,
            None if v.is_input_flag || v.initial_value.is_none() => Role::Input,
            None => Role::Constant,
        };
    }

    // Dependencies and the evaluation order.
    let deps: Vec<Vec<usize>> = definitions
        .iter()
        .map(|d| {
            let mut out = Vec::new();
            match d {
                Some(Definition::Calculation(e)) => e.for_each_var(&mut |i| out.push(i)),
                Some(Definition::Function { lookup, .. }) => {
                    out.extend(lookups[*lookup].axes.iter().map(|a: &Axis| a.var))
                }
                None => {}
            }
            out
        })
        .collect();
    let order = topological_order(src, &var_nodes, &variables, &deps)?;
    let mut axes = Vec::new();
    let mut steps = Vec::new();
    for var in order {
        match definitions[var].take() {
            Some(Definition::Calculation(expr)) => steps.push(Step::Calculate { var, expr }),
            Some(Definition::Function { lookup, .. }) => {
                let known = axes.len();
                lookups[lookup].share_axes(&mut axes);
                steps.extend((known..axes.len()).map(|slot| Step::Locate { slot }));
                steps.push(Step::LookUp { var, lookup });
            }
            None => {}
        }
    }

    let port = |(i, v): (usize, &Variable)| Port {
        var_id: v.var_id.clone(),
        name: v.name.clone(),
        units: v.units.clone(),
        variable: i,
    };
    let inputs = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.role == Role::Input)
        .map(port)
        .collect();
    let flagged = variables.iter().any(|v| v.is_output_flag);
    let read: Vec<bool> = {
        let mut read = vec![false; variables.len()];
        deps.iter().flatten().for_each(|&i| read[i] = true);
        read
    };
    let outputs: Vec<Port> = variables
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            if flagged {
                v.is_output_flag
            } else {
                v.role != Role::Input && !read[*i]
            }
        })
        .map(port)
        .collect();
    let output_copies = outputs
        .iter()
        .enumerate()
        .filter(|(_, p): &(usize, &Port)| variables[p.variable].role != Role::Constant)
        .map(|(k, p)| (k, p.variable))
        .collect();
    let limits = variables
        .iter()
        .map(|v| match (v.min_value, v.max_value) {
            (None, None) => None,
            (lo, hi) => Some((lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY))),
        })
        .collect();
    let mut model = Model {
        file: src.file.to_string(),
        name,
        variables,
        inputs,
        outputs,
        output_copies,
        steps,
        lookups,
        axes,
        limits,
        shots: Vec::new(),
    };
    for node in check_nodes {
        let shots = read_check_data(src, node, &model)?;
        model.shots.extend(shots);
    }
    Ok(model)
}

fn variables_line(variables: &[Variable], i: usize) -> u32 {
    variables[i].line
}

fn read_variable(src: Source, node: Node) -> Result<Variable, DaveError> {
    let var_id = src.attribute(node, "varID")?.to_string();
    let min_value = src.number_attribute(node, "minValue")?;
    let max_value = src.number_attribute(node, "maxValue")?;
    if let (Some(min), Some(max)) = (min_value, max_value) {
        if min > max {
            return Err(src.error(node, Problem::MinAboveMax { min, max }));
        }
    }
    Ok(Variable {
        name: node.attribute("name").unwrap_or(&var_id).to_string(),
        var_id,
        units: node.attribute("units").unwrap_or("").to_string(),
        initial_value: src.number_attribute(node, "initialValue")?,
        min_value,
        max_value,
        is_input_flag: child(node, "isInput").is_some(),
        is_output_flag: child(node, "isOutput").is_some(),
        is_std_aiaa: child(node, "isStdAIAA").is_some(),
        role: Role::Input,
        line: src.line(node),
    })
}
