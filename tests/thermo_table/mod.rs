//! Reads the thermo tables a run printed: each `Step ...` header and the rows under it.
#![allow(dead_code)] // each test binary uses a different subset of these helpers

/// One printed thermo table.
pub struct Table {
    /// Column headers.
    pub headers: Vec<String>,
    /// Rows of numbers.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// The value in column `header` of the row whose Step is `step`.
    pub fn at(&self, step: i64, header: &str) -> f64 {
        let c = self
            .headers
            .iter()
            .position(|h| h == header)
            .unwrap_or_else(|| panic!("no column {header} in {:?}", self.headers));
        let row = self
            .rows
            .iter()
            .find(|r| r[0] as i64 == step)
            .unwrap_or_else(|| panic!("no thermo row for step {step}"));
        row[c]
    }

    /// The last row's value in column `header`.
    pub fn last(&self, header: &str) -> f64 {
        let step = self.rows.last().expect("a thermo row")[0] as i64;
        self.at(step, header)
    }
}

/// Every thermo table in `text` (screen or log output), in order.
pub fn tables(text: &str) -> Vec<Table> {
    let mut out: Vec<Table> = Vec::new();
    let mut open = false;
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        if words.first() == Some(&"Step") {
            out.push(Table {
                headers: words.iter().map(|w| w.to_string()).collect(),
                rows: Vec::new(),
            });
            open = true;
            continue;
        }
        if !open {
            continue;
        }
        let numbers: Option<Vec<f64>> = words.iter().map(|w| w.parse().ok()).collect();
        match numbers {
            Some(row) if !row.is_empty() && row.len() == out.last().unwrap().headers.len() => {
                out.last_mut().unwrap().rows.push(row)
            }
            _ => open = false,
        }
    }
    out
}

/// Relative difference of two numbers (absolute below 1e-300).
pub fn rel(a: f64, b: f64) -> f64 {
    let scale = a.abs().max(b.abs());
    if scale < 1e-300 {
        0.0
    } else {
        (a - b).abs() / scale
    }
}

/// Asserts that `a` and `b` agree within relative `tol`.
#[track_caller]
pub fn close(a: f64, b: f64, tol: f64) {
    assert!(
        rel(a, b) <= tol,
        "{a} vs {b}: relative difference {}",
        rel(a, b)
    );
}
