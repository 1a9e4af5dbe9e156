//! The instruction-count guard's bookkeeping: the blessed counts file, callgrind's totals,
//! and the table that sets a run beside the blessed counts.
//!
//! Instruction counts, unlike wall-clock times on a shared machine, are the same on every
//! run of one binary, so a rise of a few per cent is a change in the code, not noise. The
//! measuring is done by `resonance-testing/examples/counts.rs` under callgrind
//! (`scripts/counts`); this module only reads, compares and writes numbers, so that its
//! rules are unit-tested.

use std::fmt::Write as _;

/// A rise above this many per cent of the blessed count fails the guard.
pub const TOLERANCE: u64 = 5;

/// What can go wrong reading counts.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum CountsError {
    /// A line of the blessed file is not `name count`.
    #[error("line {line} of the counts file is not `name count`: {text:?}")]
    BadLine {
        /// 1-based line number.
        line: usize,
        /// The line as written.
        text: String,
    },
    /// A workload is blessed twice.
    #[error("workload {0} appears twice in the counts file")]
    Duplicate(String),
    /// A callgrind output file without its `totals:` (or `summary:`) line.
    #[error("callgrind output has no `totals:` line (did the workload's function run?)")]
    NoTotals,
}

/// Counts by workload, in the order they were written.
pub type Counts = Vec<(String, u64)>;

/// Reads a counts file: `name count` per line; `#` starts a comment, blank lines are
/// ignored.
pub fn parse(text: &str) -> Result<Counts, CountsError> {
    let mut counts: Counts = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or_default().trim();
        if line.is_empty() {
            continue;
        }
        let bad = || CountsError::BadLine {
            line: i + 1,
            text: raw.to_string(),
        };
        let mut fields = line.split_whitespace();
        let (Some(name), Some(count), None) = (fields.next(), fields.next(), fields.next()) else {
            return Err(bad());
        };
        let count: u64 = count.replace('_', "").parse().map_err(|_| bad())?;
        if counts.iter().any(|(n, _)| n == name) {
            return Err(CountsError::Duplicate(name.to_string()));
        }
        counts.push((name.to_string(), count));
    }
    Ok(counts)
}

/// The counts file for `counts`, with `header` (each line prefixed `# `) on top.
pub fn write(header: &str, counts: &Counts) -> String {
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "# {line}");
    }
    let width = counts.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    for (name, count) in counts {
        let _ = writeln!(out, "{name:<width$} {count}");
    }
    out
}

/// The instructions callgrind collected, from its output file: the `totals:` line (or
/// `summary:` in older formats), first event (Ir).
pub fn callgrind_total(out_file: &str) -> Result<u64, CountsError> {
    out_file
        .lines()
        .rev()
        .find_map(|l| {
            l.strip_prefix("totals:")
                .or_else(|| l.strip_prefix("summary:"))
        })
        .and_then(|rest| rest.split_whitespace().next()?.parse().ok())
        .ok_or(CountsError::NoTotals)
}

/// One workload's verdict.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Within the tolerance of the blessed count (or below it).
    Held,
    /// Faster than the blessed count by more than the tolerance: worth re-blessing, so
    /// that the gain is guarded.
    Faster,
    /// Slower than the blessed count by more than the tolerance.
    Slower,
    /// Measured but never blessed.
    New,
    /// Blessed but not measured (a removed or renamed workload).
    Missing,
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The workload's name.
    pub name: String,
    /// The blessed count.
    pub before: Option<u64>,
    /// The count of this run.
    pub after: Option<u64>,
    /// What the guard makes of the two.
    pub verdict: Verdict,
}

impl Row {
    /// `after / before - 1`, when both are known and `before` is not zero.
    pub fn change(&self) -> Option<f64> {
        match (self.before, self.after) {
            (Some(b), Some(a)) if b > 0 => Some(a as f64 / b as f64 - 1.0),
            _ => None,
        }
    }
}

/// This run's counts beside the blessed ones, in the run's order, then any blessed
/// workload the run did not measure.
/// `tolerance` is in per cent, compared in integers so that exactly 5 % holds.
pub fn compare(blessed: &Counts, measured: &Counts, tolerance: u64) -> Vec<Row> {
    let find =
        |counts: &Counts, name: &str| counts.iter().find_map(|(n, c)| (n == name).then_some(*c));
    let mut rows: Vec<Row> = measured
        .iter()
        .map(|(name, after)| {
            let before = find(blessed, name);
            let mut row = Row {
                name: name.clone(),
                before,
                after: Some(*after),
                verdict: Verdict::New,
            };
            if let Some(b) = before {
                let (a, b) = (u128::from(*after) * 100, u128::from(b));
                row.verdict = if a > b * u128::from(100 + tolerance) {
                    Verdict::Slower
                } else if a < b * u128::from(100u64.saturating_sub(tolerance)) {
                    Verdict::Faster
                } else {
                    Verdict::Held
                };
            }
            row
        })
        .collect();
    for (name, before) in blessed {
        if find(measured, name).is_none() {
            rows.push(Row {
                name: name.clone(),
                before: Some(*before),
                after: None,
                verdict: Verdict::Missing,
            });
        }
    }
    rows
}

/// Whether the guard fails: a workload slower than the tolerance, or one that is new or
/// missing (the blessed file no longer describes what is measured).
pub fn fails(rows: &[Row]) -> bool {
    rows.iter()
        .any(|r| matches!(r.verdict, Verdict::Slower | Verdict::New | Verdict::Missing))
}

/// `1234567` as `1,234,567`.
pub fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// The table: workload, blessed count (before), this run's (after), the change in per
/// cent, and a word where the guard has something to say.
pub fn table(rows: &[Row], tolerance: u64) -> String {
    let width = rows.iter().map(|r| r.name.len()).max().unwrap_or(0).max(8);
    let count = |c: Option<u64>| c.map_or_else(|| "-".to_string(), grouped);
    let mut out = format!(
        "{:<width$} {:>15} {:>15} {:>8}\n",
        "workload", "before", "after", "change"
    );
    for r in rows {
        let change = r
            .change()
            .map_or_else(|| "-".to_string(), |c| format!("{:+.1} %", 100.0 * c));
        let note = match r.verdict {
            Verdict::Held => String::new(),
            Verdict::Faster => "  faster: re-bless to keep the gain".to_string(),
            Verdict::Slower => format!("  SLOWER by more than {tolerance} %"),
            Verdict::New => "  NEW: not blessed".to_string(),
            Verdict::Missing => "  MISSING: blessed but not measured".to_string(),
        };
        let _ = writeln!(
            out,
            "{:<width$} {:>15} {:>15} {:>8}{note}",
            r.name,
            count(r.before),
            count(r.after),
            change
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn counts(pairs: &[(&str, u64)]) -> Counts {
        pairs.iter().map(|(n, c)| (n.to_string(), *c)).collect()
    }

    #[test]
    fn parses_what_it_writes_and_skips_comments() {
        let c = counts(&[("msd_free_10s", 1_234_567), ("lagrange_20", 9)]);
        let text = write("Instruction counts.\nRe-bless: scripts/counts --bless", &c);
        assert!(text.starts_with("# Instruction counts.\n# Re-bless"));
        assert_eq!(parse(&text).unwrap(), c);
        assert_eq!(
            parse("a 1_000 # thousand\n\n  b 2\n").unwrap(),
            counts(&[("a", 1000), ("b", 2)])
        );
    }

    #[test]
    fn refuses_bad_lines_and_duplicates() {
        assert_eq!(
            parse("a 1\nb 2 3\n"),
            Err(CountsError::BadLine {
                line: 2,
                text: "b 2 3".into()
            })
        );
        assert_eq!(
            parse("a x"),
            Err(CountsError::BadLine {
                line: 1,
                text: "a x".into()
            })
        );
        assert_eq!(parse("a 1\na 2"), Err(CountsError::Duplicate("a".into())));
    }

    #[test]
    fn reads_callgrind_totals() {
        let out = "version: 1\nevents: Ir\nfn=(1) main\n3 5\nsummary: 41\ntotals: 4242\n";
        assert_eq!(callgrind_total(out), Ok(4242));
        assert_eq!(callgrind_total("events: Ir\nsummary: 17\n"), Ok(17));
        assert_eq!(callgrind_total("events: Ir\n"), Err(CountsError::NoTotals));
    }

    #[test]
    fn a_rise_over_five_per_cent_fails_and_nothing_else_slower_does() {
        let blessed = counts(&[("a", 1000), ("b", 1000), ("c", 1000), ("gone", 5)]);
        let measured = counts(&[("a", 1050), ("b", 1051), ("c", 900), ("d", 7)]);
        let rows = compare(&blessed, &measured, TOLERANCE);
        let verdicts: Vec<(&str, Verdict)> =
            rows.iter().map(|r| (r.name.as_str(), r.verdict)).collect();
        assert_eq!(
            verdicts,
            [
                ("a", Verdict::Held),
                ("b", Verdict::Slower),
                ("c", Verdict::Faster),
                ("d", Verdict::New),
                ("gone", Verdict::Missing)
            ]
        );
        assert!((rows[1].change().unwrap() - 0.051).abs() < 1e-12);
        assert!(fails(&rows));
        assert!(!fails(&rows[..1]));
        assert!(!fails(&rows[2..3]));
        assert!(fails(&rows[1..2]));
    }

    #[test]
    fn the_table_shows_before_after_and_change() {
        let rows = compare(
            &counts(&[("clock_10s", 2_000_000), ("x", 100)]),
            &counts(&[("clock_10s", 2_200_000), ("x", 100)]),
            TOLERANCE,
        );
        assert_eq!(
            table(&rows, TOLERANCE),
            "workload           before           after   change\n\
             clock_10s       2,000,000       2,200,000  +10.0 %  SLOWER by more than 5 %\n\
             x                     100             100   +0.0 %\n"
        );
        assert_eq!(grouped(999), "999");
        assert_eq!(grouped(1000), "1,000");
        assert_eq!(grouped(12_345_678), "12,345,678");
    }
}
