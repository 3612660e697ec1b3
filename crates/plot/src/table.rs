//! The numbers behind a figure: a table of text cells, written as CSV.

/// A table with a header row; every row has as many cells as the header (cells are text,
/// already formatted by whoever fills the table, so the CSV holds exactly those digits).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with the given column names.
    pub fn new(header: &[&str]) -> Self {
        Table {
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends one row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    /// The table as CSV: one line per row, header first, every line ending in `\n`; a cell
    /// holding a comma or a double quote is quoted with inner quotes doubled (RFC 4180).
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        for row in std::iter::once(&self.header).chain(&self.rows) {
            let cells: Vec<String> = row.iter().map(|c| field(c)).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }
}

fn field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_only_what_needs_it() {
        let mut t = Table::new(&["name", "value"]);
        t.push(vec!["plain".into(), "1e0".into()]);
        t.push(vec!["a, b".into(), "say \"x\"".into()]);
        assert_eq!(
            t.to_csv(),
            "name,value\nplain,1e0\n\"a, b\",\"say \"\"x\"\"\"\n"
        );
    }
}
