//! PEtab's math syntax (the observable and noise formulas, the condition table's numbers) put
//! into the project's expression grammar (SPEC.md, "Models written in the problem file").
//!
//! PEtab 1.0 writes formulas as sympy reads them: `**` (and `^`) for powers, `ln(x)`, `log(x)`
//! as the natural logarithm, `log(x, b)` for base b, `log2`, `log10`, `exp`, `sqrt`, `abs`,
//! `sign`, the trigonometric functions, `min`, `max`, `pow`, and `piecewise(v1, c1, v2, c2, ...,
//! otherwise)` with comparisons and `&&`, `||`, `!` inside its conditions. The project's parser
//! reads the same tokens once `**` is a caret, so a formula is parsed by it (keeping each
//! token's column), rewritten where PEtab's functions differ, checked against the names the
//! problem defines, and printed back fully parenthesised for the model's text. A fault names
//! the column of the formula as the user wrote it.

use std::collections::BTreeSet;

use crate::model::equations::lexer::Fault;
use crate::model::equations::parser::{self, Expr, ExprKind};

/// PEtab's own names for the model's time.
const TIME_NAMES: &[&str] = &["t", "time"];

/// The functions of the project's grammar with their argument counts (None: at least one).
const FUNCTIONS: &[(&str, Option<usize>)] = &[
    ("abs", Some(1)),
    ("sqrt", Some(1)),
    ("exp", Some(1)),
    ("log10", Some(1)),
    ("sin", Some(1)),
    ("cos", Some(1)),
    ("tan", Some(1)),
    ("asin", Some(1)),
    ("acos", Some(1)),
    ("atan", Some(1)),
    ("sinh", Some(1)),
    ("cosh", Some(1)),
    ("tanh", Some(1)),
    ("sign", Some(1)),
    ("atan2", Some(2)),
    ("pow", Some(2)),
    ("hypot", Some(2)),
    ("min", None),
    ("max", None),
];

/// A formula in the project's grammar, with the names it uses (time excluded).
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    pub text: String,
    pub names: BTreeSet<String>,
}

/// Reads a PEtab formula; `known` says whether a name is defined. Time is `t` (or `time`,
/// unless the model defines that name).
pub fn translate(source: &str, known: &dyn Fn(&str) -> bool) -> Result<Formula, Fault> {
    // `**` -> `^ `: the same number of characters, so every column stays the user's.
    let caret = source.replace("**", "^ ");
    let expr = parser::parse(&caret)?;
    let expr = rewrite(expr)?;
    let mut names = BTreeSet::new();
    check(&expr, known, &mut names)?;
    Ok(Formula { text: print(&expr), names })
}

/// A number of a PEtab table: anything Rust's f64 parser takes, plus sympy's spellings of the
/// specials (`inf`, `-inf`, `nan` in any case).
pub fn number(cell: &str) -> Option<f64> {
    let s = cell.trim();
    match s.to_ascii_lowercase().as_str() {
        "inf" | "+inf" | "infinity" => Some(f64::INFINITY),
        "-inf" | "-infinity" => Some(f64::NEG_INFINITY),
        "nan" => Some(f64::NAN),
        _ => s.parse::<f64>().ok().filter(|v| v.is_finite()),
    }
}

fn rewrite(e: Expr) -> Result<Expr, Fault> {
    let column = e.column;
    let at = |kind| Expr { kind, column };
    Ok(match e.kind {
        ExprKind::Unary(op, a) => at(ExprKind::Unary(op, Box::new(rewrite(*a)?))),
        ExprKind::Binary(op, a, b) => at(ExprKind::Binary(op, Box::new(rewrite(*a)?), Box::new(rewrite(*b)?))),
        ExprKind::Call(name, args) => {
            let args = args.into_iter().map(rewrite).collect::<Result<Vec<_>, _>>()?;
            let ln = |x: Expr| at(ExprKind::Call("log".into(), vec![x]));
            let number = |v: f64| at(ExprKind::Number(v));
            let arity = |n: usize| -> Result<(), Fault> {
                if args.len() == n {
                    Ok(())
                } else {
                    Err(Fault::new(column, format!("{name}() takes {n} argument(s), got {}", args.len())))
                }
            };
            match name.as_str() {
                "ln" => {
                    arity(1)?;
                    ln(args.into_iter().next().expect("one argument"))
                }
                "log" if args.len() == 2 => {
                    let mut it = args.into_iter();
                    let (x, b) = (it.next().expect("two"), it.next().expect("two"));
                    at(ExprKind::Binary("/", Box::new(ln(x)), Box::new(ln(b))))
                }
                "log" => {
                    if args.len() != 1 {
                        return Err(Fault::new(column, format!("log() takes 1 or 2 arguments, got {}", args.len())));
                    }
                    ln(args.into_iter().next().expect("one"))
                }
                "log2" => {
                    arity(1)?;
                    let x = args.into_iter().next().expect("one");
                    at(ExprKind::Binary("/", Box::new(ln(x)), Box::new(ln(number(2.0)))))
                }
                "piecewise" => piecewise(column, args)?,
                _ => at(ExprKind::Call(name, args)),
            }
        }
        kind => at(kind),
    })
}

/// `piecewise(v1, c1, v2, c2, ..., otherwise)` as nested `if`s; without the last value a
/// condition that holds nowhere is an error in sympy, here the value is NaN (which fails the
/// evaluation instead of giving a silently different number).
fn piecewise(column: usize, args: Vec<Expr>) -> Result<Expr, Fault> {
    if args.is_empty() {
        return Err(Fault::new(column, "piecewise() needs at least one value"));
    }
    let mut args = args;
    let mut tail = if args.len() % 2 == 1 {
        args.pop().expect("odd length")
    } else {
        Expr { kind: ExprKind::Binary("/", Box::new(num(0.0, column)), Box::new(num(0.0, column))), column }
    };
    while let (Some(condition), Some(value)) = (args.pop(), args.pop()) {
        tail = Expr { kind: ExprKind::Call("if".into(), vec![condition, value, tail]), column };
    }
    Ok(tail)
}

fn num(v: f64, column: usize) -> Expr {
    Expr { kind: ExprKind::Number(v), column }
}

fn check(e: &Expr, known: &dyn Fn(&str) -> bool, names: &mut BTreeSet<String>) -> Result<(), Fault> {
    match &e.kind {
        ExprKind::Number(_) => Ok(()),
        ExprKind::Name(n) => {
            if known(n) {
                names.insert(n.clone());
                Ok(())
            } else if TIME_NAMES.contains(&n.as_str()) || n == "pi" {
                Ok(())
            } else {
                Err(Fault::new(e.column, format!("unknown symbol '{n}' (not in the model, the parameter table or the condition table)")))
            }
        }
        ExprKind::Unary(_, a) => check(a, known, names),
        ExprKind::Binary(_, a, b) => {
            check(a, known, names)?;
            check(b, known, names)
        }
        ExprKind::Call(name, args) => {
            let arity = FUNCTIONS.iter().find(|(f, _)| f == name).map(|(_, n)| *n);
            match (name.as_str(), arity) {
                ("if" | "log", _) => {}
                (_, Some(Some(n))) if args.len() != n => {
                    return Err(Fault::new(e.column, format!("{name}() takes {n} argument(s), got {}", args.len())))
                }
                (_, Some(_)) => {}
                (_, None) => return Err(Fault::new(e.column, format!("unknown function '{name}'"))),
            }
            args.iter().try_for_each(|a| check(a, known, names))
        }
    }
}

/// The expression in the project's grammar, every operation in parentheses but the left operand
/// of a left-associative chain (`chain`); time as `t`.
fn print(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Number(v) => {
            // Debug formatting of f64 round-trips exactly and never prints a bare exponent.
            if *v < 0.0 {
                format!("({v:?})")
            } else {
                format!("{v:?}")
            }
        }
        ExprKind::Name(n) if n == "time" => "t".to_string(),
        ExprKind::Name(n) => n.clone(),
        ExprKind::Unary(op, a) => format!("({op}{})", print(a)),
        ExprKind::Binary(..) => format!("({})", chain(e)),
        ExprKind::Call(name, args) => format!("{name}({})", args.iter().map(print).collect::<Vec<_>>().join(", ")),
    }
}

/// A binary operation without its outer parentheses, and so its left operand when that is an
/// operation of the same left-associative level (`+ -`, or `* /`): the grammar reads `a - b + c`
/// as `(a - b) + c`, so the text means the same, and a sum of many terms is not nested as deep
/// as it is long (the parser refuses nesting beyond 100 levels; Chen_MSB2009's observables sum
/// 200 species).
fn chain(e: &Expr) -> String {
    let level = |op: &str| match op {
        "+" | "-" => Some(0),
        "*" | "/" => Some(1),
        _ => None,
    };
    let ExprKind::Binary(op, a, b) = &e.kind else { return print(e) };
    let left = match &a.kind {
        ExprKind::Binary(inner, ..) if level(inner).is_some() && level(inner) == level(op) => chain(a),
        _ => print(a),
    };
    format!("{left} {op} {}", print(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::equations::{Definition, ModelText};
    use crate::model::Quantity;

    fn eval(source: &str, x: f64) -> f64 {
        let f = translate(source, &|n| n == "x").unwrap();
        let text = ModelText {
            name: "m".into(),
            description: String::new(),
            states: vec![Quantity::new("s", 0.0, "", "")],
            parameters: vec![Quantity::new("x", x, "", "")],
            constants: vec![],
            inputs: vec![],
            variables: vec![],
            equations: vec![("s".into(), "0".into())],
            outputs: vec![("y".into(), f.text)],
            initial: vec![],
            breakpoints: vec![],
            prefix: String::new(),
            reactions: vec![],
        };
        let model = Definition::new(text).unwrap().compile(&Default::default(), vec![]).unwrap();
        let mut y = vec![0.0; 2];
        crate::model::Model::outputs(&model, 0.0, &[0.0], &[x], &mut y);
        y[1]
    }

    #[test]
    fn sympy_spellings_mean_what_sympy_means() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1.0);
        assert!(close(eval("x**2", 3.0), 9.0));
        assert!(close(eval("2 * x ** 3", 2.0), 16.0));
        assert!(close(eval("-x**2", 3.0), -9.0));
        assert!(close(eval("x^2", 3.0), 9.0));
        assert!(close(eval("ln(x)", 2.0), 2f64.ln()));
        assert!(close(eval("log(x)", 2.0), 2f64.ln()));
        assert!(close(eval("log(x, 2)", 8.0), 3.0));
        assert!(close(eval("log2(x)", 8.0), 3.0));
        assert!(close(eval("log10(x)", 1000.0), 3.0));
        assert!(close(eval("exp(x) + sqrt(x) + abs(-x)", 4.0), 4f64.exp() + 2.0 + 4.0));
        assert!(close(eval("piecewise(1, x < 2, 3, x < 5, 7)", 1.0), 1.0));
        assert!(close(eval("piecewise(1, x < 2, 3, x < 5, 7)", 4.0), 3.0));
        assert!(close(eval("piecewise(1, x < 2, 3, x < 5, 7)", 9.0), 7.0));
        assert!(close(eval("1e-3 * x - 2.5E2", 1.0), 1e-3 - 250.0));
    }

    /// A left-associative chain prints without nesting its left operands: it means what it did,
    /// and a long sum is not refused as too deeply nested (a sum of 300 terms printed fully
    /// parenthesised nests 299 levels); right operands keep their parentheses.
    #[test]
    fn chains_print_flat_and_mean_the_same() {
        let text = |source: &str| translate(source, &|_| true).unwrap().text;
        assert_eq!(text("a - b + c"), "(a - b + c)");
        assert_eq!(text("a / b * c"), "(a / b * c)");
        assert_eq!(text("a - (b + c)"), "(a - (b + c))");
        assert_eq!(text("a + b * c - d"), "(a + (b * c) - d)");
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1.0);
        assert!(close(eval("x - 1 + x", 2.0), 3.0));
        assert!(close(eval("x / 2 * 3", 4.0), 6.0));
        assert!(close(eval("x - (1 - x)", 2.0), 3.0));
        assert!(close(eval(&vec!["x"; 300].join(" + "), 0.5), 150.0));
    }

    #[test]
    fn faults_name_the_users_column() {
        let f = translate("A + 2 * kk", &|n| n == "A").unwrap_err();
        assert_eq!(f.column, 9, "{f:?}");
        assert!(f.message.contains("'kk'"));
        // The column after a `**` is the same as in the user's text.
        let f = translate("A ** 2 + q", &|n| n == "A").unwrap_err();
        assert_eq!(f.column, 10);
        assert!(translate("foo(A)", &|n| n == "A").unwrap_err().message.contains("unknown function"));
        assert!(translate("log(A, 2, 3)", &|n| n == "A").is_err());
    }

    #[test]
    fn names_used_are_collected_and_time_is_t() {
        let f = translate("a * time + b", &|n| n == "a" || n == "b").unwrap();
        assert_eq!(f.names.into_iter().collect::<Vec<_>>(), vec!["a", "b"]);
        assert_eq!(f.text, "((a * t) + b)");
    }

    #[test]
    fn table_numbers() {
        assert_eq!(number(" 2.5 "), Some(2.5));
        assert_eq!(number("1e-3"), Some(1e-3));
        assert!(number("NaN").unwrap().is_nan());
        assert_eq!(number("inf"), Some(f64::INFINITY));
        assert_eq!(number("-Inf"), Some(f64::NEG_INFINITY));
        assert_eq!(number("x1"), None);
        assert_eq!(number(""), None);
    }
}
