//! Topic 22, designing shock absorption for a car from half-car data: a "ground truth"
//! half car makes noisy planar data over a speed hump; from them a student identifies a
//! quarter car for each axle, designs new shock absorbers against a transmissibility
//! criterion, and puts them back into the "real" car.
//!
//! The ground truth is a light van with worn shocks and the driver sitting over the front
//! axle (a forward-control van), three degrees of freedom: body heave `heave` (m, up) at
//! the mass centre, body pitch `pitch` (rad, nose up) and the driver on the seat cushion
//! `seat` (m, up, absolute). Chosen values, typical of such a van:
//!
//! | body (sprung) mass M | 1800 kg | front axle to mass centre a | 1.3 m |
//! | mass centre to rear axle b | 1.7 m | pitch inertia I = M a b | 3978 kg m² |
//! | front springs k_f | 48 kN/m | front shocks c_f | 1400 N s/m |
//! | rear springs k_r | 52 kN/m | rear shocks c_r | 1500 N s/m |
//! | driver and cushion m_s | 90 kg | cushion k_s, c_s | 72 kN/m, 1500 N s/m |
//!
//! The pitch inertia makes the dynamic index `I / (M a b)` one, as it is nearly for most
//! cars (Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, ch. 5): the body then acts as
//! two masses on the axles, `m_f = M b / L` = 1020 kg in front and `m_r = M a / L` = 780 kg
//! at the rear (L = a + b). So the rear axle is exactly a quarter car with
//! `ωn = sqrt(k_r / m_r)` = 8.165 rad/s (1.2995 Hz) and `ζ = c_r / (2 sqrt(k_r m_r))` =
//! 0.1178, while the front carries the driver's seat as a second degree of freedom. The
//! road reaches the rear wheels L / v after the front ones.
//!
//! The student's data: heave and pitch at 100 Hz from markers on the body (seeded noise of
//! 0.5 mm and 0.2 mrad), driving at 8 m/s over a 75 mm, 3.7 m round-top hump, and the axle
//! loads from a weighbridge. The design criterion: no road frequency is amplified more
//! than twice at the body, `max_ω |Z / Y| ≤ 2`.
//!
//! Headline: the rear axle's ωn and ζ identified from the data match the closed forms above
//! within 3 standard errors of the fit; the half car's undamped natural frequencies match
//! the roots of its characteristic polynomial, which factors into `k_r / m_r` and the
//! front-and-seat quadratic; the designed quarter car's damping ratio is the one whose
//! peak transmissibility is 2, and its simulated steady motion at the peak frequency is
//! twice the road's; the "real" car's rear body point, driven by a sinusoidal road under
//! both axles, moves with the rear quarter car's closed-form transmissibility.
//!
//! What the student reports besides: the new shocks meet the criterion on the real van
//! too, and the driver's RMS acceleration over the hump falls, but the peak acceleration
//! grows at the higher speeds: stronger damping passes short, sharp inputs on.
//!
//! Run with `cargo run --release --example shock_absorber_design`; it writes the data and
//! fits, the transmissibilities, the driver's acceleration before and after, a still and
//! an animation of the van into `target/examples/shock_absorber_design/`.
//! `RESONANCE_SHORT=1` records 4 s instead of 8 and animates half a second.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::linear::frequency::sdof_displacement_transmissibility;
use resonance::measured::{fit_damped_sinusoid, DampedSinusoidFit, Noise};
use resonance::prelude::*;

const BODY_MASS: f64 = 1800.0; // kg
const FRONT_TO_CG: f64 = 1.3; // m, a
const CG_TO_REAR: f64 = 1.7; // m, b
const WHEELBASE: f64 = FRONT_TO_CG + CG_TO_REAR; // m, L
const FRONT_STIFFNESS: f64 = 48e3; // N/m
const REAR_STIFFNESS: f64 = 52e3; // N/m
const WORN_FRONT_DAMPING: f64 = 1400.0; // N s/m
const WORN_REAR_DAMPING: f64 = 1500.0; // N s/m
const SEAT_MASS: f64 = 90.0; // kg
const SEAT_STIFFNESS: f64 = 72e3; // N/m
const SEAT_DAMPING: f64 = 1500.0; // N s/m

/// The hump: `h sin²(π s / l)` over its length l (a round-top road hump).
const HUMP_HEIGHT: f64 = 0.075; // m
const HUMP_LENGTH: f64 = 3.7; // m
/// When the front wheels reach the hump.
const HUMP_TIME: f64 = 0.25; // s
const TEST_SPEED: f64 = 8.0; // m/s
const RATE: f64 = 100.0; // Hz, the markers' rate
const HEAVE_NOISE: f64 = 0.5e-3; // m
const PITCH_NOISE: f64 = 0.2e-3; // rad
/// The criterion: the body's displacement transmissibility never above this.
const MAX_TRANSMISSIBILITY: f64 = 2.0;
/// What the design aims at: 5 % under the criterion, a margin for the identification's
/// errors and the simple model's.
const DESIGN_TRANSMISSIBILITY: f64 = 1.9;

fn main() -> Outcome {
    let out = out_dir("shock_absorber_design")?;
    let (a, b, l) = (FRONT_TO_CG, CG_TO_REAR, WHEELBASE);
    let (front_share, rear_share) = (BODY_MASS * b / l, BODY_MASS * a / l);
    let mut van = half_car()?;

    // The truth's undamped natural frequencies, by the library's eigen solver and by the
    // characteristic polynomial: with I = M a b it factors into the rear axle's
    // `k_r - λ m_r` and the front axle's quadratic with the seat.
    let modes = van.undamped_modes()?;
    let (kf, ks, mf, ms) = (FRONT_STIFFNESS, SEAT_STIFFNESS, front_share, SEAT_MASS);
    let (qa, qb, qc) = (mf * ms, -(mf * ks + ms * (kf + ks)), kf * ks);
    let root = (qb * qb - 4.0 * qa * qc).sqrt();
    let mut closed_form = [
        ((-qb - root) / (2.0 * qa)).sqrt(),
        (REAR_STIFFNESS / rear_share).sqrt(),
        ((-qb + root) / (2.0 * qa)).sqrt(),
    ];
    closed_form.sort_by(f64::total_cmp);
    println!("ground truth: the van's undamped natural frequencies");
    for (j, (&w, &expected)) in modes.frequencies().iter().zip(&closed_form).enumerate() {
        check(
            &format!(
                "undamped frequency {} against det(K - w² M) = 0 [rad/s]",
                j + 1
            ),
            w,
            expected,
            1e-9 * expected,
        )?;
    }

    // The student's experiment: the van over the hump, heave and pitch with marker noise.
    let span = pick(8.0, 4.0);
    let test = drive(&mut van, TEST_SPEED, span, RATE)?;
    let mut noise = Noise::seeded(2022);
    let mut heave = test.column("heave")?.to_vec();
    let mut pitch = test.column("pitch")?.to_vec();
    noise.add_gaussian(&mut heave, HEAVE_NOISE)?;
    noise.add_gaussian(&mut pitch, PITCH_NOISE)?;
    let time = test.time();
    let rear_point: Vec<f64> = heave.iter().zip(&pitch).map(|(z, p)| z - b * p).collect();
    let front_point: Vec<f64> = heave.iter().zip(&pitch).map(|(z, p)| z + a * p).collect();
    let point_noise = |arm: f64| HEAVE_NOISE.hypot(arm * PITCH_NOISE);
    println!(
        "\ndata: {} samples of heave and pitch at {RATE} Hz, {TEST_SPEED} m/s over a {} mm hump; body points over the axles z ± arm · pitch (noise {:.2} mm front, {:.2} mm rear)",
        time.len(),
        HUMP_HEIGHT * 1e3,
        point_noise(a) * 1e3,
        point_noise(b) * 1e3
    );

    // Each axle's free decay once its wheels have left the hump: the rear from (L + l)/v,
    // the front from l / v plus 0.6 s for the seat's fast mode to die out.
    let rear_free = HUMP_TIME + (l + HUMP_LENGTH) / TEST_SPEED + 0.05;
    let front_free = HUMP_TIME + HUMP_LENGTH / TEST_SPEED + 0.6;
    let rear_fit = fit_after(time, &rear_point, rear_free)?;
    let front_fit = fit_after(time, &front_point, front_free)?;
    let (rear_w, rear_zeta) = report_fit("rear", &rear_fit);
    let (front_w, front_zeta) = report_fit("front", &front_fit);
    check(
        "rear axle's identified wn against sqrt(k_r / m_r) [rad/s]",
        rear_w,
        (REAR_STIFFNESS / rear_share).sqrt(),
        3.0 * rear_fit.standard_errors.natural_frequency,
    )?;
    check(
        "rear axle's identified zeta against c_r / (2 sqrt(k_r m_r))",
        rear_zeta,
        WORN_REAR_DAMPING / (2.0 * (REAR_STIFFNESS * rear_share).sqrt()),
        3.0 * rear_fit.standard_errors.damping_ratio,
    )?;
    // The front decay is the body-and-seat system's slow mode, not a quarter car's.
    let slow = van
        .damped_modes()?
        .modes()
        .iter()
        .filter(|m| m.is_oscillatory())
        .map(|m| (m.natural_frequency(), m.damping_ratio().unwrap_or(f64::NAN)))
        .min_by(|x, y| (x.0 - front_w).abs().total_cmp(&(y.0 - front_w).abs()))
        .ok_or("the van has no oscillatory mode")?;
    println!(
        "the truth's front body-and-seat mode: wn = {:.4} rad/s, zeta = {:.4}; the body over the front axle alone would have wn = {:.4} rad/s",
        slow.0,
        slow.1,
        (FRONT_STIFFNESS / front_share).sqrt()
    );
    check(
        "front axle's identified wn against the truth's slow front mode [rad/s]",
        front_w,
        slow.0,
        3.0 * front_fit.standard_errors.natural_frequency,
    )?;

    // The student's quarter cars: the weighbridge gives each axle's sprung load (the
    // driver counts on the front axle), the fit gives wn and zeta.
    let front_load = front_share + SEAT_MASS;
    let rear_load = rear_share;
    println!(
        "\nweighbridge: {front_load:.0} kg sprung on the front axle (with the driver), {rear_load:.0} kg on the rear"
    );
    let front_model = QuarterCar::identified(front_load, front_w, front_zeta);
    let rear_model = QuarterCar::identified(rear_load, rear_w, rear_zeta);
    for (axle, q) in [("front", &front_model), ("rear", &rear_model)] {
        println!(
            "{axle} quarter car: m = {:.0} kg, k = m wn² = {:.0} N/m, c = 2 zeta m wn = {:.0} N s/m, peak transmissibility {:.2}",
            q.mass,
            q.stiffness,
            q.damping,
            peak_transmissibility(q.zeta())?
        );
    }

    // The design, analytically: the peak of the base-excitation transmissibility falls as
    // zeta grows, so the least damping meeting the criterion (the best isolation of short
    // bumps) is where the peak is exactly 2; bisection on the closed form.
    let zeta = design_damping_ratio(DESIGN_TRANSMISSIBILITY)?;
    let r_peak = peak_frequency_ratio(zeta);
    println!(
        "\ndesign: max |Z/Y| = {DESIGN_TRANSMISSIBILITY} (the criterion {MAX_TRANSMISSIBILITY} less 5 %) needs zeta = {zeta:.4} (the peak at r = {r_peak:.4}); the criterion itself zeta = {:.4}",
        design_damping_ratio(MAX_TRANSMISSIBILITY)?
    );
    let new_front = 2.0 * zeta * (front_model.stiffness * front_model.mass).sqrt();
    let new_rear = 2.0 * zeta * (rear_model.stiffness * rear_model.mass).sqrt();
    println!(
        "new shocks: front {new_front:.0} N s/m (worn {WORN_FRONT_DAMPING:.0}), rear {new_rear:.0} N s/m (worn {WORN_REAR_DAMPING:.0})"
    );

    // ... and computationally: the library's quarter car with the new rear shocks.
    let mut quarter = resonance::systems::quarter_car();
    quarter.set_constant("sprung_mass", rear_model.mass)?;
    quarter.set_constant("suspension_stiffness", rear_model.stiffness)?;
    quarter.set_constant("suspension_damping", new_rear)?;
    check(
        "designed quarter car's damping ratio, c / (2 sqrt(k m))",
        quarter.damping_ratio()?,
        zeta,
        1e-12,
    )?;
    let wn = quarter.natural_frequency()?;
    let grid: Vec<f64> = (1..=4000).map(|i| i as f64 * 3.0 * wn / 4000.0).collect();
    let curve = quarter.displacement_transmissibility(&grid)?;
    println!(
        "the designed quarter car's transmissibility on a grid to 3 wn: largest {:.5}",
        max_abs(&curve.amplitudes)
    );
    let w_peak = r_peak * wn;
    let road = 0.01;
    let steady = quarter.sinusoidal_base_displacing_response(
        Sine {
            amplitude: road,
            frequency: w_peak,
        },
        ForcingOptions::new(Sampling::until(pick(12.0, 6.0)).at_rate(200.0 * w_peak / (2.0 * PI))),
    )?;
    let last_period = steady.between(
        steady.time()[steady.len() - 1] - 2.0 * PI / w_peak,
        f64::INFINITY,
    )?;
    let amplitude = last_period.max_abs("car_vertical_position")? / road;
    check(
        "designed quarter car's simulated steady |Z/Y| at the peak frequency",
        amplitude,
        DESIGN_TRANSMISSIBILITY,
        (1.0 - (PI / 200.0).cos()) * DESIGN_TRANSMISSIBILITY + 1e-6,
    )?;

    // Back into the "real" van.
    let mut new_van = van.clone();
    new_van.set_constant("front_damping", new_front)?;
    new_van.set_constant("rear_damping", new_rear)?;
    let truth_rear_zeta = new_rear / (2.0 * (REAR_STIFFNESS * rear_share).sqrt());
    let truth_rear = |w: f64| -> Result<f64, resonance::Error> {
        Ok(
            sdof_displacement_transmissibility(rear_share, new_rear, REAR_STIFFNESS, &[w])?
                .amplitudes[0],
        )
    };
    println!(
        "\nthe real van with the new shocks: rear zeta = {truth_rear_zeta:.4} (designed {zeta:.4})"
    );

    // The real van over a sinusoidal road under both axles: the rear body point moves as
    // the rear quarter car, whatever the front does.
    let w_road = peak_frequency_ratio(truth_rear_zeta) * (REAR_STIFFNESS / rear_share).sqrt();
    let sine_run = drive_sine(&mut new_van, TEST_SPEED, road, w_road, pick(16.0, 10.0))?;
    let rear_motion: Vec<f64> = sine_run
        .column("heave")?
        .iter()
        .zip(sine_run.column("pitch")?)
        .map(|(z, p)| z - b * p)
        .collect();
    let samples_per_period = (2.0 * PI / w_road * SINE_RATE).round() as usize;
    let expected = truth_rear(w_road)?;
    let rear_amplitude = max_abs(&rear_motion[rear_motion.len() - samples_per_period..]) / road;
    check(
        "real van's rear body point over a sine road against the quarter car's |Z/Y|",
        rear_amplitude,
        expected,
        (1.0 - (PI / samples_per_period as f64).cos()) * expected + 1e-6,
    )?;

    // The criterion on the real van: each body point over its own axle's road.
    let hz: Vec<f64> = (1..=600).map(|i| i as f64 * 0.01).collect();
    let w: Vec<f64> = hz.iter().map(|f| 2.0 * PI * f).collect();
    let worn_front = axle_transmissibility(&van, &w, Axle::Front)?;
    let designed_front = axle_transmissibility(&new_van, &w, Axle::Front)?;
    let worn_rear = axle_transmissibility(&van, &w, Axle::Rear)?;
    let designed_rear = axle_transmissibility(&new_van, &w, Axle::Rear)?;
    println!("criterion max |Z/Y| <= {MAX_TRANSMISSIBILITY} on the real van (0.01 to 6 Hz):");
    for (what, curve) in [
        ("front, worn shocks", &worn_front),
        ("front, new shocks", &designed_front),
        ("rear, worn shocks", &worn_rear),
        ("rear, new shocks", &designed_rear),
    ] {
        let peak = max_abs(curve);
        println!(
            "  {what:20} {peak:6.3}  {}",
            if peak <= MAX_TRANSMISSIBILITY {
                "meets it"
            } else {
                "misses it"
            }
        );
    }
    // The student's model on a coarser grid, as points, so the real van's curve shows.
    let coarse_hz: Vec<f64> = hz.iter().step_by(10).copied().collect();
    let coarse_w: Vec<f64> = coarse_hz.iter().map(|f| 2.0 * PI * f).collect();
    let student_front = sdof_displacement_transmissibility(
        front_model.mass,
        new_front,
        front_model.stiffness,
        &coarse_w,
    )?
    .amplitudes;
    let path = out.join("transmissibility.png");
    XyPlot::new()
        .line(&hz, &worn_front, "real van, front, worn shocks")
        .line(&hz, &designed_front, "real van, front, new shocks")
        .line(&hz, &worn_rear, "real van, rear, worn shocks")
        .line(&hz, &designed_rear, "real van, rear, new shocks")
        .points(
            &coarse_hz,
            &student_front,
            "student's front quarter car, new shocks",
        )
        .line(
            &[0.0, 6.0],
            &[MAX_TRANSMISSIBILITY; 2],
            "criterion: at most 2",
        )
        .x_label("road frequency [Hz]")
        .y_label("body over axle / road displacement [1]")
        .title("Body transmissibility over each axle, worn and new shocks")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);

    // Ride quality over the hump, worn against new, at three speeds.
    println!("\nover the hump      peak seat acc [m/s²]   rms seat acc [m/s²]   peak pitch [deg]");
    for speed in [5.0, TEST_SPEED, 12.0] {
        let worn = drive(&mut van, speed, span, 200.0)?;
        let new = drive(&mut new_van, speed, span, 200.0)?;
        let stats = |t: &Trajectory| -> Result<(f64, f64, f64), resonance::Error> {
            let acc = t.column("seat_acc")?;
            let rms = (acc.iter().map(|x| x * x).sum::<f64>() / acc.len() as f64).sqrt();
            Ok((max_abs(acc), rms, t.max_abs("pitch")?.to_degrees()))
        };
        let (w, n) = (stats(&worn)?, stats(&new)?);
        println!(
            "{speed:4.1} m/s   worn   {:8.3}               {:8.3}              {:8.3}",
            w.0, w.1, w.2
        );
        println!(
            "           new    {:8.3} ({:+5.1} %)     {:8.3} ({:+5.1} %)    {:8.3} ({:+5.1} %)",
            n.0,
            100.0 * (n.0 / w.0 - 1.0),
            n.1,
            100.0 * (n.1 / w.1 - 1.0),
            n.2,
            100.0 * (n.2 / w.2 - 1.0)
        );
        if speed == TEST_SPEED {
            let path = out.join("hump_before_after.png");
            XyPlot::new()
                .line(worn.time(), worn.column("seat_acc")?, "driver, worn shocks")
                .line(new.time(), new.column("seat_acc")?, "driver, new shocks")
                .x_label("time [s]")
                .y_label("driver's vertical acceleration [m/s²]")
                .title(format!(
                    "The real van at {speed} m/s over a 75 mm, 3.7 m hump"
                ))
                .size(900, 450)
                .save(&path)?;
            wrote(&path);
            // A still with the rear wheels on the hump, then the drive.
            let index = (0.9 * 200.0) as usize;
            let path = out.join("worn_van_on_the_hump.png");
            let mut still = van.configuration_drawing_of(&worn, index)?;
            still.set_size(640, 280).save(&path)?;
            wrote(&path);
            let clip = worn.between(0.0, pick(3.0, 0.5))?;
            let animation = van
                .animate_configuration(&clip, pick(15.0, 10.0))?
                .size(640, 280);
            let path = out.join("worn_van_over_the_hump.gif");
            animation.save(&path)?;
            wrote(&path);
        }
    }

    // The data and the fits.
    let path = out.join("identification.png");
    let fitted = |fit: &DampedSinusoidFit, from: f64| -> (Vec<f64>, Vec<f64>) {
        time.iter()
            .filter(|t| **t >= from)
            .map(|t| (*t, 1e3 * fit.parameters.value(*t)))
            .unzip()
    };
    // Every third sample, so the fits show through.
    let every_third = |x: &[f64]| x.iter().step_by(3).copied().collect::<Vec<f64>>();
    let mm = |x: &[f64]| x.iter().step_by(3).map(|x| 1e3 * x).collect::<Vec<f64>>();
    let (rear_t, rear_x) = fitted(&rear_fit, rear_free);
    let (front_t, front_x) = fitted(&front_fit, front_free);
    XyPlot::new()
        .points(
            &every_third(time),
            &mm(&front_point),
            "body over the front axle, measured (every third sample)",
        )
        .points(
            &every_third(time),
            &mm(&rear_point),
            "body over the rear axle, measured (every third sample)",
        )
        .line(&front_t, &front_x, "front: damped-sinusoid fit")
        .line(&rear_t, &rear_x, "rear: damped-sinusoid fit")
        .x_label("time [s]")
        .y_label("body displacement [mm]")
        .title(format!(
            "Van with worn shocks at {TEST_SPEED} m/s over the hump: data and fits"
        ))
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}

/// The ground truth: the van with worn shocks, at rest.
fn half_car() -> Result<MultiDoFLinearSystem, resonance::Error> {
    let mut van = MultiDoFLinearSystem::named("HalfCarVan");
    for (name, value, unit) in [
        ("body_mass", BODY_MASS, "kg"),
        (
            "pitch_inertia",
            BODY_MASS * FRONT_TO_CG * CG_TO_REAR,
            "kg m²",
        ),
        ("front_to_cg", FRONT_TO_CG, "m"),
        ("cg_to_rear", CG_TO_REAR, "m"),
        ("front_stiffness", FRONT_STIFFNESS, "N/m"),
        ("rear_stiffness", REAR_STIFFNESS, "N/m"),
        ("front_damping", WORN_FRONT_DAMPING, "N s/m"),
        ("rear_damping", WORN_REAR_DAMPING, "N s/m"),
        ("seat_mass", SEAT_MASS, "kg"),
        ("seat_stiffness", SEAT_STIFFNESS, "N/m"),
        ("seat_damping", SEAT_DAMPING, "N s/m"),
        ("travel_speed", TEST_SPEED, "m/s"),
    ] {
        van.add_constant(name, value)?;
        van.set_unit(name, unit)?;
    }
    for (coordinate, speed, unit) in [
        ("heave", "heave_vel", "m"),
        ("pitch", "pitch_vel", "rad"),
        ("seat", "seat_vel", "m"),
    ] {
        van.add_coordinate_with_speed(coordinate, 0.0, speed, 0.0)?;
        van.set_unit(coordinate, unit)?;
    }
    // V = ½ k_f (z + a θ - y_f)² + ½ k_r (z - b θ - y_r)² + ½ k_s (z_s - z - a θ)², the
    // seat on the body over the front axle; the dampers alike.
    let matrix = |front: f64, rear: f64, seat: f64, a: f64, b: f64| {
        dmatrix![
            front + rear + seat, a * (front + seat) - b * rear, -seat;
            a * (front + seat) - b * rear, a * a * (front + seat) + b * b * rear, -a * seat;
            -seat, -a * seat, seat
        ]
    };
    van.set_canonical_matrices(by_name(
        [
            "body_mass",
            "pitch_inertia",
            "seat_mass",
            "front_to_cg",
            "cg_to_rear",
            "front_stiffness",
            "rear_stiffness",
            "seat_stiffness",
            "front_damping",
            "rear_damping",
            "seat_damping",
        ],
        move |[m, i, ms, a, b, kf, kr, ks, cf, cr, cs]| {
            let mass = DMatrix::from_diagonal(&dvector![m, i, ms]);
            (mass, matrix(cf, cr, cs, a, b), matrix(kf, kr, ks, a, b))
        },
    ))?;
    draw(&mut van)?;
    Ok(van)
}

/// The van drawn to scale at the hump, the view following it: wheels on the road (no wheel
/// hop in this model), springs and dampers up to the body, the driver on the cushion.
fn draw(van: &mut MultiDoFLinearSystem) -> Result<(), resonance::Error> {
    const RIDE_HEIGHT: f64 = 1.1; // m, the body's centre above the road at rest
    const WHEEL: f64 = 0.3; // m, radius
    van.set_configuration_drawing(drawing_by_name(
        ["travel_speed", "heave", "pitch", "seat", "time"],
        |[u, z, theta, seat, t], canvas| {
            let (a, b) = (FRONT_TO_CG, CG_TO_REAR);
            let front = *u * (*t - HUMP_TIME); // the front axle's distance past the hump's start
            let centre = front - a;
            let road: Vec<(f64, f64)> = (0..=200)
                .map(|i| centre - 4.0 + 8.0 * i as f64 / 200.0)
                .map(|x| (x, hump(x)))
                .collect();
            canvas.polyline(road).width(3.0);
            let body = |arm: f64| RIDE_HEIGHT + *z + arm * *theta; // over a point arm ahead of the CG
            for (x, arm) in [(front, a), (front - a - b, -b)] {
                let axle = (x, hump(x) + WHEEL);
                canvas.circle(axle, WHEEL).fill(Color::GRAY);
                canvas.spring((x - 0.12, axle.1), (x - 0.12, body(arm) - 0.25), 0.12, 5);
                canvas.damper((x + 0.12, axle.1), (x + 0.12, body(arm) - 0.25), 0.1);
            }
            canvas
                .rectangle((centre, RIDE_HEIGHT + *z), 4.4, 0.5, theta.to_degrees())
                .fill(Color::BLUE);
            let cushion = body(a) + 0.25;
            let driver = RIDE_HEIGHT + 0.85 + *seat; // the driver's centre
            canvas.spring((front, cushion), (front, driver - 0.2), 0.1, 4);
            canvas
                .rectangle((front, driver), 0.35, 0.4, 0.0)
                .fill(Color::ORANGE);
            canvas.text(
                (centre - 3.8, 2.45),
                format!(
                    "t = {:.2} s at {} m/s; pitch {:+.1}°",
                    *t,
                    *u,
                    theta.to_degrees()
                ),
            );
            canvas.xlim(centre - 4.0, centre + 4.0).ylim(-0.2, 2.7);
            canvas.equal_aspect(true);
            canvas
                .xlabel("distance past the hump's start [m]")
                .ylabel("height [m]");
        },
    ))
}

/// Which axle's road a ground motion is.
#[derive(Clone, Copy)]
enum Axle {
    Front,
    Rear,
}

impl Axle {
    /// How heave, pitch and seat move when this axle's road rises by 1 under the van held
    /// rigid on the other axle: its springs stretch by nothing but this axle's, so the
    /// ground pushes with `K r y + C r y'` (see `GroundMotion::with_influence`).
    fn influence(self) -> Vec<f64> {
        let (a, b, l) = (FRONT_TO_CG, CG_TO_REAR, WHEELBASE);
        match self {
            Axle::Front => vec![b / l, 1.0 / l, 1.0],
            Axle::Rear => vec![a / l, -1.0 / l, 0.0],
        }
    }

    /// The body point over this axle, `heave ± arm pitch`, as weights on (heave, pitch, seat).
    fn point(self) -> [f64; 3] {
        match self {
            Axle::Front => [1.0, FRONT_TO_CG, 0.0],
            Axle::Rear => [1.0, -CG_TO_REAR, 0.0],
        }
    }
}

/// The hump's height under a wheel `s` metres past its start.
fn hump(s: f64) -> f64 {
    if (0.0..=HUMP_LENGTH).contains(&s) {
        HUMP_HEIGHT * (PI * s / HUMP_LENGTH).sin().powi(2)
    } else {
        0.0
    }
}

/// The van from rest driving at `speed` over the hump for `span` seconds, sampled at
/// `rate`: the sum of the responses to the front road and to the rear road (the same
/// road L / v later), each an exact ground-excitation response of the linear van.
fn drive(
    van: &mut MultiDoFLinearSystem,
    speed: f64,
    span: f64,
    rate: f64,
) -> Result<Trajectory, resonance::Error> {
    van.set_constant("travel_speed", speed)?;
    let sampling = Sampling::until(span).at_rate(rate);
    let times = sampling.times()?;
    let road = |delay: f64| -> Vec<f64> {
        times
            .iter()
            .map(|t| hump(speed * (t - HUMP_TIME - delay)))
            .collect()
    };
    let front = GroundMotion::new(Forcing::sampled(times.clone(), road(0.0)))
        .with_influence(Axle::Front.influence());
    let rear = GroundMotion::new(Forcing::sampled(times.clone(), road(WHEELBASE / speed)))
        .with_influence(Axle::Rear.influence());
    superpose(van, &[front, rear], sampling)
}

/// The sample rate of the sinusoidal-road check.
const SINE_RATE: f64 = 400.0; // Hz

/// The van from rest on a road `amplitude sin(ω x / v)`: the front wheels see
/// `Y sin ωt`, the rear ones the same L / v later.
fn drive_sine(
    van: &mut MultiDoFLinearSystem,
    speed: f64,
    amplitude: f64,
    w: f64,
    span: f64,
) -> Result<Trajectory, resonance::Error> {
    let wave = |lag: f64| Sinusoid {
        amplitude,
        frequency: w,
        lag: lag + PI / 2.0, // sin(ωt - lag) = cos(ωt - lag - π/2)
    };
    let front = GroundMotion::new(wave(0.0).into()).with_influence(Axle::Front.influence());
    let rear = GroundMotion::new(wave(w * WHEELBASE / speed).into())
        .with_influence(Axle::Rear.influence());
    superpose(
        van,
        &[front, rear],
        Sampling::until(span).at_rate(SINE_RATE),
    )
}

/// The sum of the van's responses from rest to each ground motion: heave, pitch, seat and
/// the seat's acceleration `seat_acc`.
fn superpose(
    van: &mut MultiDoFLinearSystem,
    grounds: &[GroundMotion],
    sampling: Sampling,
) -> Result<Trajectory, resonance::Error> {
    let names = ["heave", "pitch", "seat", "seat_acc"];
    let mut sums: Vec<Vec<f64>> = Vec::new();
    let mut time = Vec::new();
    for ground in grounds {
        let run = van.ground_excitation_response_on(ground, sampling)?;
        time = run.time().to_vec();
        for (j, name) in names.iter().enumerate() {
            let column = run.column(name)?;
            match sums.get_mut(j) {
                Some(sum) => sum.iter_mut().zip(column).for_each(|(s, x)| *s += x),
                None => sums.push(column.to_vec()),
            }
        }
    }
    let mut total = Trajectory::new(time);
    for (name, values) in names.iter().zip(sums) {
        let unit = match *name {
            "pitch" => "rad",
            "seat_acc" => "m/s²",
            _ => "m",
        };
        total.push_column(name, Some(unit), values)?;
    }
    Ok(total)
}

/// |body point over `axle` / that axle's road| of the van at each frequency (rad/s), the
/// other axle's road still: the receptance times the ground's push `(K + iωC) r`.
fn axle_transmissibility(
    van: &MultiDoFLinearSystem,
    w: &[f64],
    axle: Axle,
) -> Result<Vec<f64>, resonance::Error> {
    let m = van.canonical_matrices()?;
    let receptance = van.receptance(w)?;
    let r = DVector::from_vec(axle.influence());
    let point = DVector::from_row_slice(&axle.point());
    let (kr, cr) = (&m.stiffness * &r, &m.damping * &r);
    let mut out = Vec::with_capacity(w.len());
    for (i, &wi) in w.iter().enumerate() {
        let h = receptance
            .matrix(i)
            .ok_or_else(|| resonance::Error::Undefined {
                what: "the axle transmissibility",
                why: format!("the receptance has no matrix at {wi} rad/s"),
            })?;
        let push = kr.map(|x| Complex::new(x, 0.0)) + cr.map(|x| Complex::new(0.0, wi * x));
        let motion = h * push;
        let z: Complex<f64> = point.iter().zip(motion.iter()).map(|(p, x)| x * *p).sum();
        out.push(z.norm());
    }
    Ok(out)
}

/// A damped-sinusoid fit of the samples from `start` on.
fn fit_after(
    time: &[f64],
    signal: &[f64],
    start: f64,
) -> Result<DampedSinusoidFit, resonance::Error> {
    let from = time.iter().position(|t| *t >= start).unwrap_or(time.len());
    fit_damped_sinusoid(&time[from..], &signal[from..])
}

/// Prints an axle's identified wn and zeta with their standard errors; returns them.
fn report_fit(axle: &str, fit: &DampedSinusoidFit) -> (f64, f64) {
    let (p, e) = (&fit.parameters, &fit.standard_errors);
    println!(
        "{axle} axle's free decay: wn = {:.4} ± {:.4} rad/s ({:.4} Hz), zeta = {:.4} ± {:.4}, rms residual {:.2} mm",
        p.natural_frequency,
        e.natural_frequency,
        p.natural_frequency_hz(),
        p.damping_ratio,
        e.damping_ratio,
        fit.rms_residual * 1e3
    );
    (p.natural_frequency, p.damping_ratio)
}

/// A student's quarter car: the sprung load on one axle and its identified suspension.
struct QuarterCar {
    mass: f64,
    stiffness: f64,
    damping: f64,
}

impl QuarterCar {
    /// From the axle's load and the identified wn and zeta: k = m wn², c = 2 zeta m wn.
    fn identified(mass: f64, wn: f64, zeta: f64) -> Self {
        Self {
            mass,
            stiffness: mass * wn * wn,
            damping: 2.0 * zeta * mass * wn,
        }
    }

    fn zeta(&self) -> f64 {
        self.damping / (2.0 * (self.stiffness * self.mass).sqrt())
    }
}

/// Where base excitation's transmissibility peaks, r² = 2 / (sqrt(1 + 8ζ²) + 1) (the
/// cancellation-free form of `(sqrt(1 + 8ζ²) − 1) / (4ζ²)`).
fn peak_frequency_ratio(zeta: f64) -> f64 {
    (2.0 / ((1.0 + 8.0 * zeta * zeta).sqrt() + 1.0)).sqrt()
}

/// The largest displacement transmissibility over all frequencies, at `peak_frequency_ratio`.
fn peak_transmissibility(zeta: f64) -> Result<f64, resonance::Error> {
    let r = peak_frequency_ratio(zeta);
    Ok(sdof_displacement_transmissibility(1.0, 2.0 * zeta, 1.0, &[r])?.amplitudes[0])
}

/// The damping ratio whose peak transmissibility is `target` (> 1): bisection, the peak
/// falling from infinity at ζ = 0 towards 1 as ζ grows.
fn design_damping_ratio(target: f64) -> Result<f64, resonance::Error> {
    let (mut low, mut high) = (1e-3, 2.0);
    for _ in 0..80 {
        let mid = 0.5 * (low + high);
        if peak_transmissibility(mid)? > target {
            low = mid;
        } else {
            high = mid;
        }
    }
    Ok(0.5 * (low + high))
}
