//! Reading a model file's TOML into its parts, with the place of every key and value:
//! toml's spanned document tree, walked by hand so that each message can say which entry
//! lacks which key and suggest the closest valid key (serde's derive can do neither).

use std::ops::Range;

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::error::{Error, Result};
use resonance_sym::names::{closest, list};

/// The text of a model file and its name, for messages that point into it.
pub(super) struct Source<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Source<'_> {
    /// The 1-based line and column (in characters) of a byte offset.
    pub(super) fn position(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let start = before.rfind('\n').map_or(0, |i| i + 1);
        (line, before[start..].chars().count() + 1)
    }

    /// The error `message` at byte `offset`.
    pub(super) fn error_at(&self, offset: usize, message: impl Into<String>) -> Error {
        let (line, column) = self.position(offset);
        Error::ModelFile {
            file: self.file.to_string(),
            line,
            column,
            message: message.into(),
        }
    }

    /// The error `message` at the start of `span`.
    pub(super) fn error(&self, span: &Range<usize>, message: impl Into<String>) -> Error {
        self.error_at(span.start, message)
    }

    /// The byte offset in the file of character `column` (1-based) of the string value
    /// `value` written at `span`, when the file holds it verbatim (no escapes).
    pub(super) fn offset_in_string(
        &self,
        span: &Range<usize>,
        value: &str,
        column: usize,
    ) -> Option<usize> {
        let raw = self.text.get(span.clone())?;
        let start = raw.find(value)?;
        let inside = value
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(value.len(), |(i, _)| i);
        Some(span.start + start + inside)
    }
}

/// A string with where it was written.
#[derive(Clone, Debug)]
pub(super) struct Text {
    pub(super) value: String,
    pub(super) span: Range<usize>,
}

/// A table of an array, with its span.
pub(super) type Entry<'s, 'i> = (&'s DeTable<'i>, Range<usize>);

/// One table of the file (the model, or an entry of an array) being read: what it is
/// called in messages, its keys, and the keys it may have.
pub(super) struct Table<'s, 'a, 'i> {
    source: &'s Source<'a>,
    what: String,
    table: &'s DeTable<'i>,
    span: Range<usize>,
    hint: &'static str,
}

impl<'s, 'a, 'i> Table<'s, 'a, 'i> {
    /// `table`, called `what` in messages, whose keys must be among `valid`; `hint` says
    /// what the table needs, after a missing key.
    pub(super) fn new(
        source: &'s Source<'a>,
        what: String,
        (table, span): (&'s DeTable<'i>, Range<usize>),
        valid: &[&str],
        hint: &'static str,
    ) -> Result<Self> {
        Self::check_keys(source, &what, table, valid)?;
        Ok(Table {
            source,
            what,
            table,
            span,
            hint,
        })
    }

    fn check_keys(source: &Source, what: &str, table: &DeTable, valid: &[&str]) -> Result<()> {
        let mut keys: Vec<&Spanned<_>> = table.keys().collect();
        keys.sort_by_key(|k| k.span().start);
        for key in keys {
            let name: &str = key.get_ref();
            if !valid.contains(&name) {
                let suggestion = closest(name, valid.iter().copied())
                    .map(|s| format!("; did you mean '{s}'?"))
                    .unwrap_or_default();
                return Err(source.error(
                    &key.span(),
                    format!(
                        "unknown key '{name}' in {what}{suggestion}; valid keys: {}",
                        list(valid)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// What this table is called in messages.
    pub(super) fn what(&self) -> &str {
        &self.what
    }

    /// Renames the table in messages (once its name is known).
    pub(super) fn rename(&mut self, what: String) {
        self.what = what;
    }

    pub(super) fn get(&self, key: &str) -> Option<&'s Spanned<DeValue<'i>>> {
        self.table
            .iter()
            .find(|(k, _)| {
                let k: &str = k.get_ref();
                k == key
            })
            .map(|(_, v)| v)
    }

    /// The error that `key` is missing.
    pub(super) fn missing(&self, key: &str) -> Error {
        self.source.error(
            &self.span,
            format!("{} has no '{key}'; {}", self.what, self.hint),
        )
    }

    fn wrong_type(&self, key: &str, value: &Spanned<DeValue>, needed: &str) -> Error {
        let raw = self.source.text.get(value.span()).unwrap_or("").trim();
        let shown: String = raw.chars().take(40).collect();
        self.source.error(
            &value.span(),
            format!(
                "'{key}' of {} must be {needed}, found {} {shown}",
                self.what,
                with_article(value.get_ref().type_str())
            ),
        )
    }

    /// The string at `key`, if there is one.
    pub(super) fn string(&self, key: &str) -> Result<Option<Text>> {
        let Some(value) = self.get(key) else {
            return Ok(None);
        };
        match value.get_ref() {
            DeValue::String(s) => Ok(Some(Text {
                value: s.to_string(),
                span: value.span(),
            })),
            _ => Err(self.wrong_type(key, value, "a string (in quotes)")),
        }
    }

    /// The string at `key`, which must be there.
    pub(super) fn required_string(&self, key: &str) -> Result<Text> {
        self.string(key)?.ok_or_else(|| self.missing(key))
    }

    /// The number (an integer or a float, finite) at `key`, if there is one.
    pub(super) fn number(&self, key: &str) -> Result<Option<f64>> {
        let Some(value) = self.get(key) else {
            return Ok(None);
        };
        let parsed = match value.get_ref() {
            DeValue::Integer(i) => {
                let digits = i.as_str().replace('_', "");
                let digits = digits.trim_start_matches("0x").trim_start_matches("0o");
                let digits = digits.trim_start_matches("0b");
                i64::from_str_radix(digits, i.radix())
                    .ok()
                    .map(|n| n as f64)
            }
            DeValue::Float(x) => x.as_str().replace('_', "").parse::<f64>().ok(),
            _ => return Err(self.wrong_type(key, value, "a number")),
        };
        match parsed {
            Some(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(self.source.error(
                &value.span(),
                format!(
                    "'{key}' of {} must be a finite number, found {}",
                    self.what,
                    self.source.text.get(value.span()).unwrap_or("").trim()
                ),
            )),
        }
    }

    /// The number at `key`, which must be there.
    pub(super) fn required_number(&self, key: &str) -> Result<f64> {
        self.number(key)?.ok_or_else(|| self.missing(key))
    }

    /// The tables of the array at `key` (empty when there is none), each with its span.
    pub(super) fn tables(
        &self,
        key: &str,
        entry: &str,
        example: &str,
    ) -> Result<Option<Vec<Entry<'s, 'i>>>> {
        let Some(value) = self.get(key) else {
            return Ok(None);
        };
        let DeValue::Array(items) = value.get_ref() else {
            return Err(self.wrong_type(key, value, &format!("an array of tables, [ {example} ]")));
        };
        items
            .iter()
            .enumerate()
            .map(|(i, item)| match item.get_ref() {
                DeValue::Table(t) => Ok((t, item.span())),
                other => Err(self.source.error(
                    &item.span(),
                    format!(
                        "{entry} {} in '{key}' must be a table such as {example}, found {}",
                        i + 1,
                        with_article(other.type_str())
                    ),
                )),
            })
            .collect::<Result<Vec<_>>>()
            .map(Some)
    }

    /// The keys and string values of the table at `key`, in the order written.
    pub(super) fn string_table(&self, key: &str, example: &str) -> Result<Vec<(Text, Text)>> {
        let Some(value) = self.get(key) else {
            return Ok(Vec::new());
        };
        let DeValue::Table(table) = value.get_ref() else {
            return Err(self.wrong_type(key, value, &format!("a table such as {example}")));
        };
        let mut out = Vec::new();
        for (k, v) in table.iter() {
            let DeValue::String(s) = v.get_ref() else {
                let raw = self.source.text.get(v.span()).unwrap_or("").trim();
                return Err(self.source.error(
                    &v.span(),
                    format!(
                        "'{}' in '{key}' must be an expression in quotes, found {} {raw}",
                        k.get_ref(),
                        with_article(v.get_ref().type_str())
                    ),
                ));
            };
            out.push((
                Text {
                    value: k.get_ref().to_string(),
                    span: k.span(),
                },
                Text {
                    value: s.to_string(),
                    span: v.span(),
                },
            ));
        }
        out.sort_by_key(|(k, _)| k.span.start);
        Ok(out)
    }
}

/// "a string", "an integer".
fn with_article(kind: &str) -> String {
    resonance_sym::names::with_article(kind)
}
