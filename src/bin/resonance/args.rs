//! The small value syntaxes of the command line: `NAME=VALUE` and frequency lists. Each
//! parser returns the message clap shows for a malformed value (a usage error).

/// A `--set NAME=VALUE`: which name to change, and to what.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// A constant, coordinate or speed of the system.
    pub name: String,
    /// The new value (checked finite by the library's setter).
    pub value: f64,
}

/// Parses `NAME=VALUE`, spaces around either side allowed.
pub fn assignment(text: &str) -> Result<Assignment, String> {
    let Some((name, value)) = text.split_once('=') else {
        return Err(format!(
            "expected NAME=VALUE, for example damping=2; '{text}' has no '='"
        ));
    };
    let name = name.trim();
    if name.is_empty() {
        return Err(format!(
            "'{text}' has no name before '='; write NAME=VALUE, for example damping=2"
        ));
    }
    let value = number(value.trim()).map_err(|why| {
        format!("the value of '{name}' {why}; write NAME=VALUE, for example {name}=2")
    })?;
    Ok(Assignment {
        name: name.to_string(),
        value,
    })
}

/// A number as the command line takes it: a decimal or scientific literal (`2`, `-0.5`,
/// `1e-3`); `inf` and `nan` are read too, so the library can say why they are refused.
pub fn number(text: &str) -> Result<f64, String> {
    if text.is_empty() {
        return Err("is missing".to_string());
    }
    text.parse::<f64>()
        .map_err(|_| format!("'{text}' is not a number"))
}

/// The frequencies of a sweep, in rad/s.
#[derive(Clone, Debug, PartialEq)]
pub struct Frequencies(pub Vec<f64>);

/// Parses `W1,W2,..` or `START:STOP:N` (N evenly spaced values, both ends included).
pub fn frequencies(text: &str) -> Result<Frequencies, String> {
    let fix = "write a list such as 1,2.5,10 or a range START:STOP:N such as 0:50:200";
    if text.contains(':') {
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        let [start, stop, count] = parts[..] else {
            return Err(format!(
                "'{text}' has {} parts separated by ':', but a range has three (START:STOP:N); {fix}",
                parts.len()
            ));
        };
        let start = number(start).map_err(|why| format!("the range's START {why}; {fix}"))?;
        let stop = number(stop).map_err(|why| format!("the range's STOP {why}; {fix}"))?;
        let n: usize = count.parse().map_err(|_| {
            format!("the range's N, '{count}', is not a whole number of frequencies; {fix}")
        })?;
        if n < 2 {
            return Err(format!(
                "the range {text} asks for {n} frequencies, but a range needs at least 2 (both ends); to give one frequency, write it alone"
            ));
        }
        let step = (stop - start) / (n - 1) as f64;
        let mut values: Vec<f64> = (0..n).map(|i| start + step * i as f64).collect();
        values[n - 1] = stop; // exactly STOP, whatever the rounding of the steps
        return Ok(Frequencies(values));
    }
    text.split(',')
        .enumerate()
        .map(|(i, item)| {
            number(item.trim())
                .map_err(|why| format!("the frequency at position {} {why}; {fix}", i + 1))
        })
        .collect::<Result<_, _>>()
        .map(Frequencies)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignments() {
        let a = assignment(" damping = 2.5 ").unwrap();
        assert_eq!((a.name.as_str(), a.value), ("damping", 2.5));
        assert!(assignment("damping").unwrap_err().contains("no '='"));
        assert!(assignment("=2").unwrap_err().contains("no name"));
        assert!(assignment("damping=two")
            .unwrap_err()
            .contains("'two' is not a number"));
    }

    #[test]
    fn frequency_lists_and_ranges() {
        assert_eq!(frequencies("1, 2.5,10").unwrap().0, [1.0, 2.5, 10.0]);
        assert_eq!(frequencies("0:1:5").unwrap().0, [0.0, 0.25, 0.5, 0.75, 1.0]);
        let r = frequencies("0:0.3:7").unwrap().0;
        assert_eq!(r.len(), 7);
        assert_eq!(r[6], 0.3);
        assert!(frequencies("0:1").unwrap_err().contains("three"));
        assert!(frequencies("0:1:1").unwrap_err().contains("at least 2"));
        assert!(frequencies("0:1:x").unwrap_err().contains("whole number"));
        assert!(frequencies("1,,2")
            .unwrap_err()
            .contains("position 2 is missing"));
    }
}
