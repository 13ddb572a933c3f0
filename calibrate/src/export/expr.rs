//! A tiny expression language for the exported laws: constants, arguments, + − × ÷,
//! sqrt, ln, exp, powf, comparisons, and guarded cases (NaN when no case holds). One
//! formula, three printers (Rust, C, Fortran); every binary operation is printed in
//! parentheses so each language evaluates in exactly the order of `rheocal-laws`.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// An expression of the law's arguments and baked constants.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Lit(f64),
    /// Constant number k of the formula.
    Const(usize),
    /// Argument number k.
    Arg(usize),
    Inf,
    /// A quiet NaN (no flag raised).
    Nan,
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Neg(Box<Expr>),
    Sqrt(Box<Expr>),
    Ln(Box<Expr>),
    Exp(Box<Expr>),
    Powf(Box<Expr>, Box<Expr>),
}

/// A condition on the arguments.
#[derive(Debug, Clone, PartialEq)]
pub enum Cond {
    Ge(Expr, Expr),
    Gt(Expr, Expr),
    Le(Expr, Expr),
    Lt(Expr, Expr),
    Eq(Expr, Expr),
    Finite(Expr),
    And(Box<Cond>, Box<Cond>),
}

/// Guarded cases, tried in order; NaN when none holds. A `None` guard always holds.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cases(pub Vec<(Option<Cond>, Expr)>);

impl Cases {
    pub fn when(mut self, c: Cond, e: Expr) -> Cases {
        self.0.push((Some(c), e));
        self
    }

    /// These cases, each with `guard` added in front of its condition and its value mapped
    /// by `f`.
    pub fn guarded(&self, guard: &Cond, f: impl Fn(&Expr) -> Expr) -> Cases {
        Cases(
            self.0
                .iter()
                .map(|(c, e)| {
                    let c = match c {
                        Some(c) => guard.clone().and(c.clone()),
                        None => guard.clone(),
                    };
                    (Some(c), f(e))
                })
                .collect(),
        )
    }

    /// Appends `more` after these cases.
    pub fn then(mut self, more: Cases) -> Cases {
        self.0.extend(more.0);
        self
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $v:ident) => {
        impl $tr for Expr {
            type Output = Expr;
            fn $f(self, rhs: Expr) -> Expr {
                Expr::$v(Box::new(self), Box::new(rhs))
            }
        }
        impl $tr<f64> for Expr {
            type Output = Expr;
            fn $f(self, rhs: f64) -> Expr {
                Expr::$v(Box::new(self), Box::new(Expr::Lit(rhs)))
            }
        }
        impl $tr<Expr> for f64 {
            type Output = Expr;
            fn $f(self, rhs: Expr) -> Expr {
                Expr::$v(Box::new(Expr::Lit(self)), Box::new(rhs))
            }
        }
    };
}
binop!(Add, add, Add);
binop!(Sub, sub, Sub);
binop!(Mul, mul, Mul);
binop!(Div, div, Div);

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::Neg(Box::new(self))
    }
}

impl Expr {
    pub fn sqrt(self) -> Expr {
        Expr::Sqrt(Box::new(self))
    }
    pub fn ln(self) -> Expr {
        Expr::Ln(Box::new(self))
    }
    pub fn exp(self) -> Expr {
        Expr::Exp(Box::new(self))
    }
    pub fn powf(self, e: Expr) -> Expr {
        Expr::Powf(Box::new(self), Box::new(e))
    }
    pub fn ge(self, o: impl Into<Expr>) -> Cond {
        Cond::Ge(self, o.into())
    }
    pub fn gt(self, o: impl Into<Expr>) -> Cond {
        Cond::Gt(self, o.into())
    }
    pub fn le(self, o: impl Into<Expr>) -> Cond {
        Cond::Le(self, o.into())
    }
    pub fn lt(self, o: impl Into<Expr>) -> Cond {
        Cond::Lt(self, o.into())
    }
    pub fn eq_(self, o: impl Into<Expr>) -> Cond {
        Cond::Eq(self, o.into())
    }
    pub fn finite(self) -> Cond {
        Cond::Finite(self)
    }

    /// This expression with argument `k` replaced by `by`.
    pub fn subst(&self, k: usize, by: &Expr) -> Expr {
        let b = |a: &Expr| Box::new(a.subst(k, by));
        match self {
            Expr::Arg(j) if *j == k => by.clone(),
            Expr::Lit(_) | Expr::Const(_) | Expr::Arg(_) | Expr::Inf | Expr::Nan => self.clone(),
            Expr::Neg(a) => Expr::Neg(b(a)),
            Expr::Sqrt(a) => Expr::Sqrt(b(a)),
            Expr::Ln(a) => Expr::Ln(b(a)),
            Expr::Exp(a) => Expr::Exp(b(a)),
            Expr::Add(x, y) => Expr::Add(b(x), b(y)),
            Expr::Sub(x, y) => Expr::Sub(b(x), b(y)),
            Expr::Mul(x, y) => Expr::Mul(b(x), b(y)),
            Expr::Div(x, y) => Expr::Div(b(x), b(y)),
            Expr::Powf(x, y) => Expr::Powf(b(x), b(y)),
        }
    }

    /// Marks every constant this expression uses.
    pub fn mark_consts(&self, used: &mut [bool]) {
        match self {
            Expr::Const(k) => used[*k] = true,
            Expr::Lit(_) | Expr::Arg(_) | Expr::Inf | Expr::Nan => {}
            Expr::Neg(a) | Expr::Sqrt(a) | Expr::Ln(a) | Expr::Exp(a) => a.mark_consts(used),
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Powf(a, b) => {
                a.mark_consts(used);
                b.mark_consts(used);
            }
        }
    }
}

impl From<f64> for Expr {
    fn from(v: f64) -> Expr {
        Expr::Lit(v)
    }
}

impl Cond {
    pub fn and(self, o: Cond) -> Cond {
        Cond::And(Box::new(self), Box::new(o))
    }
    /// This condition with argument `k` replaced by `by`.
    pub fn subst(&self, k: usize, by: &Expr) -> Cond {
        let e = |a: &Expr| a.subst(k, by);
        match self {
            Cond::Ge(a, b) => Cond::Ge(e(a), e(b)),
            Cond::Gt(a, b) => Cond::Gt(e(a), e(b)),
            Cond::Le(a, b) => Cond::Le(e(a), e(b)),
            Cond::Lt(a, b) => Cond::Lt(e(a), e(b)),
            Cond::Eq(a, b) => Cond::Eq(e(a), e(b)),
            Cond::Finite(a) => Cond::Finite(e(a)),
            Cond::And(a, b) => a.subst(k, by).and(b.subst(k, by)),
        }
    }
    pub fn mark_consts(&self, used: &mut [bool]) {
        match self {
            Cond::Ge(a, b) | Cond::Gt(a, b) | Cond::Le(a, b) | Cond::Lt(a, b) | Cond::Eq(a, b) => {
                a.mark_consts(used);
                b.mark_consts(used);
            }
            Cond::Finite(a) => a.mark_consts(used),
            Cond::And(a, b) => {
                a.mark_consts(used);
                b.mark_consts(used);
            }
        }
    }
}

/// How a language spells the pieces of an expression.
pub trait Syntax {
    fn lit(&self, v: f64) -> String;
    fn constant(&self, k: usize) -> String;
    fn arg(&self, k: usize) -> String;
    fn inf(&self) -> String;
    fn nan(&self) -> String;
    fn call(&self, f: &str, a: &str) -> String;
    fn powf(&self, a: &str, b: &str) -> String;
    fn finite(&self, a: &str) -> String;
    fn and(&self) -> &'static str;
    fn eq(&self) -> &'static str;

    fn expr(&self, e: &Expr) -> String {
        let bin =
            |a: &Expr, op: &str, b: &Expr| format!("({} {op} {})", self.expr(a), self.expr(b));
        match e {
            Expr::Lit(v) => self.lit(*v),
            Expr::Const(k) => self.constant(*k),
            Expr::Arg(k) => self.arg(*k),
            Expr::Inf => self.inf(),
            Expr::Nan => self.nan(),
            Expr::Add(a, b) => bin(a, "+", b),
            Expr::Sub(a, b) => bin(a, "-", b),
            Expr::Mul(a, b) => bin(a, "*", b),
            Expr::Div(a, b) => bin(a, "/", b),
            Expr::Neg(a) => format!("(-{})", self.expr(a)),
            Expr::Sqrt(a) => self.call("sqrt", &self.expr(a)),
            Expr::Ln(a) => self.call("ln", &self.expr(a)),
            Expr::Exp(a) => self.call("exp", &self.expr(a)),
            Expr::Powf(a, b) => self.powf(&self.expr(a), &self.expr(b)),
        }
    }

    fn cond(&self, c: &Cond) -> String {
        let cmp =
            |a: &Expr, op: &str, b: &Expr| format!("({} {op} {})", self.expr(a), self.expr(b));
        match c {
            Cond::Ge(a, b) => cmp(a, ">=", b),
            Cond::Gt(a, b) => cmp(a, ">", b),
            Cond::Le(a, b) => cmp(a, "<=", b),
            Cond::Lt(a, b) => cmp(a, "<", b),
            Cond::Eq(a, b) => cmp(a, self.eq(), b),
            Cond::Finite(a) => self.finite(&self.expr(a)),
            Cond::And(a, b) => format!("({} {} {})", self.cond(a), self.and(), self.cond(b)),
        }
    }
}
