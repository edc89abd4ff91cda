//! A time series as named columns (the unit in every name), written as CSV
//! and, for long runs, as an Arrow IPC file (columnar, binary: a float
//! column of a million samples is 8 MB and is read back without parsing).

use super::write_streamed;
use crate::display::cell;
use anyhow::Result;
use arrow_array::{ArrayRef, Float64Array, RecordBatch};
use arrow_schema::{DataType, Field, Schema};
use std::io::Write;
use std::path::Path;
use std::sync::Arc;

/// Columns of equal length, each with its name and the decimals it is written with in CSV.
#[derive(Debug, Clone)]
pub struct TimeSeries {
    names: Vec<&'static str>,
    decimals: Vec<usize>,
    columns: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// An empty series with these (name, CSV decimals) columns.
    pub fn new(columns: &[(&'static str, usize)]) -> Self {
        TimeSeries { names: columns.iter().map(|c| c.0).collect(), decimals: columns.iter().map(|c| c.1).collect(), columns: vec![Vec::new(); columns.len()] }
    }

    /// Appends one sample, a value per column in order.
    pub fn push(&mut self, row: &[f64]) {
        debug_assert_eq!(row.len(), self.columns.len(), "one value per column");
        for (column, v) in self.columns.iter_mut().zip(row) {
            column.push(*v);
        }
    }

    /// Writes `stem`.csv in `dir`, and `stem`.arrow (Arrow IPC file, one
    /// record batch of float64 columns, NaN where a value is undefined)
    /// when `arrow` is set.
    pub fn write(&self, dir: &Path, stem: &str, arrow: bool) -> Result<()> {
        write_streamed(&dir.join(format!("{stem}.csv")), |w| {
            writeln!(w, "{}", self.names.join(","))?;
            let rows = self.columns.first().map_or(0, Vec::len);
            for r in 0..rows {
                let cells: Vec<String> = self.columns.iter().zip(&self.decimals).map(|(c, &d)| cell(c[r], d).to_string()).collect();
                writeln!(w, "{}", cells.join(","))?;
            }
            Ok(())
        })?;
        if arrow {
            self.write_arrow(&dir.join(format!("{stem}.arrow")))?;
        }
        Ok(())
    }

    fn write_arrow(&self, path: &Path) -> Result<()> {
        let named = |e: &dyn std::fmt::Display| anyhow::anyhow!("{}: cannot write: {e}", path.display());
        let schema = Arc::new(Schema::new(self.names.iter().map(|n| Field::new(*n, DataType::Float64, false)).collect::<Vec<_>>()));
        let arrays: Vec<ArrayRef> = self.columns.iter().map(|c| Arc::new(Float64Array::from(c.clone())) as ArrayRef).collect();
        let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| named(&e))?;
        let file = std::fs::File::create(path).map_err(|e| named(&e))?;
        let mut writer = arrow_ipc::writer::FileWriter::try_new(std::io::BufWriter::new(file), &schema).map_err(|e| named(&e))?;
        writer.write(&batch).map_err(|e| named(&e))?;
        writer.finish().map_err(|e| named(&e))
    }
}
