//! `residuals.csv`: one row per used observation, columns time, experiment, observable, data,
//! model, residual (the weighted residual (model - data) / sigma of SPEC.md "Statistical
//! conventions"), then sigma, so that model - data in data units is recoverable. Skipped cells
//! are left out. Written with polars' CSV writer.

use std::path::Path;

use polars::prelude::*;

use super::{FitSummary, ReportError};

/// The table's columns, in order.
pub const COLUMNS: [&str; 7] = ["time", "experiment", "observable", "data", "model", "residual", "sigma"];

/// The residual table as a data frame.
pub fn table(s: &FitSummary) -> PolarsResult<DataFrame> {
    let (mut time, mut experiment, mut observable) = (Vec::new(), Vec::new(), Vec::new());
    let (mut data, mut model, mut residual, mut sigma) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for e in &s.experiments {
        for o in &e.observables {
            for k in 0..o.times.len() {
                // A skipped cell has NaN data and residual; both must be finite to be a row.
                let (Some(&d), Some(&r)) = (o.data.get(k), o.residuals.get(k)) else { continue };
                if !(d.is_finite() && r.is_finite()) {
                    continue;
                }
                time.push(o.times[k]);
                experiment.push(e.name.as_str());
                observable.push(o.output.as_str());
                data.push(d);
                model.push(o.model.get(k).copied().unwrap_or(f64::NAN));
                residual.push(r);
                sigma.push(o.sigma);
            }
        }
    }
    let height = time.len();
    DataFrame::new(
        height,
        vec![
            Column::new(COLUMNS[0].into(), time),
            Column::new(COLUMNS[1].into(), experiment),
            Column::new(COLUMNS[2].into(), observable),
            Column::new(COLUMNS[3].into(), data),
            Column::new(COLUMNS[4].into(), model),
            Column::new(COLUMNS[5].into(), residual),
            Column::new(COLUMNS[6].into(), sigma),
        ],
    )
}

pub fn write(s: &FitSummary, path: &Path) -> Result<(), ReportError> {
    let failed = |message: String| ReportError::Table { path: path.to_path_buf(), message };
    let mut df = table(s).map_err(|e| failed(e.to_string()))?;
    let mut text = Vec::new();
    CsvWriter::new(&mut text).include_header(true).finish(&mut df).map_err(|e| failed(e.to_string()))?;
    super::write_atomically(path, &text).map_err(|source| ReportError::Io { path: path.to_path_buf(), source })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::tests::example;

    #[test]
    fn one_row_per_used_observation() {
        let s = example();
        let path = std::env::temp_dir().join(format!("ident-residuals-{}.csv", std::process::id()));
        write(&s, &path).expect("writes");
        let header = std::fs::read_to_string(&path).expect("reads").lines().next().map(str::to_string);
        assert_eq!(header.as_deref(), Some("time,experiment,observable,data,model,residual,sigma"));

        let df = CsvReadOptions::default()
            .with_has_header(true)
            .try_into_reader_with_file_path(Some(path.clone()))
            .and_then(|r| r.finish())
            .expect("polars reads it back");
        // 4 observables x 5 samples, less the skipped cell of ramp 2 / i.
        assert_eq!(df.height(), 19);
        let names: Vec<&str> = df.get_column_names().into_iter().map(|n| n.as_str()).collect();
        assert_eq!(names, COLUMNS.to_vec());
        let ramp_i: Vec<f64> = {
            let exp = df.column("experiment").and_then(|c| c.str().cloned()).expect("experiment");
            let obs = df.column("observable").and_then(|c| c.str().cloned()).expect("observable");
            let t = df.column("time").and_then(|c| c.f64().cloned()).expect("time");
            (0..df.height())
                .filter(|&k| exp.get(k) == Some("ramp 2") && obs.get(k) == Some("i"))
                .filter_map(|k| t.get(k))
                .collect()
        };
        assert_eq!(ramp_i, [0.0, 1.0, 1.5, 2.0]);
        // The numbers survive the round trip: polars writes the shortest decimal that reads back
        // as the same f64.
        let written: Vec<f64> =
            df.column("residual").and_then(|c| c.f64().cloned()).expect("residual").into_no_null_iter().collect();
        let expected: Vec<f64> = s
            .experiments
            .iter()
            .flat_map(|e| &e.observables)
            .flat_map(|o| o.residuals.iter().copied())
            .filter(|r| r.is_finite())
            .collect();
        assert_eq!(written, expected);
        let _ = std::fs::remove_file(&path);
    }
}
