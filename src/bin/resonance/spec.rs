//! Input SPECs: `sinusoid(amplitude=A, frequency=W)` and
//! `fourier(a0=A0, a=[A1,..], b=[B1,..], frequency=W)`, keys in any order, spaces
//! optional, W in rad/s, `a` and `b` defaulting to `[]`; `--forcing` adds an optional
//! `COORD:` in front.
//!
//! What a SPEC means depends on where it is used, as in the original: as a force a
//! sinusoid is `A cos(W t)`, as a base motion `A sin(W t)`. The numbers themselves
//! (finite, frequency positive, `a` and `b` of one length) are checked by the library
//! when the input is applied, so its messages are the ones a Rust user sees too.

use resonance::linear::{fourier_harmonics, Forcing, Harmonic};
use resonance::sym::names;
use resonance::{Cosine, Fourier, Sine};

use crate::args::number;

/// A parsed SPEC.
#[derive(Clone, Debug, PartialEq)]
pub enum Spec {
    /// `sinusoid(amplitude=A, frequency=W)`.
    Sinusoid {
        /// A, in the input's unit.
        amplitude: f64,
        /// W, in rad/s.
        frequency: f64,
    },
    /// `fourier(a0=A0, a=[..], b=[..], frequency=W)`: A0/2 + sum An cos(n W t) + Bn sin(n W t).
    Fourier(Fourier),
}

/// A `--forcing [COORD:]SPEC`: the input, and the coordinate it pushes if one was named.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// The coordinate named before `:`, if any.
    pub coordinate: Option<String>,
    /// What the force is.
    pub spec: Spec,
}

/// The kinds of SPEC, their keys, and which keys must be given.
const KINDS: &[(&str, &[&str], &[bool])] = &[
    ("sinusoid", &["amplitude", "frequency"], &[true, true]),
    (
        "fourier",
        &["a0", "a", "b", "frequency"],
        &[true, false, false, true],
    ),
];

/// How to write each kind, for messages.
fn example(kind: &str) -> &'static str {
    match kind {
        "sinusoid" => "sinusoid(amplitude=1, frequency=8)",
        _ => "fourier(a0=0, a=[1, 0.5], b=[0, 0.2], frequency=3)",
    }
}

impl Spec {
    /// The harmonics of this SPEC as a force: a sinusoid is `A cos(W t)`.
    pub fn force_harmonics(&self) -> resonance::Result<Vec<Harmonic>> {
        match self {
            Spec::Sinusoid {
                amplitude,
                frequency,
            } => Ok(vec![Cosine {
                amplitude: *amplitude,
                frequency: *frequency,
            }
            .into()]),
            Spec::Fourier(series) => fourier_harmonics(series),
        }
    }

    /// The harmonics of this SPEC as a base motion: a sinusoid is `A sin(W t)`.
    pub fn base_harmonics(&self) -> resonance::Result<Vec<Harmonic>> {
        match self {
            Spec::Sinusoid {
                amplitude,
                frequency,
            } => Ok(vec![Sine {
                amplitude: *amplitude,
                frequency: *frequency,
            }
            .into()]),
            Spec::Fourier(series) => fourier_harmonics(series),
        }
    }

    /// This SPEC as a force on one coordinate of a many-DoF system.
    pub fn force(&self) -> Forcing {
        match self {
            Spec::Sinusoid {
                amplitude,
                frequency,
            } => Cosine {
                amplitude: *amplitude,
                frequency: *frequency,
            }
            .into(),
            Spec::Fourier(series) => series.clone().into(),
        }
    }

    /// This SPEC as the displacement of the ground under a many-DoF system.
    pub fn base_motion(&self) -> Forcing {
        match self {
            Spec::Sinusoid {
                amplitude,
                frequency,
            } => Sine {
                amplitude: *amplitude,
                frequency: *frequency,
            }
            .into(),
            Spec::Fourier(series) => series.clone().into(),
        }
    }
}

/// Parses `[COORD:]SPEC` (the value of `--forcing`).
pub fn input(text: &str) -> Result<Input, String> {
    let open = text.find('(').unwrap_or(text.len());
    let (coordinate, spec_text) = match text[..open].find(':') {
        Some(colon) => {
            let name = text[..colon].trim();
            if name.is_empty() {
                return Err(format!(
                    "'{text}' has nothing before ':'; name the coordinate (COORD:SPEC) or leave out the ':'"
                ));
            }
            (Some(name.to_string()), &text[colon + 1..])
        }
        None => (None, text),
    };
    Ok(Input {
        coordinate,
        spec: spec(spec_text)?,
    })
}

/// Parses a SPEC (the value of `--base`, and `--forcing` after its `COORD:`).
pub fn spec(text: &str) -> Result<Spec, String> {
    let text = text.trim();
    let kinds = || names::list(KINDS.iter().map(|k| k.0));
    let Some(open) = text.find('(') else {
        return Err(format!(
            "'{text}' is not an input SPEC; write KIND(KEY=VALUE, ...) with KIND one of {}, for example {}",
            kinds(),
            example("sinusoid")
        ));
    };
    let kind = text[..open].trim();
    let Some(&(kind, keys, required)) = KINDS.iter().find(|k| k.0 == kind) else {
        let suggestion = names::closest(kind, KINDS.iter().map(|k| k.0))
            .map(|s| format!(" (did you mean '{s}'?)"))
            .unwrap_or_default();
        return Err(format!(
            "unknown input kind '{kind}'{suggestion}; the kinds are: {}, for example {}",
            kinds(),
            example("sinusoid")
        ));
    };
    let Some(body) = text[open + 1..].strip_suffix(')') else {
        return Err(format!(
            "'{text}' does not end with ')'; close the parentheses, for example {}",
            example(kind)
        ));
    };
    let mut values: Vec<Option<Value>> = vec![None; keys.len()];
    for item in split_top_level(body) {
        let item = item.trim();
        if item.is_empty() {
            continue;
        }
        let Some((key, value)) = item.split_once('=') else {
            return Err(format!(
                "'{item}' in {kind}(...) is not KEY=VALUE; the keys of {kind} are: {}, for example {}",
                names::list(keys.iter().copied()),
                example(kind)
            ));
        };
        let key = key.trim();
        let Some(slot) = keys.iter().position(|k| *k == key) else {
            let suggestion = names::closest(key, keys.iter().copied())
                .map(|s| format!(" (did you mean '{s}'?)"))
                .unwrap_or_default();
            return Err(format!(
                "unknown key '{key}' in {kind}(...){suggestion}; the keys of {kind} are: {}",
                names::list(keys.iter().copied())
            ));
        };
        if values[slot].is_some() {
            return Err(format!(
                "the key '{key}' is given twice in {kind}(...); give each key once"
            ));
        }
        values[slot] = Some(Value::parse(kind, key, value.trim())?);
    }
    if let Some(missing) = (0..keys.len()).find(|&i| required[i] && values[i].is_none()) {
        return Err(format!(
            "{kind}(...) needs {}=..., which is missing; for example {}",
            keys[missing],
            example(kind)
        ));
    }
    // Every required key is present, and lists are lists (`Value::parse`).
    let mut take = |i: usize| values[i].take();
    let number = |v: Option<Value>| match v {
        Some(Value::Number(x)) => x,
        _ => 0.0,
    };
    let list = |v: Option<Value>| match v {
        Some(Value::List(x)) => x,
        _ => Vec::new(),
    };
    Ok(match kind {
        "sinusoid" => Spec::Sinusoid {
            amplitude: number(take(0)),
            frequency: number(take(1)),
        },
        _ => Spec::Fourier(Fourier {
            a0: number(take(0)),
            a: list(take(1)),
            b: list(take(2)),
            frequency: number(take(3)),
        }),
    })
}

/// A key's value: a number, or a list `[x, y, ..]` for a Fourier series' `a` and `b`.
#[derive(Clone, Debug)]
enum Value {
    Number(f64),
    List(Vec<f64>),
}

impl Value {
    fn parse(kind: &str, key: &str, text: &str) -> Result<Value, String> {
        let is_list = kind == "fourier" && (key == "a" || key == "b");
        if is_list {
            let Some(inner) = text.strip_prefix('[').and_then(|t| t.strip_suffix(']')) else {
                return Err(format!(
                    "{key}={text} in {kind}(...) is not a list; write {key}=[..] with the coefficients of the harmonics 1, 2, .. (or {key}=[] for none)"
                ));
            };
            if inner.trim().is_empty() {
                return Ok(Value::List(Vec::new()));
            }
            return inner
                .split(',')
                .enumerate()
                .map(|(i, x)| {
                    number(x.trim()).map_err(|why| {
                        format!(
                            "element {} of {key} in {kind}(...) {why}; write {key}=[1, 0.5, ..]",
                            i + 1
                        )
                    })
                })
                .collect::<Result<_, _>>()
                .map(Value::List);
        }
        number(text).map(Value::Number).map_err(|why| {
            format!(
                "the value of {key} in {kind}(...) {why}; for example {}",
                example(kind)
            )
        })
    }
}

/// Splits at the commas that are not inside `[..]`.
fn split_top_level(body: &str) -> Vec<&str> {
    let (mut depth, mut start, mut parts) = (0i32, 0, Vec::new());
    for (i, c) in body.char_indices() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&body[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&body[start..]);
    parts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinusoids_in_any_order_and_spacing() {
        let expected = Spec::Sinusoid {
            amplitude: 2.0,
            frequency: 8.5,
        };
        assert_eq!(
            spec("sinusoid(amplitude=2, frequency=8.5)").unwrap(),
            expected
        );
        assert_eq!(
            spec(" sinusoid( frequency = 8.5 ,amplitude=2 ) ").unwrap(),
            expected
        );
        let h = expected.force_harmonics().unwrap();
        assert_eq!((h[0].cosine, h[0].sine, h[0].frequency), (2.0, 0.0, 8.5));
        let h = expected.base_harmonics().unwrap();
        assert_eq!((h[0].cosine, h[0].sine, h[0].frequency), (0.0, 2.0, 8.5));
    }

    #[test]
    fn fourier_lists_default_to_empty() {
        let f = spec("fourier(b=[1, 0, 0.25], a0=1, a=[0,0,0], frequency=3)").unwrap();
        assert_eq!(
            f,
            Spec::Fourier(Fourier {
                a0: 1.0,
                a: vec![0.0; 3],
                b: vec![1.0, 0.0, 0.25],
                frequency: 3.0
            })
        );
        let Spec::Fourier(mean) = spec("fourier(a0=4,frequency=2)").unwrap() else {
            panic!("a Fourier series")
        };
        assert!(mean.a.is_empty() && mean.b.is_empty());
        let h = Spec::Fourier(mean).force_harmonics().unwrap();
        assert_eq!((h.len(), h[0].cosine, h[0].frequency), (1, 2.0, 0.0)); // a0 / 2
    }

    #[test]
    fn coordinates_before_the_spec() {
        let i = input("x4:sinusoid(amplitude=1, frequency=2)").unwrap();
        assert_eq!(i.coordinate.as_deref(), Some("x4"));
        assert_eq!(
            input("sinusoid(amplitude=1, frequency=2)")
                .unwrap()
                .coordinate,
            None
        );
        assert!(input(":sinusoid(amplitude=1, frequency=2)")
            .unwrap_err()
            .contains("nothing before ':'"));
    }

    #[test]
    fn mistakes_say_what_to_write() {
        let e = spec("sinusoid(amplitde=1, frequency=2)").unwrap_err();
        assert_eq!(
            e,
            "unknown key 'amplitde' in sinusoid(...) (did you mean 'amplitude'?); the keys of sinusoid are: amplitude, frequency"
        );
        let e = spec("sinusiod(amplitude=1, frequency=2)").unwrap_err();
        assert!(
            e.starts_with("unknown input kind 'sinusiod' (did you mean 'sinusoid'?)"),
            "{e}"
        );
        assert!(spec("sinusoid(amplitude=1)")
            .unwrap_err()
            .contains("needs frequency="));
        assert!(spec("fourier(a0=1)")
            .unwrap_err()
            .contains("needs frequency=..., which is missing"));
        assert!(spec("fourier(frequency=1)")
            .unwrap_err()
            .contains("needs a0="));
        assert!(spec("sinusoid(amplitude=1, amplitude=2, frequency=1)")
            .unwrap_err()
            .contains("given twice"));
        assert!(spec("fourier(a0=0, a=1, frequency=1)")
            .unwrap_err()
            .contains("is not a list"));
        assert!(spec("fourier(a0=0, a=[1,x], frequency=1)")
            .unwrap_err()
            .contains("element 2 of a"));
        assert!(spec("sinusoid(amplitude=1, frequency=2")
            .unwrap_err()
            .contains("')'"));
        assert!(spec("sinusoid").unwrap_err().contains("KIND(KEY=VALUE"));
        assert!(spec("sinusoid(amplitude, frequency=2)")
            .unwrap_err()
            .contains("not KEY=VALUE"));
    }
}
