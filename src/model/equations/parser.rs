//! The expression grammar of SPEC.md ("Models written in the problem file"), by recursive
//! descent, lowest precedence first:
//!
//! ```text
//! or         = and { "||" and }
//! and        = comparison { "&&" comparison }
//! comparison = sum [ ("<" | "<=" | ">" | ">=" | "==" | "!=") sum ]
//! sum        = product { ("+" | "-") product }
//! product    = unary { ("*" | "/") unary }
//! unary      = ("-" | "+" | "!") unary | power
//! power      = atom [ "^" unary ]          (right-associative; -x^2 is -(x^2), 2^-1 is 2^(-1))
//! atom       = number | name | name "(" [ or { "," or } ] ")" | "(" or ")"
//! ```
//!
//! Whether a sub-expression is a number or a condition is checked later, when names are known
//! (`graph`), so the parser only knows shapes.

use super::lexer::{tokens, Fault, Token};

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    /// Column (from 1) of the token that makes this node: a name, a number, an operator, or a
    /// function's name.
    pub column: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    Number(f64),
    Name(String),
    /// `-`, `+` or `!` before an operand.
    Unary(char, Box<Expr>),
    /// `+ - * / ^`, comparisons, `&&`, `||`.
    Binary(&'static str, Box<Expr>, Box<Expr>),
    Call(String, Vec<Expr>),
}

/// Parses one expression; the whole text must be used.
pub fn parse(text: &str) -> Result<Expr, Fault> {
    let toks = tokens(text)?;
    if toks.len() > MAX_TOKENS {
        return Err(Fault::new(toks[MAX_TOKENS].1, format!("expression longer than {MAX_TOKENS} tokens: split it into variables")));
    }
    let end = text.chars().count() + 1;
    let mut p = Parser { toks, at: 0, end };
    if p.toks.is_empty() {
        return Err(Fault::new(1, "empty expression"));
    }
    let e = p.or()?;
    match p.toks.get(p.at) {
        None => Ok(e),
        Some((Token::Symbol(')'), c)) => Err(Fault::new(*c, "unmatched ')'")),
        Some((t, c)) => Err(Fault::new(*c, format!("unexpected {t} (an operator is missing?)"))),
    }
}

/// Nesting deeper than this is refused: the recursion would otherwise overflow the stack on a
/// hostile or mistaken input (a thousand opening parentheses).
const MAX_DEPTH: usize = 100;

/// Longer expressions are refused: a chain `a + b + ...` is not nested in the text but its tree
/// is as deep as it is long, and lowering it recurses (30 000 terms overflowed the stack).
const MAX_TOKENS: usize = 10_000;

struct Parser {
    toks: Vec<(Token, usize)>,
    at: usize,
    /// Column just past the text, where "unexpected end" is reported.
    end: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.at).map(|(t, _)| t)
    }

    fn column(&self) -> usize {
        self.toks.get(self.at).map_or(self.end, |(_, c)| *c)
    }

    fn depth_check(&self, depth: usize) -> Result<(), Fault> {
        if depth > MAX_DEPTH {
            Err(Fault::new(self.column(), format!("expression nested deeper than {MAX_DEPTH} levels")))
        } else {
            Ok(())
        }
    }

    fn binary_loop(
        &mut self,
        ops: &[&'static str],
        next: fn(&mut Parser, usize) -> Result<Expr, Fault>,
        depth: usize,
    ) -> Result<Expr, Fault> {
        let mut left = next(self, depth)?;
        loop {
            let op = match self.peek() {
                Some(Token::Operator(o)) if ops.contains(o) => *o,
                Some(Token::Symbol(c)) => match ops.iter().find(|o| o.len() == 1 && o.starts_with(*c)) {
                    Some(o) => *o,
                    None => break,
                },
                _ => break,
            };
            let column = self.column();
            self.at += 1;
            let right = next(self, depth)?;
            left = Expr { kind: ExprKind::Binary(op, Box::new(left), Box::new(right)), column };
        }
        Ok(left)
    }

    fn or(&mut self) -> Result<Expr, Fault> {
        self.or_at(0)
    }

    fn or_at(&mut self, depth: usize) -> Result<Expr, Fault> {
        self.depth_check(depth)?;
        self.binary_loop(&["||"], Parser::and, depth)
    }

    fn and(&mut self, depth: usize) -> Result<Expr, Fault> {
        self.binary_loop(&["&&"], Parser::comparison, depth)
    }

    fn comparison(&mut self, depth: usize) -> Result<Expr, Fault> {
        let left = self.sum(depth)?;
        let op = match self.peek() {
            Some(Token::Operator(o)) if !matches!(*o, "&&" | "||") => *o,
            _ => return Ok(left),
        };
        let column = self.column();
        self.at += 1;
        let right = self.sum(depth)?;
        if let Some(Token::Operator(o)) = self.peek() {
            if !matches!(*o, "&&" | "||") {
                return Err(Fault::new(self.column(), format!("comparisons do not chain: use '&&' between '{op}' and '{o}'")));
            }
        }
        Ok(Expr { kind: ExprKind::Binary(op, Box::new(left), Box::new(right)), column })
    }

    fn sum(&mut self, depth: usize) -> Result<Expr, Fault> {
        self.binary_loop(&["+", "-"], Parser::product, depth)
    }

    fn product(&mut self, depth: usize) -> Result<Expr, Fault> {
        self.binary_loop(&["*", "/"], Parser::unary, depth)
    }

    fn unary(&mut self, depth: usize) -> Result<Expr, Fault> {
        self.depth_check(depth)?;
        match self.peek() {
            Some(Token::Symbol(c @ ('-' | '+' | '!'))) => {
                let c = *c;
                let column = self.column();
                self.at += 1;
                let operand = self.unary(depth + 1)?;
                Ok(Expr { kind: ExprKind::Unary(c, Box::new(operand)), column })
            }
            _ => self.power(depth),
        }
    }

    fn power(&mut self, depth: usize) -> Result<Expr, Fault> {
        let base = self.atom(depth)?;
        if let Some(Token::Symbol('^')) = self.peek() {
            let column = self.column();
            self.at += 1;
            let exponent = self.unary(depth + 1)?;
            return Ok(Expr { kind: ExprKind::Binary("^", Box::new(base), Box::new(exponent)), column });
        }
        Ok(base)
    }

    fn atom(&mut self, depth: usize) -> Result<Expr, Fault> {
        let column = self.column();
        let Some((token, _)) = self.toks.get(self.at).cloned() else {
            return Err(Fault::new(column, "unexpected end of the expression"));
        };
        self.at += 1;
        match token {
            Token::Number(v) => Ok(Expr { kind: ExprKind::Number(v), column }),
            Token::Name(name) => {
                if let Some(Token::Symbol('(')) = self.peek() {
                    self.at += 1;
                    let mut args = Vec::new();
                    if let Some(Token::Symbol(')')) = self.peek() {
                        self.at += 1;
                    } else {
                        loop {
                            args.push(self.or_at(depth + 1)?);
                            match self.peek() {
                                Some(Token::Symbol(',')) => self.at += 1,
                                Some(Token::Symbol(')')) => {
                                    self.at += 1;
                                    break;
                                }
                                Some(t) => {
                                    return Err(Fault::new(self.column(), format!("expected ',' or ')' in the call of '{name}', found {t}")))
                                }
                                None => {
                                    return Err(Fault::new(self.column(), format!("missing ')' to close the call of '{name}'")))
                                }
                            }
                        }
                    }
                    Ok(Expr { kind: ExprKind::Call(name, args), column })
                } else {
                    Ok(Expr { kind: ExprKind::Name(name), column })
                }
            }
            Token::Symbol('(') => {
                let inner = self.or_at(depth + 1)?;
                match self.peek() {
                    Some(Token::Symbol(')')) => {
                        self.at += 1;
                        Ok(inner)
                    }
                    Some(t) => Err(Fault::new(self.column(), format!("expected ')', found {t}"))),
                    None => Err(Fault::new(column, "this '(' is never closed")),
                }
            }
            t => Err(Fault::new(column, format!("unexpected {t} where a number, a name or '(' was expected"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fully parenthesised rendering, to check precedence and associativity.
    fn show(e: &Expr) -> String {
        match &e.kind {
            ExprKind::Number(v) => format!("{v}"),
            ExprKind::Name(n) => n.clone(),
            ExprKind::Unary(c, a) => format!("({c}{})", show(a)),
            ExprKind::Binary(op, a, b) => format!("({} {op} {})", show(a), show(b)),
            ExprKind::Call(f, args) => format!("{f}({})", args.iter().map(show).collect::<Vec<_>>().join(", ")),
        }
    }

    #[test]
    fn precedence_and_associativity_follow_the_spec() {
        let cases = [
            ("-x^2", "(-(x ^ 2))"),
            ("a^b^c", "(a ^ (b ^ c))"),
            ("2^-1", "(2 ^ (-1))"),
            ("a - b - c", "((a - b) - c)"),
            ("a / b * c", "((a / b) * c)"),
            ("a + b * c ^ 2", "(a + (b * (c ^ 2)))"),
            ("a < b && !(c >= d) || e == f", "(((a < b) && (!(c >= d))) || (e == f))"),
            ("if(x > 0, x, -x)", "if((x > 0), x, (-x))"),
            ("atan2(y, x) + f()", "(atan2(y, x) + f())"),
        ];
        for (text, want) in cases {
            assert_eq!(show(&parse(text).unwrap()), want, "{text}");
        }
    }

    #[test]
    fn syntax_errors_name_their_column() {
        let cases = [
            ("", 1),
            ("a +", 4),
            ("a b", 3),
            ("(a + b", 1),
            ("a + b)", 6),
            ("f(a b)", 5),
            ("f(a,", 5),
            ("a < b < c", 7),
            ("* a", 1),
        ];
        for (text, column) in cases {
            let e = parse(text).unwrap_err();
            assert_eq!(e.column, column, "{text}: {}", e.message);
        }
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let text = "(".repeat(10_000) + "1" + &")".repeat(10_000);
        assert!(parse(&text).is_err());
        let minus = "-".repeat(10_000) + "1";
        assert!(parse(&minus).is_err());
        // A flat chain is not nested in the text, but its tree is as deep as it is long.
        let chain = vec!["x"; 30_000].join(" + ");
        let fault = parse(&chain).unwrap_err();
        assert!(fault.message.contains("longer than 10000 tokens"), "{fault:?}");
        assert!(parse(&vec!["x"; 4_000].join(" + ")).is_ok());
    }
}
