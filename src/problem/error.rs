//! Errors in reading a problem. Each is one line that names the file and the culprit: the key
//! of the TOML file, or the row and column of a data file, so that the command line can print
//! it as it is (SPEC.md: "a one-line cause on stderr").

use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ProblemError {
    /// The file could not be read (missing, unreadable, not UTF-8).
    #[error("{}: cannot read: {message}", path.display())]
    Read { path: PathBuf, message: String },

    /// The TOML does not parse, or does not fit the schema (unknown key, wrong type, missing
    /// key); `location` is "line L, column C" when the parser knows where.
    #[error("{}: {location}{message}", path.display())]
    Syntax { path: PathBuf, location: String, message: String },

    /// A value that parses but breaks a rule; `key` says where (`[[parameters]] "R"`,
    /// `solver.rtol`, ...).
    #[error("{}: {key}: {message}", path.display())]
    Invalid { path: PathBuf, key: String, message: String },

    /// A data file's content; `message` names the row (and line) or the column.
    #[error("{}: {message}", path.display())]
    Data { path: PathBuf, message: String },

    /// Fitting needs more finite observations than estimated quantities.
    #[error(
        "{}: too few samples: {n_data} finite observations for {n_estimated} estimated quantities \
         (parameters and estimated noise levels); fitting needs more observations than unknowns",
        path.display()
    )]
    TooFewData { path: PathBuf, n_data: usize, n_estimated: usize },

    /// A `--set NAME=VALUE` override that names nothing or gives a bad value.
    #[error("--set {name}: {message}")]
    Set { name: String, message: String },
}

impl ProblemError {
    pub(crate) fn read(path: &Path, error: &std::io::Error) -> Self {
        ProblemError::Read { path: path.to_path_buf(), message: one_line(&error.to_string()) }
    }

    pub(crate) fn invalid(path: &Path, key: impl Into<String>, message: impl Into<String>) -> Self {
        ProblemError::Invalid { path: path.to_path_buf(), key: one_line(&key.into()), message: one_line(&message.into()) }
    }

    pub(crate) fn data(path: &Path, message: impl Into<String>) -> Self {
        ProblemError::Data { path: path.to_path_buf(), message: one_line(&message.into()) }
    }

    /// A toml error, condensed: toml's own Display spans several lines (a source excerpt with a
    /// caret), so the line and column are computed from the error's byte span instead.
    pub(crate) fn toml(path: &Path, text: &str, error: &toml::de::Error) -> Self {
        let location = match error.span() {
            Some(span) => {
                let (line, column) = line_column(text, span.start);
                format!("line {line}, column {column}: ")
            }
            None => String::new(),
        };
        // serde quotes names with backticks and names Rust types; say it in the file's words.
        let message = one_line(error.message())
            .replace('`', "\"")
            .replace("expected f64", "expected a number")
            .replace("expected i64", "expected an integer");
        ProblemError::Syntax { path: path.to_path_buf(), location, message }
    }
}

/// 1-based line and column (in characters) of byte `offset` in `text`. Robust to offsets past
/// the end or inside a character, which a parser's span should never give but must not panic on.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let bytes = text.as_bytes();
    let offset = offset.min(bytes.len());
    let before = &bytes[..offset];
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let column = 1 + String::from_utf8_lossy(&before[line_start..]).chars().count();
    (line, column)
}

/// Joins the lines of a message from a library (polars, toml, the OS) into one.
pub(crate) fn one_line(message: &str) -> String {
    let parts: Vec<&str> = message.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    // `lines` leaves a lone carriage return inside a line; a terminal would honour it.
    parts.join("; ").replace('\r', " ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_characters_from_one() {
        let text = "a = 1\nbé = 2\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 6), (2, 1));
        // 'é' is two bytes: byte 9 is the third character of line 2, the blank.
        assert_eq!(line_column(text, 9), (2, 3));
        assert_eq!(line_column(text, 1000), (3, 1));
        // An offset inside 'é' must not panic.
        assert_eq!(line_column(text, 8).0, 2);
    }

    #[test]
    fn one_line_joins_and_trims() {
        assert_eq!(one_line("first\n\n  second  \r\nthird"), "first; second; third");
        assert_eq!(one_line("single"), "single");
        assert_eq!(one_line("a\rb"), "a b");
    }
}
