//! `resonance fit`: the period, natural frequency and damping ratio of a measured free
//! decay by the damped-sinusoid fit, the logarithmic decrement and the spectrum, side by
//! side with their uncertainties (the library's `resonance::measured::analyse`); or the
//! half-power damping ratio of a measured frequency response.
//!
//! A file is a frequency response when it has a `frequency` column (rad/s, or headed
//! `frequency [Hz]`) and an `amplitude` column, and no time column; otherwise it is a time
//! series with the time in `time` (or the column `--time` names).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use clap::Args;
use resonance::linear::FrequencyResponse;
use resonance::measured::{
    analyse, read_csv_with_time, Analysis, DecayEstimate, Detrend, Preparation, Warning,
};
use resonance::plot::XyPlot;
use resonance::Error;
use serde_json::{json, Map, Value};

use crate::failure::{Failure, Outcome};
use crate::output;

/// `resonance fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// The CSV file: a time series (a time column and the measured column), or a
    /// frequency response (`frequency` in rad/s or `frequency [Hz]`, `amplitude`,
    /// optionally `phase`).
    #[arg(value_name = "DATA.csv")]
    pub data: PathBuf,

    /// The column to analyse (needed when the file has more than one besides the time).
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,

    /// The name of the time column.
    #[arg(long, value_name = "NAME", default_value = "time")]
    pub time: String,

    /// Remove a linear drift (a straight line through the means of the cycles) instead
    /// of a constant offset.
    #[arg(long)]
    pub detrend: bool,

    /// Resample unevenly spaced samples onto an even grid (linear interpolation, the
    /// same number of samples) instead of refusing them.
    #[arg(long)]
    pub resample: bool,

    /// Print JSON: {"column", "samples", "offset", "fit", "log_decrement", "spectrum",
    /// ...}, each estimate {"damped_period", "natural_frequency", "natural_frequency_hz",
    /// "damping_ratio", each with "<name>_sigma", "warnings"} or {"refused": "why"}.
    #[arg(long)]
    pub json: bool,

    /// Plot the data with the fitted curve (.png or .svg).
    #[arg(long, value_name = "PATH.png|PATH.svg")]
    pub plot: Option<PathBuf>,
}

/// Reads the file, analyses it and prints the estimates.
pub fn run(args: &FitArgs) -> Outcome {
    let path = &args.data;
    let text = std::fs::read_to_string(path).map_err(|e| {
        Failure::new(
            format!("could not read {}: {e}", path.display()),
            "check the path of DATA.csv (a relative path starts from the directory you run resonance in)",
        )
    })?;
    let header = header(&text);
    let has = |name: &str| header.iter().any(|(n, _)| n.eq_ignore_ascii_case(name));
    if has("frequency") && has("amplitude") && !has(&args.time) {
        return frequency_response(args, &text, &header);
    }
    let data = read_csv_with_time(path, &args.time).map_err(|e| match e {
        Error::CsvNoTimeColumn {
            source_name,
            time,
            columns,
            ..
        } => Failure::new(
            format!("{source_name} has no time column '{time}'; its columns are: {}", columns.join(", ")),
            "name the time column with --time NAME (a frequency response needs the columns frequency and amplitude)",
        ),
        other => other.into(),
    })?;
    let names: Vec<String> = data.column_names().iter().map(|n| n.to_string()).collect();
    let column = match &args.column {
        Some(c) => {
            if !names.iter().any(|n| n == c) {
                return Err(Error::unknown_name(c, "--column", &names).into());
            }
            c.clone()
        }
        None if names.len() == 1 => names[0].clone(),
        None => {
            return Err(Failure::new(
                format!(
                    "{} has {} columns besides the time ({}), and fit analyses one",
                    path.display(),
                    names.len(),
                    names.join(", ")
                ),
                format!(
                    "name it with --column NAME, for example --column {}",
                    names.first().map_or("x", String::as_str)
                ),
            ))
        }
    };
    let (t, x) = (data.time(), data.column(&column)?);
    let preparation = Preparation {
        detrend: if args.detrend {
            Detrend::Linear
        } else {
            Detrend::Offset
        },
        resample: args.resample,
    };
    let analysis = analyse(t, x, &preparation).map_err(|e| match e {
        Error::UnevenSampling {
            index,
            step,
            expected,
            ..
        } => Failure::new(
            format!(
                "the samples of {} are not evenly spaced: the step before sample {index} is {step} s, but the mean step is {expected} s",
                path.display()
            ),
            "add --resample to resample the record onto an even grid (linear interpolation)",
        ),
        other => other.into(),
    })?;
    let unit = data.unit(&column)?.map(str::to_string);
    if let Some(plot_path) = &args.plot {
        plot(&analysis, t, x, &column, unit.as_deref(), path, plot_path)?;
    }
    if args.json {
        let text = serde_json::to_string_pretty(&json_of(&analysis, &column)).unwrap_or_default();
        output::print(&text)
    } else {
        output::print(&text_of(&analysis, &column, unit.as_deref(), path))
    }
}

/// The header's names and units.
fn header(text: &str) -> Vec<(String, Option<String>)> {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let Ok(header) = reader.headers() else {
        return Vec::new();
    };
    header
        .iter()
        .map(|field| match field.rfind('[') {
            Some(open) if field.ends_with(']') && open > 0 => (
                field[..open].trim().to_string(),
                Some(field[open + 1..field.len() - 1].trim().to_string()),
            ),
            _ => (field.to_string(), None),
        })
        .collect()
}

/// A refusal as the command line says it.
fn refusal(e: &Error) -> String {
    match e {
        Error::FitFailed { .. } => "the damped-sinusoid fit did not converge: the record may not be a damped sinusoid (look at it with --plot)".to_string(),
        other => other.to_string(),
    }
}

/// A warning as the command line says it.
fn warning(w: &Warning) -> String {
    match w {
        Warning::Drift { .. } => format!("{w} (--detrend)"),
        other => other.to_string(),
    }
}

fn estimate_json(e: &Result<DecayEstimate, Error>) -> Value {
    match e {
        Err(e) => json!({ "refused": refusal(e) }),
        Ok(d) => {
            let mut m = Map::new();
            m.insert("damped_period".into(), json!(d.damped_period));
            m.insert("damped_period_sigma".into(), json!(d.damped_period_sigma));
            m.insert("natural_frequency".into(), json!(d.natural_frequency));
            m.insert(
                "natural_frequency_sigma".into(),
                json!(d.natural_frequency_sigma),
            );
            m.insert(
                "natural_frequency_hz".into(),
                json!(d.natural_frequency_hz()),
            );
            m.insert(
                "natural_frequency_hz_sigma".into(),
                json!(d.natural_frequency_hz_sigma()),
            );
            m.insert("damping_ratio".into(), json!(d.damping_ratio));
            m.insert("damping_ratio_sigma".into(), json!(d.damping_ratio_sigma));
            if !d.peaks.is_empty() {
                m.insert("peaks".into(), json!(d.peaks.len()));
            }
            let warnings: Vec<String> = d.warnings.iter().map(warning).collect();
            m.insert("warnings".into(), json!(warnings));
            Value::Object(m)
        }
    }
}

fn json_of(a: &Analysis, column: &str) -> Value {
    let r = &a.record;
    let crossings = match &a.crossings {
        Ok(p) => json!({
            "damped_period": p.period,
            "damped_period_sigma": p.period_sigma,
            "crossings": p.crossings.len(),
            "warnings": p.warnings.iter().map(warning).collect::<Vec<_>>(),
        }),
        Err(e) => json!({ "refused": refusal(e) }),
    };
    json!({
        "column": column,
        "samples": r.len(),
        "offset": r.offset,
        "fit": estimate_json(&a.fit),
        "log_decrement": estimate_json(&a.log_decrement),
        "spectrum": estimate_json(&a.spectrum),
        "offset_sigma": r.offset_sigma,
        "drift": if r.drift != 0.0 { json!(r.drift) } else { Value::Null },
        "resampled": r.resampled,
        "noise": r.noise,
        "crossings": crossings,
        "warnings": r.warnings.iter().map(warning).collect::<Vec<_>>(),
    })
}

/// `value ± sigma`, both to the decimal of sigma's second significant digit.
fn pm(value: f64, sigma: f64) -> String {
    if !(sigma.is_finite() && sigma > 0.0) {
        return format!("{value:.6} ± 0");
    }
    let digits = (1 - sigma.log10().floor() as i32).clamp(0, 12) as usize;
    format!("{value:.digits$} ± {sigma:.digits$}")
}

fn text_of(a: &Analysis, column: &str, unit: Option<&str>, path: &Path) -> String {
    let r = &a.record;
    let unit = unit.map_or(String::new(), |u| format!(" {u}"));
    let t = r.time();
    let mut out = format!(
        "{}, column '{column}': {} samples from {} s to {} s\n",
        path.display(),
        r.len(),
        t[0],
        t[t.len() - 1]
    );
    out += &format!("offset removed {}{unit}", pm(r.offset, r.offset_sigma));
    if r.drift != 0.0 {
        out += &format!(" and a drift of {:.4e}{unit}/s", r.drift);
    }
    out += &format!("; noise level {:.3e}{unit}\n", r.noise);
    if let Some(how) = &r.resampled {
        out += &format!("resampled by {how}\n");
    }
    out += "\n";
    let rows: [(&str, &Result<DecayEstimate, Error>); 3] = [
        ("fit", &a.fit),
        ("log decrement", &a.log_decrement),
        ("spectrum", &a.spectrum),
    ];
    out += &format!(
        "{:<14} {:>24} {:>24} {:>24} {:>24}\n",
        "estimate", "damped period [s]", "ωn [rad/s]", "fn [Hz]", "ζ"
    );
    let mut notes = Vec::new();
    for (name, e) in rows {
        match e {
            Ok(d) => {
                let zeta = match (d.damping_ratio, d.damping_ratio_sigma) {
                    (Some(z), Some(s)) => pm(z, s),
                    _ => "not measured".to_string(),
                };
                out += &format!(
                    "{name:<14} {:>24} {:>24} {:>24} {:>24}\n",
                    pm(d.damped_period, d.damped_period_sigma),
                    pm(d.natural_frequency, d.natural_frequency_sigma),
                    pm(d.natural_frequency_hz(), d.natural_frequency_hz_sigma()),
                    zeta
                );
                for w in &d.warnings {
                    if !r.warnings.contains(w) {
                        notes.push(format!("{name}: {}", warning(w)));
                    }
                }
            }
            Err(e) => {
                out += &format!("{name:<14} refused\n");
                notes.push(format!("{name}: {}", refusal(e)));
            }
        }
    }
    match &a.crossings {
        Ok(p) => {
            out += &format!(
                "{:<14} {:>24}   (from {} downward zero crossings)\n",
                "crossings",
                pm(p.period, p.period_sigma),
                p.crossings.len()
            )
        }
        Err(e) => {
            out += &format!("{:<14} refused\n", "crossings");
            notes.push(format!("crossings: {}", refusal(e)));
        }
    }
    out += "\nuncertainties are one standard deviation, from the record's noise level\n";
    for w in &r.warnings {
        out += &format!("warning: {}\n", warning(w));
    }
    for n in notes {
        out += &format!("note: {n}\n");
    }
    out
}

/// The data as markers, the fitted curve (with the offset and drift added back) and the
/// log decrement's peaks.
fn plot(
    a: &Analysis,
    t: &[f64],
    x: &[f64],
    column: &str,
    unit: Option<&str>,
    data: &Path,
    path: &Path,
) -> Outcome {
    let r = &a.record;
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let trend = |s: f64| r.offset + r.drift * (s - t0);
    let mut plot = XyPlot::new().points(t, x, "measured");
    if let Some(fit) = &a.fitted {
        let p = &fit.parameters;
        let n = 2000.max(4 * t.len());
        let fine: Vec<f64> = (0..n)
            .map(|i| t0 + (t1 - t0) * i as f64 / (n - 1) as f64)
            .collect();
        let curve: Vec<f64> = fine.iter().map(|&s| p.value(s) + trend(s)).collect();
        let label = format!(
            "fit: ωₙ = {:.4} rad/s ({:.4} Hz), ζ = {:.4}",
            p.natural_frequency,
            p.natural_frequency_hz(),
            p.damping_ratio
        );
        plot = plot.line(&fine, &curve, &label);
    }
    if let Ok(d) = &a.log_decrement {
        let pt: Vec<f64> = d.peaks.iter().map(|p| p.time).collect();
        let pv: Vec<f64> = d.peaks.iter().map(|p| p.value + trend(p.time)).collect();
        let label = match d.damping_ratio {
            Some(z) => format!("peaks of the log decrement: ζ = {z:.4}"),
            None => "peaks of the log decrement".to_string(),
        };
        plot = plot.points(&pt, &pv, &label);
    }
    let y = match unit {
        Some(u) => format!("{column} [{u}]"),
        None => format!("{column} (the file gives no unit)"),
    };
    let name = data.file_name().map_or_else(
        || data.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    );
    plot.x_label("Time [s]")
        .y_label(y)
        .title(format!("{name}: {column}, measured and fitted"))
        .size(900, 500)
        .save(path)?;
    Ok(())
}

/// A frequency-response record: the half-power points and damping ratio.
fn frequency_response(args: &FitArgs, text: &str, header: &[(String, Option<String>)]) -> Outcome {
    let path = &args.data;
    let index = |name: &str| {
        header
            .iter()
            .position(|(n, _)| n.eq_ignore_ascii_case(name))
    };
    let (fi, ai) = (
        index("frequency").unwrap_or(0),
        index("amplitude").unwrap_or(0),
    );
    let scale = match header[fi].1.as_deref() {
        None | Some("rad/s") => 1.0,
        Some("Hz") => 2.0 * PI,
        Some(other) => {
            return Err(Failure::new(
                format!("the frequency column of {} is in '{other}'", path.display()),
                "give the frequency in rad/s (head it `frequency` or `frequency [rad/s]`) or in Hz (`frequency [Hz]`)",
            ))
        }
    };
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let (mut w, mut amp) = (Vec::new(), Vec::new());
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| {
            Failure::new(
                format!("{} cannot be read as CSV: {e}", path.display()),
                "give a header line and one row of numbers per frequency",
            )
        })?;
        let cell = |i: usize, name: &str| -> Outcome<f64> {
            let cell = record.get(i).unwrap_or("");
            cell.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                Failure::new(
                    format!("row {} of {}, column '{name}', holds '{cell}', which is not a finite number", row + 1, path.display()),
                    "give a plain number in every cell (a decimal point, not a comma, and no unit)",
                )
            })
        };
        w.push(scale * cell(fi, "frequency")?);
        amp.push(cell(ai, "amplitude")?);
    }
    let n = w.len();
    let response = FrequencyResponse {
        frequencies: w,
        amplitudes: amp,
        phases: vec![0.0; n],
    };
    let h = response.half_power_bandwidth()?;
    if let Some(plot_path) = &args.plot {
        let level = h.peak_amplitude / 2f64.sqrt();
        let label = format!(
            "half power: ω₁ = {:.4}, ω₂ = {:.4} rad/s, ζ = {:.4}",
            h.lower,
            h.upper,
            h.damping_ratio()
        );
        let unit = header[ai].1.as_deref();
        XyPlot::new()
            .points(&response.frequencies, &response.amplitudes, "measured")
            .line(&[h.lower, h.upper], &[level, level], &label)
            .x_label("Frequency, ω [rad/s]")
            .y_label(unit.map_or("amplitude".to_string(), |u| format!("amplitude [{u}]")))
            .title("Frequency response: half-power bandwidth")
            .size(900, 500)
            .save(plot_path)?;
    }
    if args.json {
        let v = json!({
            "column": "amplitude",
            "samples": n,
            "half_power": {
                "peak_frequency": h.peak_frequency,
                "peak_amplitude": h.peak_amplitude,
                "lower": h.lower,
                "upper": h.upper,
                "natural_frequency": h.natural_frequency(),
                "natural_frequency_hz": h.natural_frequency() / (2.0 * PI),
                "damping_ratio": h.damping_ratio(),
                "approximate_damping_ratio": h.approximate_damping_ratio(),
                "warnings": [],
            }
        });
        output::print(&serde_json::to_string_pretty(&v).unwrap_or_default())
    } else {
        output::print(&format!(
            "{}: a frequency response of {n} frequencies\npeak {:.6} at {:.6} rad/s\nhalf-power points {:.6} and {:.6} rad/s ({:.6} Hz wide)\nωn = {:.6} rad/s ({:.6} Hz), ζ = {:.6} (the textbook (ω2 - ω1) / 2ωp gives {:.6})",
            path.display(),
            h.peak_amplitude,
            h.peak_frequency,
            h.lower,
            h.upper,
            h.bandwidth_hz(),
            h.natural_frequency(),
            h.natural_frequency() / (2.0 * PI),
            h.damping_ratio(),
            h.approximate_damping_ratio()
        ))
    }
}
