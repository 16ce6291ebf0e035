//! A flat table of results (one row per sample, speed and mesh) written as CSV or Parquet,
//! chosen by the file's extension: one set of columns for both formats.

use std::path::Path;
use std::sync::Arc;

use parquet::basic::{LogicalType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DataType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::{SerializedColumnWriter, SerializedFileWriter};
use parquet::schema::types::Type;

use crate::Error;

/// One cell; `Missing` is an empty CSV field and a Parquet null (a train's smaller gear has
/// fewer per-tooth columns than its largest).
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    Int(i64),
    Real(f64),
    Bool(bool),
    Text(String),
    Missing,
}

/// Named columns and rows of cells; every row has one cell per column.
#[derive(Debug, Clone, Default)]
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<Cell>>,
}

/// A column's Parquet type, from its cells: all of one kind (or missing).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Int,
    Real,
    Bool,
    Text,
}

/// Whether `path` names a Parquet file (`.parquet`, any case).
pub fn is_parquet(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// "Parquet" or "CSV": what [`Table::write`] writes to `path`.
pub fn format_of(path: &Path) -> &'static str {
    if is_parquet(path) {
        "Parquet"
    } else {
        "CSV"
    }
}

/// The columns `names` of the table at `path` ([`Table::write`]'s formats: Parquet for a
/// `.parquet` file, else CSV) as numbers, one `Vec` per row in `names`' order; the error names
/// the missing column, or the row (1-based, after the header) whose value is not a number.
pub fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, String> {
    if is_parquet(path) {
        use parquet::file::reader::{FileReader, SerializedFileReader};
        use parquet::record::Field;
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let reader = SerializedFileReader::new(file).map_err(|e| e.to_string())?;
        let schema = reader.metadata().file_metadata().schema_descr_ptr();
        let at = names
            .iter()
            .map(|n| {
                (0..schema.num_columns())
                    .find(|&i| schema.column(i).name() == *n)
                    .ok_or_else(|| format!("no column {n}"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let rows = reader.get_row_iter(None).map_err(|e| e.to_string())?;
        return rows
            .enumerate()
            .map(|(line, row)| {
                let row = row.map_err(|e| e.to_string())?;
                let fields: Vec<&Field> = row.get_column_iter().map(|(_, f)| f).collect();
                at.iter()
                    .zip(names)
                    .map(|(&i, n)| match fields.get(i) {
                        Some(Field::Double(x)) => Ok(*x),
                        Some(Field::Long(x)) => Ok(*x as f64),
                        _ => Err(format!("row {}: {n} is not a number", line + 1)),
                    })
                    .collect()
            })
            .collect();
    }
    let mut r = csv::Reader::from_path(path).map_err(|e| e.to_string())?;
    let header = r.headers().map_err(|e| e.to_string())?.clone();
    let at = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == *n)
                .ok_or_else(|| format!("no column {n}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    r.records()
        .enumerate()
        .map(|(line, row)| {
            let row = row.map_err(|e| e.to_string())?;
            at.iter()
                .zip(names)
                .map(|(&i, n)| {
                    row.get(i)
                        .and_then(|v| v.parse().ok())
                        .ok_or_else(|| format!("row {}: {n} is not a number", line + 1))
                })
                .collect()
        })
        .collect()
}

impl Table {
    /// A table of real numbers: `columns` and rows of as many values.
    pub fn reals(columns: Vec<String>, rows: impl IntoIterator<Item = Vec<f64>>) -> Table {
        Table {
            columns,
            rows: rows
                .into_iter()
                .map(|r| r.into_iter().map(Cell::Real).collect())
                .collect(),
        }
    }

    /// Writes the table to `path`: Parquet for a `.parquet` name, else CSV.
    pub fn write(&self, path: &Path) -> Result<(), Error> {
        if is_parquet(path) {
            self.write_parquet(path)
        } else {
            self.write_csv(path)
        }
    }

    pub fn write_csv(&self, path: &Path) -> Result<(), Error> {
        let err = |e: csv::Error| Error::Usage(format!("{}: {e}", path.display()));
        let mut w = csv::Writer::from_path(path).map_err(err)?;
        w.write_record(&self.columns).map_err(err)?;
        for row in &self.rows {
            w.write_record(row.iter().map(|c| match c {
                Cell::Int(v) => v.to_string(),
                Cell::Real(v) => v.to_string(),
                Cell::Bool(v) => v.to_string(),
                Cell::Text(v) => v.clone(),
                Cell::Missing => String::new(),
            }))
            .map_err(err)?;
        }
        w.flush().map_err(|e| Error::io(path, e))
    }

    fn kind(&self, column: usize) -> Result<Kind, String> {
        let mut kind = None;
        for row in &self.rows {
            let k = match row[column] {
                Cell::Int(_) => Kind::Int,
                Cell::Real(_) => Kind::Real,
                Cell::Bool(_) => Kind::Bool,
                Cell::Text(_) => Kind::Text,
                Cell::Missing => continue,
            };
            match kind {
                None => kind = Some(k),
                Some(had) if had != k => {
                    return Err(format!(
                        "column {} holds both {had:?} and {k:?} cells",
                        self.columns[column]
                    ))
                }
                _ => {}
            }
        }
        Ok(kind.unwrap_or(Kind::Real))
    }

    /// One row group, every column optional (nulls for missing cells), uncompressed.
    pub fn write_parquet(&self, path: &Path) -> Result<(), Error> {
        let fail = |e: &dyn std::fmt::Display| Error::Usage(format!("{}: {e}", path.display()));
        let kinds: Vec<Kind> = (0..self.columns.len())
            .map(|c| self.kind(c))
            .collect::<Result<_, _>>()
            .map_err(|e| fail(&e))?;
        let fields = self
            .columns
            .iter()
            .zip(&kinds)
            .map(|(name, kind)| {
                let (physical, logical) = match kind {
                    Kind::Int => (Physical::INT64, None),
                    Kind::Real => (Physical::DOUBLE, None),
                    Kind::Bool => (Physical::BOOLEAN, None),
                    Kind::Text => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                };
                Type::primitive_type_builder(name, physical)
                    .with_repetition(Repetition::OPTIONAL)
                    .with_logical_type(logical)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| fail(&e))?;
        let schema = Type::group_type_builder("results")
            .with_fields(fields)
            .build()
            .map_err(|e| fail(&e))?;
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let props = Arc::new(WriterProperties::builder().build());
        let mut writer =
            SerializedFileWriter::new(file, Arc::new(schema), props).map_err(|e| fail(&e))?;
        let mut group = writer.next_row_group().map_err(|e| fail(&e))?;
        for (c, kind) in kinds.iter().enumerate() {
            let mut column = group
                .next_column()
                .map_err(|e| fail(&e))?
                .expect("one writer per schema column");
            let cells: Vec<&Cell> = self.rows.iter().map(|r| &r[c]).collect();
            let written = match kind {
                Kind::Int => write_cells::<Int64Type>(&mut column, &cells, |v| match v {
                    Cell::Int(x) => Some(*x),
                    _ => None,
                }),
                Kind::Real => write_cells::<DoubleType>(&mut column, &cells, |v| match v {
                    Cell::Real(x) => Some(*x),
                    _ => None,
                }),
                Kind::Bool => write_cells::<BoolType>(&mut column, &cells, |v| match v {
                    Cell::Bool(x) => Some(*x),
                    _ => None,
                }),
                Kind::Text => write_cells::<ByteArrayType>(&mut column, &cells, |v| match v {
                    Cell::Text(x) => Some(ByteArray::from(x.as_str())),
                    _ => None,
                }),
            };
            written.map_err(|e| fail(&e))?;
            column.close().map_err(|e| fail(&e))?;
        }
        group.close().map_err(|e| fail(&e))?;
        writer.close().map_err(|e| fail(&e))?;
        Ok(())
    }
}

/// Writes the values `pick` takes from `cells` to `column`, a missing cell as a null.
fn write_cells<T: DataType>(
    column: &mut SerializedColumnWriter<'_>,
    cells: &[&Cell],
    pick: impl Fn(&Cell) -> Option<T::T>,
) -> parquet::errors::Result<usize> {
    let levels: Vec<i16> = cells
        .iter()
        .map(|v| i16::from(**v != Cell::Missing))
        .collect();
    let values: Vec<T::T> = cells.iter().filter_map(|v| pick(v)).collect();
    column
        .typed::<T>()
        .write_batch(&values, Some(&levels), None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use parquet::file::reader::{FileReader, SerializedFileReader};

    fn table() -> Table {
        Table {
            columns: ["sample", "kv", "steady", "sampling", "pitch_3"]
                .map(String::from)
                .to_vec(),
            rows: vec![
                vec![
                    Cell::Int(0),
                    Cell::Real(1.25),
                    Cell::Bool(true),
                    Cell::Text("lhs".into()),
                    Cell::Real(0.5),
                ],
                vec![
                    Cell::Int(1),
                    Cell::Real(1.5),
                    Cell::Bool(false),
                    Cell::Text("lhs".into()),
                    Cell::Missing,
                ],
            ],
        }
    }

    /// Parquet and CSV carry the same cells; a missing cell is a null and an empty field.
    #[test]
    fn both_formats_hold_the_same_cells() {
        let dir = tempfile::tempdir().unwrap();
        let (pq, csv) = (dir.path().join("t.parquet"), dir.path().join("t.csv"));
        let t = table();
        t.write(&pq).unwrap();
        t.write(&csv).unwrap();
        assert_eq!(
            std::fs::read_to_string(&csv).unwrap(),
            "sample,kv,steady,sampling,pitch_3\n0,1.25,true,lhs,0.5\n1,1.5,false,lhs,\n"
        );
        let reader = SerializedFileReader::new(std::fs::File::open(&pq).unwrap()).unwrap();
        assert_eq!(reader.metadata().file_metadata().num_rows(), 2);
        let rows: Vec<String> = reader
            .get_row_iter(None)
            .unwrap()
            .map(|r| r.unwrap().to_string())
            .collect();
        assert_eq!(
            rows,
            [
                "{sample: 0, kv: 1.25, steady: true, sampling: \"lhs\", pitch_3: 0.5}",
                "{sample: 1, kv: 1.5, steady: false, sampling: \"lhs\", pitch_3: null}"
            ]
        );
        for path in [&pq, &csv] {
            assert_eq!(
                read_columns(path, &["kv", "sample"]).unwrap(),
                [vec![1.25, 0.0], vec![1.5, 1.0]]
            );
            let e = read_columns(path, &["kv", "pitch_3"]).unwrap_err();
            assert!(e.contains("row 2: pitch_3 is not a number"), "{e}");
            let e = read_columns(path, &["speed_rpm"]).unwrap_err();
            assert_eq!(e, "no column speed_rpm");
        }
        let mut mixed = table();
        mixed.rows[1][1] = Cell::Int(2);
        let e = mixed.write(&pq).unwrap_err().to_string();
        assert!(e.contains("column kv holds both Real and Int"), "{e}");
    }
}
