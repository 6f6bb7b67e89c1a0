//! Numeric tables written as CSV with polars (simulated observables, residuals).

use std::path::Path;

use polars::prelude::{Column as PolarsColumn, CsvWriter, DataFrame, SerWriter};

/// A named column of numbers.
pub struct Column {
    pub name: String,
    pub values: Vec<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum TableError {
    #[error("{path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("{0}")]
    Polars(#[from] polars::error::PolarsError),
}

fn frame(columns: &[Column]) -> Result<DataFrame, TableError> {
    let cols: Vec<PolarsColumn> =
        columns.iter().map(|c| PolarsColumn::new(c.name.as_str().into(), c.values.as_slice())).collect();
    Ok(DataFrame::new_infer_height(cols)?)
}

/// Writes `columns` (equal lengths) as a CSV file with a header row.
pub fn write_csv(path: &Path, columns: &[Column]) -> Result<(), TableError> {
    let mut df = frame(columns)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| TableError::Io { path: dir.display().to_string(), source })?;
    }
    let mut text = Vec::new();
    CsvWriter::new(&mut text).finish(&mut df)?;
    super::write_atomically(path, &text).map_err(|source| TableError::Io { path: path.display().to_string(), source })
}

/// The CSV text of `columns`.
pub fn csv_text(columns: &[Column]) -> Result<String, TableError> {
    let mut df = frame(columns)?;
    let mut buf = Vec::new();
    CsvWriter::new(&mut buf).finish(&mut df)?;
    Ok(String::from_utf8_lossy(&buf).into_owned())
}
