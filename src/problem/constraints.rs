//! Linear inequality constraints on parameters, as written in `[[constraints]] expr`
//! (SPEC.md): terms `number*name`, `name*number` or `name`, joined by `+` or `-` (the first may
//! carry a sign), then `>=` or `<=`, then a number (signed, scientific notation allowed):
//!
//!     k2 - 10*k4 >= 0        -2.5e-1*x0.T1 + R*3 <= +1e3
//!
//! Names are checked against the problem's parameters by the caller; here only the form.

use super::Sense;
use crate::model::equations::lexer::number_end;

/// A parsed `sum_i c_i p_i (>= | <=) rhs`. A name written several times gets the sum of its
/// coefficients, so each name appears once, in order of first appearance.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearInequality {
    pub terms: Vec<(String, f64)>,
    pub sense: Sense,
    pub rhs: f64,
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Number(f64),
    Name(String),
    Plus,
    Minus,
    Times,
    Compare(Sense),
}

fn describe(token: Option<&Token>) -> String {
    match token {
        None => "the end".to_string(),
        Some(Token::Number(x)) => format!("the number {x}"),
        Some(Token::Name(n)) => format!("the name {n:?}"),
        Some(Token::Plus) => "\"+\"".to_string(),
        Some(Token::Minus) => "\"-\"".to_string(),
        Some(Token::Times) => "\"*\"".to_string(),
        Some(Token::Compare(Sense::Ge)) => "\">=\"".to_string(),
        Some(Token::Compare(Sense::Le)) => "\"<=\"".to_string(),
    }
}

fn tokens(expr: &str) -> Result<Vec<Token>, String> {
    let chars: Vec<char> = expr.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            _ if c.is_whitespace() => i += 1,
            '+' | '-' | '*' => {
                out.push(match c {
                    '+' => Token::Plus,
                    '-' => Token::Minus,
                    _ => Token::Times,
                });
                i += 1;
            }
            '>' | '<' => {
                if chars.get(i + 1) != Some(&'=') {
                    return Err(format!("\"{c}\" is not supported: write \"{c}=\" (constraints are non-strict)"));
                }
                out.push(Token::Compare(if c == '>' { Sense::Ge } else { Sense::Le }));
                i += 2;
            }
            '=' => return Err("\"=\" is not supported: write \">=\" or \"<=\"".to_string()),
            _ if c.is_ascii_digit() || c == '.' => {
                let start = i;
                i = number_end(&chars, i);
                let text: String = chars[start..i].iter().collect();
                let value: f64 = text.parse().map_err(|_| format!("{text:?} is not a number"))?;
                if !value.is_finite() {
                    return Err(format!("the number {text} is out of range"));
                }
                out.push(Token::Number(value));
            }
            _ if c.is_alphabetic() || c == '_' => {
                let start = i;
                while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_' || chars[i] == '.') {
                    i += 1;
                }
                out.push(Token::Name(chars[start..i].iter().collect()));
            }
            _ => return Err(format!("unexpected character {c:?}")),
        }
    }
    Ok(out)
}

/// The tokens with a cursor.
struct Cursor {
    tokens: Vec<Token>,
    at: usize,
}

impl Cursor {
    fn peek(&self, ahead: usize) -> Option<&Token> {
        self.tokens.get(self.at + ahead)
    }

    fn advance(&mut self, n: usize) {
        self.at += n;
    }

    /// Consumes a `+` or `-` if there is one: Some(1.0) or Some(-1.0).
    fn sign(&mut self) -> Option<f64> {
        let sign = match self.peek(0) {
            Some(Token::Plus) => 1.0,
            Some(Token::Minus) => -1.0,
            _ => return None,
        };
        self.advance(1);
        Some(sign)
    }

    /// A term without its sign: `c*name`, `name*c` or `name`.
    fn term(&mut self) -> Result<(String, f64), String> {
        let term = match (self.peek(0), self.peek(1), self.peek(2)) {
            (Some(Token::Number(c)), Some(Token::Times), Some(Token::Name(n))) => (n.clone(), *c),
            (Some(Token::Name(n)), Some(Token::Times), Some(Token::Number(c))) => (n.clone(), *c),
            (Some(Token::Number(c)), Some(Token::Times), found) => {
                return Err(format!("expected a parameter name after \"{c}*\", found {}", describe(found)))
            }
            (Some(Token::Name(n)), Some(Token::Times), found) => {
                return Err(format!("expected a number after \"{n}*\", found {}", describe(found)))
            }
            (Some(Token::Number(c)), _, _) => {
                return Err(format!(
                    "the number {c} on the left must multiply a parameter (\"{c}*name\"); \
                     constant terms belong on the right-hand side"
                ))
            }
            (Some(Token::Name(n)), _, _) => {
                let term = (n.clone(), 1.0);
                self.advance(1);
                return Ok(term);
            }
            (found, _, _) => {
                return Err(format!("expected a term (\"c*name\", \"name*c\" or \"name\"), found {}", describe(found)))
            }
        };
        self.advance(3);
        Ok(term)
    }
}

/// Parses a constraint expression; the error says what was expected and what was found.
pub fn parse(expr: &str) -> Result<LinearInequality, String> {
    let mut cursor = Cursor { tokens: tokens(expr)?, at: 0 };
    let mut terms: Vec<(String, f64)> = Vec::new();
    let sense = loop {
        let sign = match cursor.sign() {
            Some(sign) => sign,
            // Only the first term may go without a sign.
            None if terms.is_empty() => 1.0,
            None => return Err(format!("expected \"+\", \"-\", \">=\" or \"<=\", found {}", describe(cursor.peek(0)))),
        };
        let (name, coefficient) = cursor.term()?;
        match terms.iter_mut().find(|(n, _)| *n == name) {
            Some((_, c)) => *c += sign * coefficient,
            None => terms.push((name, sign * coefficient)),
        }
        if let Some(&Token::Compare(sense)) = cursor.peek(0) {
            cursor.advance(1);
            break sense;
        }
    };
    let sign = cursor.sign().unwrap_or(1.0);
    let rhs = match cursor.peek(0) {
        Some(&Token::Number(r)) => sign * r,
        found => return Err(format!("expected a number on the right-hand side, found {}", describe(found))),
    };
    cursor.advance(1);
    if let Some(extra) = cursor.peek(0) {
        return Err(format!("unexpected {} after the right-hand side", describe(Some(extra))));
    }
    if terms.iter().any(|(_, c)| !c.is_finite()) {
        return Err("a coefficient is out of range".to_string());
    }
    if terms.iter().all(|(_, c)| *c == 0.0) {
        return Err("every coefficient is zero: the constraint does not involve any parameter".to_string());
    }
    Ok(LinearInequality { terms, sense, rhs })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn terms(expr: &str) -> Vec<(String, f64)> {
        parse(expr).unwrap().terms
    }

    #[test]
    fn reads_the_three_term_forms_and_signs() {
        let c = parse("k2 - 10*k4 >= 0").unwrap();
        assert_eq!(c.terms, vec![("k2".to_string(), 1.0), ("k4".to_string(), -10.0)]);
        assert_eq!((c.sense, c.rhs), (Sense::Ge, 0.0));
        let c = parse("-2.5e-1*x0.T1 + R*3 <= +1e3").unwrap();
        assert_eq!(c.terms, vec![("x0.T1".to_string(), -0.25), ("R".to_string(), 3.0)]);
        assert_eq!((c.sense, c.rhs), (Sense::Le, 1000.0));
        assert_eq!(parse("a<=-.5").unwrap().rhs, -0.5);
        assert_eq!(terms("+a - b*2E+1 >= 1"), vec![("a".to_string(), 1.0), ("b".to_string(), -20.0)]);
    }

    #[test]
    fn merges_repeated_names() {
        assert_eq!(terms("a + b + 2*a >= 0"), vec![("a".to_string(), 3.0), ("b".to_string(), 1.0)]);
    }

    #[test]
    fn rejects_malformed_expressions() {
        for (expr, says) in [
            ("a > 0", "\">=\""),
            ("a = 0", "\"=\""),
            ("a >= b", "right-hand side"),
            ("a >= 0 1", "after the right-hand side"),
            ("2 + a >= 0", "constant terms"),
            ("2* >= 0", "parameter name"),
            ("a* >= 0", "expected a number"),
            ("a b >= 0", "expected \"+\""),
            ("a + >= 0", "expected a term"),
            ("a", "expected \"+\""),
            ("", "expected a term"),
            (">= 0", "expected a term"),
            ("a - a >= 1", "every coefficient is zero"),
            ("1e999*a >= 0", "out of range"),
            ("a >= 1e999", "out of range"),
            ("a # b >= 0", "unexpected character"),
            ("1.2.3*a >= 0", "not a number"),
            ("--a >= 0", "expected a term"),
        ] {
            let e = parse(expr).expect_err(expr);
            assert!(e.contains(says), "{expr:?}: {e}");
        }
    }
}
