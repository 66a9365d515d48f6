//! DAVE-ML 2.0 document → [`Model`]: the definitions are read, every reference resolved to an
//! index, and the computed variables sorted into an evaluation order (depth-first topological
//! sort in file order, so the order is deterministic; a cycle is an error naming its chain).

use crate::check::read_check_data;
use crate::error::{DaveError, Problem};
use crate::expr::Expr;
use crate::mathml::{calculation_of, MathReader};
use crate::model::{Model, Port, Role, Step, Variable};
use crate::table::{Axis, Lookup};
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

/// A gridded table as defined (before a function gives it arguments).
struct TableDef {
    points: Vec<Vec<f64>>,
    values: Vec<f64>,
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
    let steps = order
        .into_iter()
        .filter_map(|var| match definitions[var].take() {
            Some(Definition::Calculation(expr)) => Some(Step::Calculate { var, expr }),
            Some(Definition::Function { lookup, .. }) => Some(Step::LookUp { var, lookup }),
            None => None,
        })
        .collect();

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
    let outputs = variables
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
    let limits = variables
        .iter()
        .map(|v| match (v.min_value, v.max_value) {
            (None, None) => None,
            (lo, hi) => Some((lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY))),
        })
        .collect();
    let max_dims = lookups.iter().map(Lookup::dims).max().unwrap_or(0);
    let mut model = Model {
        file: src.file.to_string(),
        name,
        variables,
        inputs,
        outputs,
        steps,
        lookups,
        limits,
        shots: Vec::new(),
        max_dims,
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

fn check_increasing(src: Source, node: Node, id: &str, points: &[f64]) -> Result<(), DaveError> {
    let detail = if points.is_empty() {
        Some("it has no values".to_string())
    } else {
        points
            .windows(2)
            .enumerate()
            .find(|(_, w)| w[1] <= w[0])
            .map(|(i, w)| format!("value {} at index {} follows {}", w[1], i + 1, w[0]))
    };
    match detail {
        None => Ok(()),
        Some(detail) => Err(src.error(
            node,
            Problem::BadBreakpoints {
                bp_id: id.to_string(),
                detail,
            },
        )),
    }
}

fn read_table(
    src: Source,
    node: Node,
    breakpoints: &HashMap<&str, (Vec<f64>, u32)>,
) -> Result<TableDef, DaveError> {
    let refs = src.child(node, "breakpointRefs")?;
    let mut points = Vec::new();
    for bp in elements(refs).filter(|n| n.tag_name().name() == "bpRef") {
        let id = src.attribute(bp, "bpID")?;
        match breakpoints.get(id) {
            Some((p, _)) => points.push(p.clone()),
            None => {
                return Err(src.error(
                    bp,
                    Problem::UnknownBreakpoint {
                        bp_id: id.to_string(),
                    },
                ))
            }
        }
    }
    let data = src.child(node, "dataTable")?;
    let values = src.numbers(data)?;
    let expected: usize = points.iter().map(Vec::len).product();
    if points.is_empty() || values.len() != expected {
        let table = node
            .attribute("gtID")
            .or(node.attribute("name"))
            .unwrap_or("")
            .to_string();
        let shape = points
            .iter()
            .map(|p| p.len().to_string())
            .collect::<Vec<_>>()
            .join(" × ");
        return Err(src.error(
            node,
            Problem::TableSize {
                table,
                expected,
                found: values.len(),
                shape,
            },
        ));
    }
    Ok(TableDef { points, values })
}

/// Limits and extrapolation of one `independentVarRef` / `independentVarPts`.
fn read_axis(
    src: Source,
    node: Node,
    lookup_var: &dyn Fn(&str) -> Option<usize>,
    points: Vec<f64>,
) -> Result<Axis, DaveError> {
    let id = src.attribute(node, "varID")?;
    let var = lookup_var(id).ok_or_else(|| {
        src.error(
            node,
            Problem::UnknownVariable {
                var_id: id.to_string(),
            },
        )
    })?;
    let min = src
        .number_attribute(node, "min")?
        .unwrap_or(f64::NEG_INFINITY);
    let max = src.number_attribute(node, "max")?.unwrap_or(f64::INFINITY);
    if min > max {
        return Err(src.error(node, Problem::MinAboveMax { min, max }));
    }
    let (extrapolate_low, extrapolate_high) =
        match node.attribute("extrapolate").unwrap_or("neither") {
            "neither" => (false, false),
            "min" => (true, false),
            "max" => (false, true),
            "both" => (true, true),
            other => {
                return Err(src.error(
                    node,
                    Problem::BadAttribute {
                        attribute: "extrapolate",
                        value: other.to_string(),
                        supported: "neither, min, max, both",
                    },
                ))
            }
        };
    match node.attribute("interpolate").unwrap_or("linear") {
        "linear" => {}
        other => {
            return Err(src.error(
                node,
                Problem::BadAttribute {
                    attribute: "interpolate",
                    value: other.to_string(),
                    supported: "linear",
                },
            ))
        }
    }
    Ok(Axis {
        var,
        points,
        min,
        max,
        extrapolate_low,
        extrapolate_high,
    })
}

/// A `function`: its dependent variable and its compiled look-up.
fn read_function(
    src: Source,
    node: Node,
    lookup_var: &dyn Fn(&str) -> Option<usize>,
    breakpoints: &HashMap<&str, (Vec<f64>, u32)>,
    tables: &HashMap<&str, (TableDef, u32)>,
) -> Result<(usize, Lookup), DaveError> {
    let var_of = |n: Node| -> Result<usize, DaveError> {
        let id = src.attribute(n, "varID")?;
        lookup_var(id).ok_or_else(|| {
            src.error(
                n,
                Problem::UnknownVariable {
                    var_id: id.to_string(),
                },
            )
        })
    };
    // Simple form: one independentVarPts and a dependentVarPts.
    if let Some(dep) = child(node, "dependentVarPts") {
        let indeps: Vec<Node> = elements(node)
            .filter(|n| n.tag_name().name() == "independentVarPts")
            .collect();
        if indeps.len() != 1 {
            return Err(src.error(
                node,
                Problem::DimensionMismatch {
                    refs: indeps.len(),
                    dims: 1,
                },
            ));
        }
        let points = src.numbers(indeps[0])?;
        check_increasing(
            src,
            indeps[0],
            indeps[0].attribute("varID").unwrap_or(""),
            &points,
        )?;
        let values = src.numbers(dep)?;
        if values.len() != points.len() {
            return Err(src.error(
                dep,
                Problem::TableSize {
                    table: node.attribute("name").unwrap_or("").to_string(),
                    expected: points.len(),
                    found: values.len(),
                    shape: points.len().to_string(),
                },
            ));
        }
        let axis = read_axis(src, indeps[0], lookup_var, points)?;
        return Ok((var_of(dep)?, Lookup::new(vec![axis], values)));
    }
    let dep = src.child(node, "dependentVarRef")?;
    let var = var_of(dep)?;
    let defn = src.child(node, "functionDefn")?;
    let table_node = elements(defn).next().ok_or_else(|| {
        src.error(
            defn,
            Problem::MissingElement {
                child: "griddedTableDef",
            },
        )
    })?;
    let local;
    let table = match table_node.tag_name().name() {
        "griddedTableRef" => {
            let id = src.attribute(table_node, "gtID")?;
            &tables
                .get(id)
                .ok_or_else(|| {
                    src.error(
                        table_node,
                        Problem::UnknownTable {
                            gt_id: id.to_string(),
                        },
                    )
                })?
                .0
        }
        "griddedTableDef" => match table_node.attribute("gtID").and_then(|id| tables.get(id)) {
            Some((t, _)) => t,
            None => {
                local = read_table(src, table_node, breakpoints)?;
                &local
            }
        },
        other => {
            return Err(src.error(
                table_node,
                Problem::UnsupportedElement {
                    name: other.to_string(),
                },
            ))
        }
    };
    let refs: Vec<Node> = elements(node)
        .filter(|n| n.tag_name().name() == "independentVarRef")
        .collect();
    if refs.len() != table.points.len() {
        return Err(src.error(
            node,
            Problem::DimensionMismatch {
                refs: refs.len(),
                dims: table.points.len(),
            },
        ));
    }
    let axes = refs
        .iter()
        .zip(&table.points)
        .map(|(r, p)| read_axis(src, *r, lookup_var, p.clone()))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((var, Lookup::new(axes, table.values.clone())))
}

/// Depth-first post-order over the dependencies, roots in file order.
fn topological_order(
    src: Source,
    nodes: &[Node],
    variables: &[Variable],
    deps: &[Vec<usize>],
) -> Result<Vec<usize>, DaveError> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut mark = vec![Mark::New; variables.len()];
    let mut order = Vec::with_capacity(variables.len());
    // Explicit stack of (variable, next dependency to visit), so deep chains cannot overflow.
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for root in 0..variables.len() {
        if mark[root] != Mark::New {
            continue;
        }
        stack.push((root, 0));
        mark[root] = Mark::Open;
        while let Some(&mut (v, ref mut next)) = stack.last_mut() {
            if let Some(&d) = deps[v].get(*next) {
                *next += 1;
                match mark[d] {
                    Mark::Done => {}
                    Mark::New => {
                        mark[d] = Mark::Open;
                        stack.push((d, 0));
                    }
                    Mark::Open => {
                        let start = stack.iter().position(|&(s, _)| s == d).unwrap_or(0);
                        let mut chain: Vec<String> = stack[start..]
                            .iter()
                            .map(|&(s, _)| variables[s].var_id.clone())
                            .collect();
                        chain.push(variables[d].var_id.clone());
                        return Err(src.error(nodes[d], Problem::Cycle { chain }));
                    }
                }
            } else {
                mark[v] = Mark::Done;
                order.push(v);
                stack.pop();
            }
        }
    }
    Ok(order)
}
