//! Tokens of an expression, each with the column (in characters, from 1) where it starts, so
//! that every later fault can be reported at its place in the text as written.

/// One token of an expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Token {
    Number(f64),
    Name(String),
    /// `+ - * / ^ ( ) ,` and `!`.
    Symbol(char),
    /// `< <= > >= == != && ||`.
    Operator(&'static str),
}

impl std::fmt::Display for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Token::Number(v) => write!(f, "the number {v}"),
            Token::Name(n) => write!(f, "'{n}'"),
            Token::Symbol(c) => write!(f, "'{c}'"),
            Token::Operator(o) => write!(f, "'{o}'"),
        }
    }
}

/// A fault at a column of the expression.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fault {
    pub column: usize,
    pub message: String,
}

impl Fault {
    pub fn new(column: usize, message: impl Into<String>) -> Self {
        Fault { column, message: message.into() }
    }
}

/// Splits `text` into tokens with their columns.
pub fn tokens(text: &str) -> Result<Vec<(Token, usize)>, Fault> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let column = i + 1;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())) {
            let start = i;
            i = number_end(&chars, i);
            let literal: String = chars[start..i].iter().collect();
            if i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                return Err(Fault::new(i + 1, format!("unexpected '{}' after the number {literal}", chars[i])));
            }
            let value: f64 = literal.parse().map_err(|_| Fault::new(column, format!("'{literal}' is not a number")))?;
            out.push((Token::Number(value), column));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push((Token::Name(chars[start..i].iter().collect()), column));
        } else {
            let next = chars.get(i + 1).copied();
            let two = match (c, next) {
                ('<', Some('=')) => Some("<="),
                ('>', Some('=')) => Some(">="),
                ('=', Some('=')) => Some("=="),
                ('!', Some('=')) => Some("!="),
                ('&', Some('&')) => Some("&&"),
                ('|', Some('|')) => Some("||"),
                _ => None,
            };
            if let Some(op) = two {
                out.push((Token::Operator(op), column));
                i += 2;
            } else {
                match c {
                    '<' => out.push((Token::Operator("<"), column)),
                    '>' => out.push((Token::Operator(">"), column)),
                    '+' | '-' | '*' | '/' | '^' | '(' | ')' | ',' | '!' => out.push((Token::Symbol(c), column)),
                    '=' => return Err(Fault::new(column, "unexpected '=' (a comparison is '==')")),
                    '&' => return Err(Fault::new(column, "unexpected '&' (logical and is '&&')")),
                    '|' => return Err(Fault::new(column, "unexpected '|' (logical or is '||')")),
                    _ => return Err(Fault::new(column, format!("unexpected character '{c}'"))),
                }
                i += 1;
            }
        }
    }
    Ok(out)
}

/// The end of the number that starts at `chars[start]`: digits and points, then an exponent
/// (`e` or `E`, an optional sign, digits) only when a digit follows, so that `2e` and `2e-x` stop
/// before the `e` and are left for the caller to reject rather than silently split.
pub(crate) fn number_end(chars: &[char], start: usize) -> usize {
    let mut i = start;
    while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
        i += 1;
    }
    if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
        let mut j = i + 1;
        if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
            j += 1;
        }
        if j < chars.len() && chars[j].is_ascii_digit() {
            i = j;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_names_and_operators_with_their_columns() {
        let t = tokens("2.5e-3*x_1 <= .5").unwrap();
        assert_eq!(
            t,
            vec![
                (Token::Number(2.5e-3), 1),
                (Token::Symbol('*'), 7),
                (Token::Name("x_1".into()), 8),
                (Token::Operator("<="), 12),
                (Token::Number(0.5), 15),
            ]
        );
    }

    #[test]
    fn bad_characters_are_faults_at_their_column() {
        assert_eq!(tokens("a = b").unwrap_err().column, 3);
        assert_eq!(tokens("a # b").unwrap_err().column, 3);
        assert_eq!(tokens("2x").unwrap_err().column, 2);
        assert_eq!(tokens("1.2.3").unwrap_err().column, 1);
    }
}
