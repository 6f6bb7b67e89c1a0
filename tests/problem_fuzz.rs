//! `Problem::load` never panics, and every error it returns is one line (SPEC.md: "Never a
//! panic or backtrace for bad input"; "a one-line cause on stderr"). Inputs: random bytes as
//! the problem file and as the data file, and random edits (characters and lines deleted,
//! duplicated, replaced, swapped) of a valid problem and a valid data file. proptest turns a
//! panic into a failing case and shrinks it.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use ident::problem::Problem;
use proptest::prelude::*;

/// A valid problem touching every table, so that edits reach every validation rule.
const PROBLEM: &str = r#"name = "fuzz"
title = "RC circuit under edits"

[model]
kind = "rc_circuit"
options = { }
constants = { V0 = 1.0 }

[[parameters]]
name = "R"
initial = 800.0
lower = 100.0
upper = 1e4
scale = "log"

[[parameters]]
name = "C"
initial = 1e-3
lower = 1e-4
upper = 1e-2

[[parameters]]
name = "x0.Vc"
initial = 0.0
estimate = false

[[constraints]]
expr = "R - 2e5*C >= -1e3"

[[experiments]]
name = "charge"
data = "charge.csv"
time = "t"
t0 = 0.0
x0 = { Vc = 0.0 }
constants = { V0 = 1.0 }
  [[experiments.observables]]
  output = "Vc"
  column = "Vc"
  sigma = "estimate"

[[experiments]]
name = "grid"
times = { start = 0.0, stop = 2.0, step = 0.25 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.01

[solver]
integrator = "auto"
rtol = 1e-8
atol = 1e-10

[fit]
loss = "huber"
huber_delta = 1.345
gradient = "forward"
starts = 4
seed = 1
max_iter = 100

[expect]
R = { value = 1000.0, rtol = 1e-2 }
"sigma.Vc" = { value = 0.01, atol = 1e-2 }

[report]
out = "out/fuzz"
"#;

const CSV: &str = "t,Vc,note\n0,0,\"a, quoted\"\n0.5,0.3935,x\n1,,y\n1.5,NaN,z\n2,0.8647,w\n2.5,9.179e-1,v\n";

/// Characters that matter to TOML or CSV, for replacements and insertions.
const SPECIAL: &[char] = &[
    '=', '"', '\'', '[', ']', '{', '}', ',', '.', '#', '\n', '\r', ' ', '-', '+', 'e', '0', '9', 'x', '\\', '\u{0}',
    'é', '*', '>', '<',
];

/// A fresh folder for one case; the case removes it when it passes (a failing case leaves
/// its files for inspection).
fn case_dir(test: &str) -> PathBuf {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("ident-problem-fuzz-{}-{test}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Loads the problem at `path`; an error must be one line; a loaded problem's accessors must
/// not panic either, and their errors must be one line too.
fn check(path: &Path) -> Result<(), TestCaseError> {
    match Problem::load(path) {
        Err(e) => {
            let m = e.to_string();
            prop_assert!(!m.contains('\n') && !m.contains('\r'), "not one line: {:?}", m);
            prop_assert!(!m.is_empty());
        }
        Ok(mut p) => {
            let _ = (p.n_data(), p.parameter_values(), p.estimated().len());
            if let Err(e) = p.require_data() {
                let m = e.to_string();
                prop_assert!(!m.contains('\n') && !m.contains('\r'), "not one line: {:?}", m);
            }
            for name in ["R", "x0.Vc", "nope", "x0.", ""] {
                if let Err(e) = p.set_value(name, 1.0) {
                    let m = e.to_string();
                    prop_assert!(!m.contains('\n') && !m.contains('\r'), "not one line: {:?}", m);
                }
            }
        }
    }
    Ok(())
}

#[derive(Debug, Clone)]
enum Edit {
    DeleteChar(usize),
    DuplicateChar(usize),
    ReplaceChar(usize, char),
    InsertChar(usize, char),
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let special = prop::sample::select(SPECIAL);
    prop_oneof![
        any::<usize>().prop_map(Edit::DeleteChar),
        any::<usize>().prop_map(Edit::DuplicateChar),
        (any::<usize>(), special.clone()).prop_map(|(i, c)| Edit::ReplaceChar(i, c)),
        (any::<usize>(), special).prop_map(|(i, c)| Edit::InsertChar(i, c)),
        any::<usize>().prop_map(Edit::DeleteLine),
        any::<usize>().prop_map(Edit::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(i, j)| Edit::SwapLines(i, j)),
    ]
}

/// Applies the edits; positions are taken modulo the current length, so every edit applies.
fn apply(text: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for e in edits {
        let n = chars.len().max(1);
        match *e {
            Edit::DeleteChar(i) if !chars.is_empty() => {
                chars.remove(i % n);
            }
            Edit::DuplicateChar(i) if !chars.is_empty() => {
                let c = chars[i % n];
                chars.insert(i % n, c);
            }
            Edit::ReplaceChar(i, c) if !chars.is_empty() => chars[i % n] = c,
            Edit::InsertChar(i, c) => chars.insert(i % (chars.len() + 1), c),
            Edit::DeleteLine(i) | Edit::DuplicateLine(i) | Edit::SwapLines(i, _) => {
                let joined: String = chars.iter().collect();
                let mut lines: Vec<String> = joined.split('\n').map(str::to_string).collect();
                let m = lines.len();
                match *e {
                    Edit::DeleteLine(_) => {
                        lines.remove(i % m);
                    }
                    Edit::DuplicateLine(_) => {
                        let line = lines[i % m].clone();
                        lines.insert(i % m, line);
                    }
                    Edit::SwapLines(_, j) => lines.swap(i % m, j % m),
                    _ => {}
                }
                chars = lines.join("\n").chars().collect();
            }
            _ => {}
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_as_the_problem_file(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let dir = case_dir("toml-bytes");
        std::fs::write(dir.join("p.toml"), &bytes).expect("write");
        check(&dir.join("p.toml"))?;
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn random_text_as_the_problem_file(text in "[a-z0-9_=\\[\\]{}\".,# \n-]{0,300}") {
        let dir = case_dir("toml-text");
        std::fs::write(dir.join("p.toml"), &text).expect("write");
        check(&dir.join("p.toml"))?;
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn random_bytes_as_the_data_file(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let dir = case_dir("csv-bytes");
        std::fs::write(dir.join("charge.csv"), &bytes).expect("write");
        std::fs::write(dir.join("p.toml"), PROBLEM).expect("write");
        check(&dir.join("p.toml"))?;
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn edits_of_a_valid_problem(edits in prop::collection::vec(edit(), 1..6)) {
        let dir = case_dir("toml-edits");
        std::fs::write(dir.join("charge.csv"), CSV).expect("write");
        std::fs::write(dir.join("p.toml"), apply(PROBLEM, &edits)).expect("write");
        check(&dir.join("p.toml"))?;
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn edits_of_a_valid_data_file(edits in prop::collection::vec(edit(), 1..6)) {
        let dir = case_dir("csv-edits");
        std::fs::write(dir.join("charge.csv"), apply(CSV, &edits)).expect("write");
        std::fs::write(dir.join("p.toml"), PROBLEM).expect("write");
        check(&dir.join("p.toml"))?;
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// The unedited inputs load: the edits start from something valid, and `check` sees the
/// accessors run.
#[test]
fn the_fuzzed_inputs_are_valid_before_editing() {
    let dir = case_dir("valid");
    std::fs::write(dir.join("charge.csv"), CSV).expect("write");
    std::fs::write(dir.join("p.toml"), PROBLEM).expect("write");
    let p = Problem::load(&dir.join("p.toml")).expect("valid problem");
    assert_eq!(p.experiments.len(), 2);
    // 6 rows, 2 of them skipped (empty, NaN).
    assert_eq!((p.experiments[0].observables[0].skipped, p.n_data()), (2, 4));
    p.require_data().expect_err("the grid experiment has no data");
    assert_eq!(apply("ab\ncd", &[Edit::SwapLines(0, 1), Edit::DeleteChar(0)]), "d\nab");
    let _ = std::fs::remove_dir_all(&dir);
}
