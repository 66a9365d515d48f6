//! The evaluation order: a depth-first topological sort of the variables' dependencies,
//! roots in file order (so the order is deterministic); a cycle is an error naming its chain.

use crate::error::{DaveError, Problem};
use crate::model::Variable;
use crate::xml::Source;
use roxmltree::Node;

/// Depth-first post-order over the dependencies, roots in file order.
pub(crate) fn topological_order(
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
