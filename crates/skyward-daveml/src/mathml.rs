//! MathML-content `calculation`s → [`Expr`] (DAVE-ML 2.0 §"calculation"; MathML 2 content
//! markup).
//!
//! Supported: `cn` (`real`, `integer`, `e-notation` and `rational` with `<sep/>`), `ci`, the
//! constants `pi`, `exponentiale`, `true`, `false`; `apply` with `plus`, `times`, `min`, `max`,
//! `and`, `or`, `xor` (n-ary), `minus` (unary or binary), `divide`, `power`, `rem`, `quotient`,
//! the relations `lt`, `leq`, `gt`, `geq`, `eq`, `neq`, the functions `abs`, `sin`, `cos`,
//! `tan`, `sec`, `csc`, `cot`, `arcsin`, `arccos`, `arctan`, `sinh`, `cosh`, `tanh`, `exp`,
//! `ln`, `log` (optional `logbase`, default 10), `root` (optional `degree`, default 2),
//! `floor`, `ceiling`, `not`, and the DAVE-ML `csymbol` `atan2` (first argument y, second x);
//! `piecewise` / `piece` / `otherwise`, directly or as the operator of an `apply` (as the
//! F-16 files write it). Anything else is [`Problem::UnsupportedElement`] at that element.

use crate::error::{DaveError, Problem};
use crate::expr::{Expr, Func1, Func2, FuncN};
use crate::xml::{child, elements, text_of, Source};
use roxmltree::Node;

/// Compiles MathML nodes, resolving each `ci` through `lookup` (varID → variable index).
pub(crate) struct MathReader<'s, 'a, 'i> {
    pub src: Source<'a, 'i>,
    pub lookup: &'s dyn Fn(&str) -> Option<usize>,
}

impl MathReader<'_, '_, '_> {
    /// The expression of a `calculation` element (its single `math` child's single element).
    pub fn calculation(&self, calculation: Node) -> Result<Expr, DaveError> {
        let math = self.src.child(calculation, "math")?;
        let mut items = elements(math);
        let first = items.next().ok_or_else(|| {
            self.src
                .error(math, Problem::MissingElement { child: "apply" })
        })?;
        if let Some(extra) = items.next() {
            return Err(self.src.error(
                extra,
                Problem::UnsupportedElement {
                    name: format!(
                        "{} (a second expression in one <math>)",
                        extra.tag_name().name()
                    ),
                },
            ));
        }
        self.expr(first)
    }

    fn expr(&self, node: Node) -> Result<Expr, DaveError> {
        let e = match node.tag_name().name() {
            "cn" => Expr::Const(self.cn(node)?),
            "ci" => {
                let id = text_of(node);
                let id = id.trim();
                match (self.lookup)(id) {
                    Some(i) => Expr::Var(i),
                    None => {
                        return Err(self.src.error(
                            node,
                            Problem::UnknownVariable {
                                var_id: id.to_string(),
                            },
                        ))
                    }
                }
            }
            "pi" => Expr::Const(std::f64::consts::PI),
            "exponentiale" => Expr::Const(std::f64::consts::E),
            "true" => Expr::Const(1.0),
            "false" => Expr::Const(0.0),
            "apply" => self.apply(node)?,
            "piecewise" => self.piecewise(node)?,
            other => return Err(self.unsupported(node, other)),
        };
        Ok(e.folded())
    }

    fn unsupported(&self, node: Node, name: &str) -> DaveError {
        self.src.error(
            node,
            Problem::UnsupportedElement {
                name: name.to_string(),
            },
        )
    }

    /// A `cn` number: plain, or `e-notation` / `rational` with a `<sep/>`.
    fn cn(&self, node: Node) -> Result<f64, DaveError> {
        let kind = node.attribute("type").unwrap_or("real");
        let parts: Vec<String> = node
            .children()
            .filter(|n| n.is_text())
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .filter(|t| !t.is_empty())
            .collect();
        let bad = || {
            self.src.error(
                node,
                Problem::BadNumber {
                    text: parts.join(" <sep/> "),
                },
            )
        };
        let num = |t: &str| crate::xml::parse_number(t);
        match (kind, parts.as_slice()) {
            ("real" | "integer" | "double", [t]) => num(t).ok_or_else(bad),
            ("e-notation", [m, e]) => match (num(m), num(e)) {
                (Some(m), Some(e)) => Ok(m * 10f64.powf(e)),
                _ => Err(bad()),
            },
            ("rational", [n, d]) => match (num(n), num(d)) {
                (Some(n), Some(d)) if d != 0.0 => Ok(n / d),
                _ => Err(bad()),
            },
            ("real" | "integer" | "double" | "e-notation" | "rational", _) => Err(bad()),
            (other, _) => Err(self.src.error(
                node,
                Problem::BadAttribute {
                    attribute: "type",
                    value: other.to_string(),
                    supported: "real, integer, double, e-notation, rational",
                },
            )),
        }
    }

    fn apply(&self, node: Node) -> Result<Expr, DaveError> {
        let mut items = elements(node);
        let op = items.next().ok_or_else(|| {
            self.src
                .error(node, Problem::MissingElement { child: "operator" })
        })?;
        let name = op.tag_name().name();
        // Qualifiers (`logbase`, `degree`) are not arguments.
        let rest: Vec<Node> = items.collect();
        let qualifier = |q: &str| rest.iter().find(|n| n.tag_name().name() == q).copied();
        let args: Vec<Node> = rest
            .iter()
            .copied()
            .filter(|n| !matches!(n.tag_name().name(), "logbase" | "degree"))
            .collect();
        let arity = |expected: &'static str, ok: bool| -> Result<(), DaveError> {
            if ok {
                Ok(())
            } else {
                Err(self.src.error(
                    op,
                    Problem::Arity {
                        operator: name.to_string(),
                        expected,
                        found: args.len(),
                    },
                ))
            }
        };
        let one = |f: Func1| -> Result<Expr, DaveError> {
            arity("1", args.len() == 1)?;
            Ok(Expr::Unary(f, Box::new(self.expr(args[0])?)))
        };
        let two = |f: Func2| -> Result<Expr, DaveError> {
            arity("2", args.len() == 2)?;
            Ok(Expr::Binary(
                f,
                Box::new(self.expr(args[0])?),
                Box::new(self.expr(args[1])?),
            ))
        };
        let many = |f: FuncN| -> Result<Expr, DaveError> {
            arity("at least 1", !args.is_empty())?;
            let mut list = args
                .iter()
                .map(|a| self.expr(*a))
                .collect::<Result<Vec<_>, _>>()?;
            // One argument: the argument itself; two of `plus`/`times`: a binary node (same
            // operation, no loop); else the n-ary fold, left to right.
            Ok(match (f, list.len()) {
                (FuncN::Sum | FuncN::Product | FuncN::Min | FuncN::Max, 1) => list.remove(0),
                (FuncN::Sum | FuncN::Product, 2) => {
                    let b = list.pop().map(Box::new);
                    let a = list.pop().map(Box::new);
                    match (a, b) {
                        (Some(a), Some(b)) if f == FuncN::Sum => Expr::Binary(Func2::Add, a, b),
                        (Some(a), Some(b)) => Expr::Binary(Func2::Mul, a, b),
                        _ => Expr::Nary(f, list),
                    }
                }
                _ => Expr::Nary(f, list),
            })
        };
        match name {
            "plus" => many(FuncN::Sum),
            "times" => many(FuncN::Product),
            "min" => many(FuncN::Min),
            "max" => many(FuncN::Max),
            "and" => many(FuncN::And),
            "or" => many(FuncN::Or),
            "xor" => many(FuncN::Xor),
            "minus" => match args.len() {
                1 => one(Func1::Neg),
                _ => {
                    arity("1 or 2", args.len() == 2)?;
                    two(Func2::Sub)
                }
            },
            "divide" => two(Func2::Div),
            "power" => two(Func2::Pow),
            "rem" => two(Func2::Rem),
            "quotient" => two(Func2::Quotient),
            "lt" => two(Func2::Lt),
            "leq" => two(Func2::Leq),
            "gt" => two(Func2::Gt),
            "geq" => two(Func2::Geq),
            "eq" => two(Func2::Eq),
            "neq" => two(Func2::Neq),
            "abs" => one(Func1::Abs),
            "sin" => one(Func1::Sin),
            "cos" => one(Func1::Cos),
            "tan" => one(Func1::Tan),
            "sec" => one(Func1::Sec),
            "csc" => one(Func1::Csc),
            "cot" => one(Func1::Cot),
            "arcsin" => one(Func1::Asin),
            "arccos" => one(Func1::Acos),
            "arctan" => one(Func1::Atan),
            "sinh" => one(Func1::Sinh),
            "cosh" => one(Func1::Cosh),
            "tanh" => one(Func1::Tanh),
            "exp" => one(Func1::Exp),
            "ln" => one(Func1::Ln),
            "floor" => one(Func1::Floor),
            "ceiling" => one(Func1::Ceil),
            "not" => one(Func1::Not),
            "log" | "root" => {
                arity("1", args.len() == 1)?;
                let (q, default, f) = if name == "log" {
                    ("logbase", 10.0, Func2::LogBase)
                } else {
                    ("degree", 2.0, Func2::Root)
                };
                let base = match qualifier(q) {
                    Some(qn) => {
                        let inner = elements(qn).next().ok_or_else(|| {
                            self.src.error(qn, Problem::MissingElement { child: "cn" })
                        })?;
                        self.expr(inner)?
                    }
                    None => Expr::Const(default),
                };
                let x = self.expr(args[0])?;
                if f == Func2::Root && base == Expr::Const(2.0) {
                    Ok(Expr::Unary(Func1::Sqrt, Box::new(x)))
                } else {
                    Ok(Expr::Binary(f, Box::new(base), Box::new(x)))
                }
            }
            "csymbol" => {
                let text = text_of(op);
                let url = op.attribute("definitionURL").unwrap_or("");
                if text.trim() == "atan2" || url.ends_with("#atan2") {
                    two(Func2::Atan2)
                } else {
                    Err(self.unsupported(op, &format!("csymbol `{}`", text.trim())))
                }
            }
            // `<apply><piecewise>…</piecewise></apply>`, as the F-16 files write it.
            "piecewise" if args.is_empty() => self.piecewise(op),
            other => Err(self.unsupported(op, other)),
        }
    }

    fn piecewise(&self, node: Node) -> Result<Expr, DaveError> {
        let mut pieces = Vec::new();
        let mut otherwise = None;
        for item in elements(node) {
            match item.tag_name().name() {
                "piece" => {
                    let parts: Vec<Node> = elements(item).collect();
                    if parts.len() != 2 {
                        return Err(self.src.error(
                            item,
                            Problem::Arity {
                                operator: "piece".to_string(),
                                expected: "2 (value, condition)",
                                found: parts.len(),
                            },
                        ));
                    }
                    pieces.push((self.expr(parts[0])?, self.expr(parts[1])?));
                }
                "otherwise" if otherwise.is_none() => {
                    let inner = elements(item).next().ok_or_else(|| {
                        self.src
                            .error(item, Problem::MissingElement { child: "apply" })
                    })?;
                    otherwise = Some(Box::new(self.expr(inner)?));
                }
                other => return Err(self.unsupported(item, other)),
            }
        }
        if pieces.is_empty() && otherwise.is_none() {
            return Err(self
                .src
                .error(node, Problem::MissingElement { child: "piece" }));
        }
        Ok(Expr::Piecewise(pieces, otherwise))
    }
}

/// Whether `node` has a `calculation` child.
pub(crate) fn calculation_of<'n, 'i>(node: Node<'n, 'i>) -> Option<Node<'n, 'i>> {
    child(node, "calculation")
}
