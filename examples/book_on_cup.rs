//! Topics 2 and 13, a book balancing on a cup: its free response, the period read off the
//! time series as a student reads it off a video, how the book's length (its inertia)
//! changes the period, and the stability threshold: the book rocks back only while the
//! cup's radius exceeds half the book's thickness.
//!
//! Headline: the period estimated from the simulated swing matches the linear model's
//! `T = 2π sqrt((t²/3 + l²/12) / (g (r − t/2)))` = 0.855446730848975 s at the defaults.
//!
//! Run with `cargo run --release --example book_on_cup`; it writes into
//! `target/examples/book_on_cup/`. `RESONANCE_SHORT=1` animates fewer frames.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;
use resonance::prelude::*;

fn main() -> Outcome {
    let out = out_dir("book_on_cup")?;
    let mut book = resonance::systems::book_on_cup();
    println!("{book}");

    // Released from 0.1 rad (5.7 degrees), 10 s at 1 kHz: the zero crossings give the period.
    book.set_coordinate("book_angle", 0.1)?;
    let swing = book.free_response(Sampling::until(10.0).at_rate(1000.0))?;
    let measured = estimate_period_interpolated(swing.time(), swing.column("book_angle")?)?;
    let (t, l, r, g): (f64, f64, f64, f64) = (0.029, 0.238, 0.042, 9.81);
    let closed_form = 2.0 * PI * ((t * t / 3.0 + l * l / 12.0) / (g * (r - t / 2.0))).sqrt();
    println!(
        "period from the time series: {measured:.6} s ({:.4} Hz); the model's: {:.6} s",
        1.0 / measured,
        book.period()?
    );
    check(
        "period 2 pi sqrt((t^2/3 + l^2/12) / (g (r - t/2))) [s]",
        measured,
        closed_form,
        1e-6,
    )?;
    let path = out.join("free_response.png");
    swing
        .time_history(&["book_angle", "book_angle_vel"])?
        .title("Book on a cup released from 0.1 rad")
        .save(&path)?;
    wrote(&path);

    // A longer book has more inertia about the contact point: it rocks more slowly.
    println!("\nbook length [m]  period [s]  natural frequency [Hz]");
    let lengths: Vec<f64> = (0..=20).map(|i| 0.1 + 0.02 * i as f64).collect();
    let mut periods = Vec::new();
    for &length in &lengths {
        book.set_constant("length", length)?;
        periods.push(book.period()?);
        if (length * 100.0).round() as i64 % 10 == 0 {
            println!(
                "{length:15.2}  {:10.4}  {:22.4}",
                book.period()?,
                book.natural_frequency_hz()?
            );
        }
    }
    book.set_constant("length", l)?;
    let path = out.join("period_against_length.png");
    XyPlot::new()
        .line(&lengths, &periods, "linear model")
        .x_label("book length [m]")
        .y_label("period [s]")
        .title("A longer book rocks more slowly (t = 29 mm, r = 42 mm)")
        .save(&path)?;
    wrote(&path);

    // The threshold: k = g (r - t/2) changes sign at t = 2 r.
    println!("\nthickness [m]  stiffness per unit mass [m²/s²]  regime");
    for thickness in [0.029, 0.06, 0.084, 0.1] {
        book.set_constant("thickness", thickness)?;
        let (_, _, k) = book.canonical_coefficients()?.as_tuple();
        let regime = if k > 0.0 {
            format!("rocks back: {}", book.damping_regime()?)
        } else if k == 0.0 {
            "neutral: t = 2 r".to_string()
        } else {
            let tipped = book.free_response(1.0)?;
            format!(
                "falls off: {:.2} rad after 1 s",
                tipped.column("book_angle")?[100]
            )
        };
        println!("{thickness:13.3}  {k:31.5}  {regime}");
    }
    book.set_constant("thickness", t)?;
    println!(
        "stable while the cup's radius {r} m exceeds half the thickness: t < {:.3} m",
        2.0 * r
    );

    // The animation of the rocking book, from a bigger angle so the motion shows.
    book.set_coordinate("book_angle", 0.3)?;
    let rocking = book.free_response(pick(2.0 * closed_form, 0.3))?;
    let animation = book
        .animate_configuration(&rocking, pick(20.0, 10.0))?
        .size(480, 360);
    let path = out.join("book_on_cup.gif");
    animation.save(&path)?;
    wrote(&path);
    let path = out.join("book_on_cup.png");
    book.configuration_drawing_at(closed_form / 8.0)?
        .set_size(600, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
