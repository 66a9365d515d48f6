//! `breakpointDef`, `griddedTableDef` and `function` elements → [`Lookup`]s: breakpoint sets
//! checked strictly increasing, table sizes checked against their breakpoints, each function's
//! arguments with their limits, extrapolation and interpolation rules.

use crate::error::{DaveError, Problem};
use crate::table::{Axis, Interpolation, Lookup};
use crate::xml::{child, elements, Source};
use roxmltree::Node;
use std::collections::HashMap;

/// A gridded table as defined (before a function gives it arguments).
pub(crate) struct TableDef {
    /// Breakpoints of each dimension, in `bpRef` order.
    pub points: Vec<Vec<f64>>,
    /// Values, last dimension fastest.
    pub values: Vec<f64>,
}

/// An error unless `points` is non-empty and strictly increasing.
pub(crate) fn check_increasing(
    src: Source,
    node: Node,
    id: &str,
    points: &[f64],
) -> Result<(), DaveError> {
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

/// A `griddedTableDef`: its breakpoint sets (by `bpRef`) and `dataTable`, sizes checked.
pub(crate) fn read_table(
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

/// Limits, extrapolation and interpolation of one `independentVarRef` / `independentVarPts`.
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
    let interpolation = match node.attribute("interpolate").unwrap_or("linear") {
        "linear" => Interpolation::Linear,
        "floor" => Interpolation::Floor,
        "ceiling" => Interpolation::Ceiling,
        other => {
            return Err(src.error(
                node,
                Problem::BadAttribute {
                    attribute: "interpolate",
                    value: other.to_string(),
                    supported: "linear, floor, ceiling",
                },
            ))
        }
    };
    Ok(Axis {
        var,
        points,
        min,
        max,
        extrapolate_low,
        extrapolate_high,
        interpolation,
    })
}

/// A `function`: its dependent variable and its compiled look-up.
pub(crate) fn read_function(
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
