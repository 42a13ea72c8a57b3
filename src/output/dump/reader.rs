//! Reads LIGGGHTS (and wetdem) `dump custom` text files back: frames with their step, box,
//! column names and rows. Tolerant of the trailing spaces LIGGGHTS writes, of any number of
//! spaces between fields, and of triclinic box lines (`xlo xhi xy`: the tilt is ignored).

use std::collections::HashMap;
use std::path::Path;

/// One frame of a dump custom file.
#[derive(Clone, Debug, PartialEq)]
pub struct DumpFrame {
    /// The step.
    pub step: i64,
    /// The boundary codes of `ITEM: BOX BOUNDS` (`pp`, `ff`, `mm`, ...), one per dimension.
    pub boundary: Vec<String>,
    /// `[lo, hi]` per dimension.
    pub bounds: [[f64; 2]; 3],
    /// The column names of `ITEM: ATOMS`.
    pub columns: Vec<String>,
    /// One row of values per particle, in file order (integers read as reals: exact up to
    /// 2^53).
    pub rows: Vec<Vec<f64>>,
}

impl DumpFrame {
    /// The index of a column.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// The rows by particle ID (the `id` column), or None without one.
    pub fn by_id(&self) -> Option<HashMap<i64, &[f64]>> {
        let k = self.column("id")?;
        Some(
            self.rows
                .iter()
                .map(|r| (r[k] as i64, r.as_slice()))
                .collect(),
        )
    }

    /// The value of column `name` for the particle with ID `id`.
    pub fn value(&self, id: i64, name: &str) -> Option<f64> {
        let k = self.column("id")?;
        let c = self.column(name)?;
        self.rows.iter().find(|r| r[k] as i64 == id).map(|r| r[c])
    }
}

/// Reads a dump custom file.
pub fn read_file(path: &Path) -> Result<Vec<DumpFrame>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read dump file '{}': {e}", path.display()))?;
    parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Parses the text of a dump custom file; errors name the line (1-based).
pub fn parse(text: &str) -> Result<Vec<DumpFrame>, String> {
    let mut lines = text.lines().enumerate().map(|(k, l)| (k + 1, l.trim()));
    let mut frames = Vec::new();
    while let Some((at, line)) = lines.next() {
        if line.is_empty() {
            continue;
        }
        let mut next = |what: &str| -> Result<(usize, &str), String> {
            lines
                .next()
                .ok_or_else(|| format!("the file ends where {what} should follow (line {at})"))
        };
        expect(at, line, "ITEM: TIMESTEP")?;
        let (k, step) = next("the step")?;
        let step = number::<i64>(k, step, "step")?;
        let (k, item) = next("ITEM: NUMBER OF ATOMS")?;
        expect(k, item, "ITEM: NUMBER OF ATOMS")?;
        let (k, count) = next("the number of particles")?;
        let count = number::<usize>(k, count, "number of particles")?;
        let (k, item) = next("ITEM: BOX BOUNDS")?;
        let codes = item
            .strip_prefix("ITEM: BOX BOUNDS")
            .ok_or_else(|| format!("line {k}: expected 'ITEM: BOX BOUNDS', found '{item}'"))?;
        let boundary: Vec<String> = codes
            .split_whitespace()
            .filter(|c| !["xy", "xz", "yz"].contains(c))
            .map(String::from)
            .collect();
        let mut bounds = [[0.0; 2]; 3];
        for b in &mut bounds {
            let (k, line) = next("a box bounds line")?;
            let values: Vec<&str> = line.split_whitespace().collect();
            if values.len() < 2 {
                return Err(format!("line {k}: expected 'lo hi', found '{line}'"));
            }
            *b = [
                number(k, values[0], "box bound")?,
                number(k, values[1], "box bound")?,
            ];
        }
        let (k, item) = next("ITEM: ATOMS")?;
        let names = item
            .strip_prefix("ITEM: ATOMS")
            .ok_or_else(|| format!("line {k}: expected 'ITEM: ATOMS ...', found '{item}'"))?;
        let columns: Vec<String> = names.split_whitespace().map(String::from).collect();
        let mut rows = Vec::with_capacity(count);
        for _ in 0..count {
            let (k, line) = next("a particle line")?;
            let row = line
                .split_whitespace()
                .map(|v| number::<f64>(k, v, "value"))
                .collect::<Result<Vec<_>, _>>()?;
            if row.len() != columns.len() {
                return Err(format!(
                    "line {k}: {} values for {} columns",
                    row.len(),
                    columns.len()
                ));
            }
            rows.push(row);
        }
        frames.push(DumpFrame {
            step,
            boundary,
            bounds,
            columns,
            rows,
        });
    }
    Ok(frames)
}

fn expect(line_no: usize, line: &str, expected: &str) -> Result<(), String> {
    if line == expected {
        Ok(())
    } else {
        Err(format!(
            "line {line_no}: expected '{expected}', found '{line}'"
        ))
    }
}

fn number<T: std::str::FromStr>(line_no: usize, text: &str, what: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("line {line_no}: expected a {what}, found '{text}'"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS mm mm ff\n\
                          -0.05 0.05\n-0.05 0.05\n0 0.1\nITEM: ATOMS id type z \n\
                          2 1 0.02 \n1 1 -1.5e-3 \nITEM: TIMESTEP\n50\nITEM: NUMBER OF ATOMS\n0\n\
                          ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id \n";

    #[test]
    fn frames_columns_and_rows_come_back() {
        let frames = parse(SAMPLE).unwrap();
        assert_eq!(frames.len(), 2);
        let f = &frames[0];
        assert_eq!(f.step, 0);
        assert_eq!(f.boundary, ["mm", "mm", "ff"]);
        assert_eq!(f.bounds[2], [0.0, 0.1]);
        assert_eq!(f.columns, ["id", "type", "z"]);
        assert_eq!(f.value(1, "z"), Some(-1.5e-3));
        assert_eq!(f.by_id().unwrap()[&2], [2.0, 1.0, 0.02]);
        assert_eq!(frames[1].step, 50);
        assert!(frames[1].rows.is_empty());
    }

    #[test]
    fn malformed_files_name_the_line() {
        let cut = &SAMPLE[..SAMPLE.find("1 1 -1.5e-3").unwrap()];
        assert!(parse(cut).unwrap_err().contains("particle line"));
        let bad = SAMPLE.replace("0.02 ", "x ");
        assert!(parse(&bad).unwrap_err().starts_with("line 10:"));
    }
}
