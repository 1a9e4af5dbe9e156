//! `resonance frequency-response`: the steady-state amplitude and phase lag of one
//! coordinate under `F cos(w t)` on another, over a sweep of frequencies.
//!
//! One degree of freedom uses `SingleDoFLinear::frequency_response`, several the
//! receptance `H(w) = (K - w² M + i w C)⁻¹` (amplitude `|F| |H_out,in|`, lag `-arg H`).
//! At an undamped resonance the library refuses the point; the sweep writes it as
//! `W,inf,π/2` (the lag jumps from 0 to π there), says so on stderr and goes on.

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use resonance::linear::{FrequencyResponse, Receptance};
use resonance::plot::FrequencyResponsePlot;
use resonance::systems::BuiltIn;
use resonance::{Error, Group, System};

use crate::cli::FrequencyResponseArgs;
use crate::failure::{Failure, Outcome};
use crate::{load, output};

/// Points of the default sweep, from 0 to 5 times the largest natural frequency (the
/// original's frequency-response plot grid).
const DEFAULT_POINTS: usize = 200;

/// Computes the sweep and writes the CSV (stdout by default) and the plot.
pub fn run(args: &FrequencyResponseArgs) -> Outcome {
    let loaded = load::system(&args.system)?.linearized()?;
    let (mut sys, name) = (loaded.system, loaded.name.as_str());
    let amplitude = force_amplitude(args.amplitude)?;
    let (response, output_name, natural) = match &mut sys {
        BuiltIn::NonLinear(_) => {
            return Err(Failure::new(
                format!("'{name}' is nonlinear, and a frequency response needs a linear system"),
                format!("see the modes of its linearization with `resonance modes {name}`, or pick a linear system from `resonance list`"),
            ))
        }
        BuiltIn::SingleDoF(s) => {
            let coordinate = coordinate_names(s.as_ref()).remove(0);
            for (flag, given) in [("--input", &args.input), ("--output", &args.output)] {
                if let Some(c) = given.as_deref().filter(|c| *c != coordinate) {
                    return Err(Error::unknown_name(c, flag, [coordinate.as_str()]).into());
                }
            }
            let wn = s.natural_frequency()?;
            let frequencies = sweep(args, wn, name)?;
            let response = each(&frequencies, name, |w| {
                let r = s.frequency_response(&[w], amplitude)?;
                Ok((r.amplitudes[0], r.phases[0]))
            })?;
            (response, coordinate, vec![wn])
        }
        BuiltIn::ManyDoF(s) => {
            let names = coordinate_names(s.as_ref());
            // One coordinate (a model file's linearization) needs no naming.
            let only = (names.len() == 1).then(|| names[0].clone());
            let (Some(input), Some(output)) = (
                args.input.as_ref().or(only.as_ref()),
                args.output.as_ref().or(only.as_ref()),
            ) else {
                return Err(Failure::new(
                    format!("'{name}' has {} coordinates, so the frequency response needs the coordinate forced and the one observed", names.len()),
                    format!("add --input COORD --output COORD with COORD one of {}, for example --input {} --output {}", resonance::sym::names::list(&names), names[0], names[names.len() - 1]),
                ));
            };
            // Checks both names once, with the library's message for an unknown one.
            Receptance::of(s.as_ref(), &[])?.entry(output, input)?;
            let modes = s.damped_modes()?;
            let natural: Vec<f64> = modes
                .modes()
                .iter()
                .filter(|m| m.eigenvalue.im > 0.0)
                .map(|m| m.natural_frequency())
                .collect();
            let largest = modes
                .modes()
                .iter()
                .map(|m| m.natural_frequency())
                .fold(0.0, f64::max);
            let frequencies = sweep(args, largest, name)?;
            let response = each(&frequencies, name, |w| {
                let h = Receptance::of(s.as_ref(), &[w])?;
                let entry = h.entry(output, input)?[0];
                Ok((amplitude * entry.norm(), h.phase(output, input)?[0]))
            })?;
            (response, output.clone(), natural)
        }
    };
    if let Some(path) = &args.plot {
        plot(&sys, name, &response, &output_name, natural, args, path)?;
    }
    match &args.csv {
        Some(path) => output::csv(&response, path),
        None if args.plot.is_none() => output::csv(&response, Path::new("-")),
        None => Ok(()),
    }
}

/// `|F|`, refusing a force that is not a number.
fn force_amplitude(amplitude: f64) -> Outcome<f64> {
    if !amplitude.is_finite() {
        return Err(Failure::new(
            format!("--amplitude is {amplitude}, but the force amplitude must be a finite number"),
            "give the amplitude of F cos(w t) in N, for example --amplitude 1",
        ));
    }
    Ok(amplitude.abs())
}

/// The coordinate names of a system, in order.
fn coordinate_names(sys: &dyn System) -> Vec<String> {
    let p = sys.model().parameters();
    p.names(Group::Coordinate).map(str::to_string).collect()
}

/// The frequencies asked for, or the default grid up to 5 times `largest` (rad/s).
fn sweep(args: &FrequencyResponseArgs, largest: f64, name: &str) -> Outcome<Vec<f64>> {
    let Some(given) = &args.frequencies else {
        if largest.is_nan() || largest <= 0.0 {
            return Err(Failure::new(
                format!("'{name}' has no positive natural frequency ({largest} rad/s), so the default sweep from 0 to 5 times it is empty"),
                "give the frequencies with --frequencies, for example --frequencies 0:20:200",
            ));
        }
        let last = (DEFAULT_POINTS - 1) as f64;
        return Ok((0..DEFAULT_POINTS)
            .map(|i| 5.0 * largest * i as f64 / last)
            .collect());
    };
    if let Some((i, w)) = given
        .0
        .iter()
        .enumerate()
        .find(|(_, w)| !(w.is_finite() && **w >= 0.0))
    {
        return Err(Failure::new(
            format!("--frequencies: the frequency at position {} is {w} rad/s, but forcing frequencies must be finite and zero or more", i + 1),
            "give angular frequencies in rad/s, for example --frequencies 0:20:200",
        ));
    }
    Ok(given.0.clone())
}

/// The amplitude and lag at every frequency, a refused undamped resonance written as
/// `inf` with the lag π/2 (and said on stderr).
fn each(
    frequencies: &[f64],
    name: &str,
    mut at: impl FnMut(f64) -> resonance::Result<(f64, f64)>,
) -> Outcome<FrequencyResponse> {
    let mut response = FrequencyResponse {
        frequencies: frequencies.to_vec(),
        amplitudes: Vec::with_capacity(frequencies.len()),
        phases: Vec::with_capacity(frequencies.len()),
    };
    for &w in frequencies {
        let (amplitude, phase) = match at(w) {
            Ok(point) => point,
            Err(Error::UndampedResonance { .. } | Error::SingularDynamicStiffness { .. })
                if w > 0.0 =>
            {
                eprintln!("note: {w} rad/s is an undamped natural frequency of '{name}', where the steady-state amplitude is unbounded; written as inf with the lag π/2 (add damping with --set to see a finite peak)");
                (f64::INFINITY, FRAC_PI_2)
            }
            Err(e) => return Err(e.into()),
        };
        response.amplitudes.push(amplitude);
        response.phases.push(phase);
    }
    Ok(response)
}

/// Plots amplitude and lag against frequency, with a line at each natural frequency; the
/// unbounded points of an undamped resonance are left out of the picture.
fn plot(
    sys: &BuiltIn,
    name: &str,
    response: &FrequencyResponse,
    output: &str,
    natural: Vec<f64>,
    args: &FrequencyResponseArgs,
    path: &Path,
) -> Outcome {
    let finite: Vec<usize> = (0..response.len())
        .filter(|&i| response.amplitudes[i].is_finite())
        .collect();
    let pick = |v: &[f64]| finite.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let unit = sys.as_system().model().parameters().unit(output)?;
    let label = match unit {
        Some(u) => format!("{output} amplitude [{u}]"),
        None => format!("{output} amplitude"),
    };
    let on = args
        .input
        .as_deref()
        .map_or(String::new(), |input| format!(" on {input}"));
    FrequencyResponsePlot::new(
        pick(&response.frequencies),
        pick(&response.amplitudes),
        pick(&response.phases),
    )?
    .natural_frequencies(natural)
    .amplitude_label(label)
    .title(format!(
        "{}: {output} under the force {} cos(ωt){on}",
        name, args.amplitude
    ))
    .save(path)?;
    Ok(())
}
