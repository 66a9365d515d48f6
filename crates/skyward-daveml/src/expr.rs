//! Compiled expression trees: MathML calculations with every variable reference resolved to
//! an index into the workspace's value vector.
//!
//! Booleans are numbers, as MathML-in-DAVE-ML uses them: a relation (`lt`, `eq`, …) or a
//! logical operator yields 1.0 (true) or 0.0 (false); any value other than 0.0 counts as true
//! in a condition. A `piecewise` with no true `piece` and no `otherwise` yields NaN (MathML
//! leaves it undefined), so the caller's finiteness check catches it. Sub-trees without a
//! variable are folded to constants when the model is compiled (the same operations in the
//! same order, so folding never changes a value). Evaluation is recursive over boxes and
//! allocates nothing.

/// One-argument functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Func1 {
    Neg,
    Abs,
    Sin,
    Cos,
    Tan,
    Sec,
    Csc,
    Cot,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Ln,
    Sqrt,
    Floor,
    Ceil,
    Not,
}

/// Two-argument functions (`a op b` in argument order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Func2 {
    /// `plus` of two arguments (as a binary node: no loop).
    Add,
    /// `times` of two arguments.
    Mul,
    Sub,
    Div,
    Pow,
    /// `atan2(a, b)`: the angle of the point (x = b, y = a), rad, as C's `atan2(y, x)`.
    Atan2,
    /// Remainder with the sign of `a` (C `fmod`).
    Rem,
    /// `trunc(a / b)`.
    Quotient,
    /// `log_a(b)` (`log` with a `logbase` a).
    LogBase,
    /// `b^(1/a)` (`root` with a `degree` a).
    Root,
    Lt,
    Leq,
    Gt,
    Geq,
    Eq,
    Neq,
}

/// N-ary operators (at least one argument).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FuncN {
    Sum,
    Product,
    Min,
    Max,
    And,
    Or,
    Xor,
}

/// An expression over the model's variables.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Expr {
    Const(f64),
    Var(usize),
    Unary(Func1, Box<Expr>),
    Binary(Func2, Box<Expr>, Box<Expr>),
    Nary(FuncN, Vec<Expr>),
    /// `(value, condition)` pairs tried in order, then the `otherwise` value.
    Piecewise(Vec<(Expr, Expr)>, Option<Box<Expr>>),
}

#[inline]
fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

#[inline]
fn is_true(x: f64) -> bool {
    x != 0.0
}

/// A sub-expression's value, with constants and variables (most of the leaves) read inline
/// instead of through a recursive call.
#[inline(always)]
fn arg(e: &Expr, values: &[f64]) -> f64 {
    match e {
        Expr::Const(c) => *c,
        Expr::Var(i) => values[*i],
        _ => e.eval(values),
    }
}

impl Expr {
    /// The expression's value with variable `i` taking `values[i]`.
    pub fn eval(&self, values: &[f64]) -> f64 {
        match self {
            Expr::Const(c) => *c,
            Expr::Var(i) => values[*i],
            Expr::Unary(f, a) => {
                let a = arg(a, values);
                match f {
                    Func1::Neg => -a,
                    Func1::Abs => a.abs(),
                    Func1::Sin => a.sin(),
                    Func1::Cos => a.cos(),
                    Func1::Tan => a.tan(),
                    Func1::Sec => 1.0 / a.cos(),
                    Func1::Csc => 1.0 / a.sin(),
                    Func1::Cot => 1.0 / a.tan(),
                    Func1::Asin => a.asin(),
                    Func1::Acos => a.acos(),
                    Func1::Atan => a.atan(),
                    Func1::Sinh => a.sinh(),
                    Func1::Cosh => a.cosh(),
                    Func1::Tanh => a.tanh(),
                    Func1::Exp => a.exp(),
                    Func1::Ln => a.ln(),
                    Func1::Sqrt => a.sqrt(),
                    Func1::Floor => a.floor(),
                    Func1::Ceil => a.ceil(),
                    Func1::Not => truth(!is_true(a)),
                }
            }
            Expr::Binary(f, a, b) => {
                let a = arg(a, values);
                let b = arg(b, values);
                match f {
                    Func2::Add => a + b,
                    Func2::Mul => a * b,
                    Func2::Sub => a - b,
                    Func2::Div => a / b,
                    Func2::Pow => a.powf(b),
                    Func2::Atan2 => a.atan2(b),
                    Func2::Rem => a % b,
                    Func2::Quotient => (a / b).trunc(),
                    Func2::LogBase => b.ln() / a.ln(),
                    Func2::Root => b.powf(1.0 / a),
                    Func2::Lt => truth(a < b),
                    Func2::Leq => truth(a <= b),
                    Func2::Gt => truth(a > b),
                    Func2::Geq => truth(a >= b),
                    Func2::Eq => truth(a == b),
                    Func2::Neq => truth(a != b),
                }
            }
            Expr::Nary(f, args) => {
                let mut it = args.iter().map(|e| arg(e, values));
                let first = it.next().unwrap_or(f64::NAN);
                match f {
                    FuncN::Sum => it.fold(first, |s, x| s + x),
                    FuncN::Product => it.fold(first, |s, x| s * x),
                    FuncN::Min => it.fold(first, f64::min),
                    FuncN::Max => it.fold(first, f64::max),
                    FuncN::And => truth(it.fold(is_true(first), |s, x| s & is_true(x))),
                    FuncN::Or => truth(it.fold(is_true(first), |s, x| s | is_true(x))),
                    FuncN::Xor => truth(it.fold(is_true(first), |s, x| s ^ is_true(x))),
                }
            }
            Expr::Piecewise(pieces, otherwise) => {
                for (value, condition) in pieces {
                    if is_true(arg(condition, values)) {
                        return arg(value, values);
                    }
                }
                match otherwise {
                    Some(e) => arg(e, values),
                    None => f64::NAN,
                }
            }
        }
    }

    /// Whether the expression references no variable.
    fn is_constant(&self) -> bool {
        match self {
            Expr::Const(_) => true,
            Expr::Var(_) => false,
            Expr::Unary(_, a) => a.is_constant(),
            Expr::Binary(_, a, b) => a.is_constant() && b.is_constant(),
            Expr::Nary(_, args) => args.iter().all(Expr::is_constant),
            Expr::Piecewise(pieces, otherwise) => {
                pieces
                    .iter()
                    .all(|(v, c)| v.is_constant() && c.is_constant())
                    && match otherwise {
                        Some(e) => e.is_constant(),
                        None => true,
                    }
            }
        }
    }

    /// The expression, or its value as a constant when it references no variable.
    pub fn folded(self) -> Expr {
        if !matches!(self, Expr::Const(_)) && self.is_constant() {
            Expr::Const(self.eval(&[]))
        } else {
            self
        }
    }

    /// Calls `f` with every variable index the expression reads.
    pub fn for_each_var(&self, f: &mut impl FnMut(usize)) {
        match self {
            Expr::Const(_) => {}
            Expr::Var(i) => f(*i),
            Expr::Unary(_, a) => a.for_each_var(f),
            Expr::Binary(_, a, b) => {
                a.for_each_var(f);
                b.for_each_var(f);
            }
            Expr::Nary(_, args) => args.iter().for_each(|e| e.for_each_var(f)),
            Expr::Piecewise(pieces, otherwise) => {
                for (v, c) in pieces {
                    v.for_each_var(f);
                    c.for_each_var(f);
                }
                if let Some(e) = otherwise {
                    e.for_each_var(f);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(i: usize) -> Box<Expr> {
        Box::new(Expr::Var(i))
    }

    #[test]
    fn relations_and_logic_are_one_and_zero() {
        let v = [1.0, 2.0];
        assert_eq!(Expr::Binary(Func2::Lt, var(0), var(1)).eval(&v), 1.0);
        assert_eq!(Expr::Binary(Func2::Geq, var(0), var(1)).eval(&v), 0.0);
        assert_eq!(Expr::Binary(Func2::Neq, var(0), var(1)).eval(&v), 1.0);
        let and = Expr::Nary(FuncN::And, vec![Expr::Var(0), Expr::Const(0.0)]);
        assert_eq!(and.eval(&v), 0.0);
        assert_eq!(Expr::Unary(Func1::Not, Box::new(and)).eval(&v), 1.0);
    }

    #[test]
    fn piecewise_takes_the_first_true_piece_else_otherwise_else_nan() {
        let cond = Expr::Binary(Func2::Lt, var(0), Box::new(Expr::Const(0.0)));
        let pw = Expr::Piecewise(vec![(Expr::Const(-1.0), cond.clone())], Some(var(0)));
        assert_eq!(pw.eval(&[-3.0]), -1.0);
        assert_eq!(pw.eval(&[3.0]), 3.0);
        let open = Expr::Piecewise(vec![(Expr::Const(-1.0), cond)], None);
        assert!(open.eval(&[3.0]).is_nan());
    }

    #[test]
    fn atan2_takes_y_then_x_and_folding_keeps_the_value() {
        let e = Expr::Binary(
            Func2::Atan2,
            Box::new(Expr::Const(1.0)),
            Box::new(Expr::Const(0.0)),
        );
        assert_eq!(e.clone().folded(), Expr::Const(std::f64::consts::FRAC_PI_2));
        // The F-16 file's rtd = 180 / 3.14159265 (its own truncated π), folded bit for bit.
        let pi_f16 = 314_159_265.0 / 1e8;
        let rtd = Expr::Binary(
            Func2::Div,
            Box::new(Expr::Const(180.0)),
            Box::new(Expr::Const(pi_f16)),
        );
        assert_eq!(rtd.folded(), Expr::Const(180.0 / pi_f16));
        let not_const = Expr::Binary(Func2::Div, var(0), Box::new(Expr::Const(2.0)));
        assert_eq!(not_const.clone().folded(), not_const);
    }
}
