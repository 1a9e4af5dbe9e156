use nalgebra::{dmatrix, DMatrix};

use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{LinearSystem, MultiDoFLinearSystem};
use crate::system::System;

/// The 25 geometry and mass parameters of the Whipple bicycle model in the notation of
/// Meijaard, Papadopoulos, Ruina and Schwab (2007), "Linearized dynamics equations for
/// the balance and steer of a bicycle: a benchmark and review", Proc. R. Soc. A 463.
/// [`Default`] gives the paper's benchmark bicycle (SI units: m, kg, kg m², rad).
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(missing_docs)]
pub struct BenchmarkParameters {
    pub w: f64,
    pub c: f64,
    pub lam: f64,
    pub r_r: f64,
    pub m_r: f64,
    pub i_rxx: f64,
    pub i_ryy: f64,
    pub x_b: f64,
    pub z_b: f64,
    pub m_b: f64,
    pub i_bxx: f64,
    pub i_byy: f64,
    pub i_bzz: f64,
    pub i_bxz: f64,
    pub x_h: f64,
    pub z_h: f64,
    pub m_h: f64,
    pub i_hxx: f64,
    pub i_hyy: f64,
    pub i_hzz: f64,
    pub i_hxz: f64,
    pub r_f: f64,
    pub m_f: f64,
    pub i_fxx: f64,
    pub i_fyy: f64,
}

/// The constant names of [`bicycle`], in the order of [`BenchmarkParameters`].
const NAMES: [&str; 25] = [
    "w", "c", "lam", "rR", "mR", "IRxx", "IRyy", "xB", "zB", "mB", "IBxx", "IByy", "IBzz", "IBxz",
    "xH", "zH", "mH", "IHxx", "IHyy", "IHzz", "IHxz", "rF", "mF", "IFxx", "IFyy",
];

const UNITS: [&str; 25] = [
    "m", "m", "rad", "m", "kg", "kg m^2", "kg m^2", "m", "m", "kg", "kg m^2", "kg m^2", "kg m^2",
    "kg m^2", "m", "m", "kg", "kg m^2", "kg m^2", "kg m^2", "kg m^2", "m", "kg", "kg m^2",
    "kg m^2",
];

impl Default for BenchmarkParameters {
    fn default() -> Self {
        Self::from_array(&[
            1.02,
            0.08,
            std::f64::consts::PI / 10.0,
            0.3,
            2.0,
            0.0603,
            0.12,
            0.3,
            -0.9,
            85.0,
            9.2,
            11.0,
            2.8,
            2.4,
            0.9,
            -0.7,
            4.0,
            0.05892,
            0.06,
            0.00708,
            -0.00756,
            0.35,
            3.0,
            0.1405,
            0.28,
        ])
    }
}

impl BenchmarkParameters {
    fn from_array(p: &[f64; 25]) -> Self {
        Self {
            w: p[0],
            c: p[1],
            lam: p[2],
            r_r: p[3],
            m_r: p[4],
            i_rxx: p[5],
            i_ryy: p[6],
            x_b: p[7],
            z_b: p[8],
            m_b: p[9],
            i_bxx: p[10],
            i_byy: p[11],
            i_bzz: p[12],
            i_bxz: p[13],
            x_h: p[14],
            z_h: p[15],
            m_h: p[16],
            i_hxx: p[17],
            i_hyy: p[18],
            i_hzz: p[19],
            i_hxz: p[20],
            r_f: p[21],
            m_f: p[22],
            i_fxx: p[23],
            i_fyy: p[24],
        }
    }

    fn to_array(self) -> [f64; 25] {
        [
            self.w, self.c, self.lam, self.r_r, self.m_r, self.i_rxx, self.i_ryy, self.x_b,
            self.z_b, self.m_b, self.i_bxx, self.i_byy, self.i_bzz, self.i_bxz, self.x_h, self.z_h,
            self.m_h, self.i_hxx, self.i_hyy, self.i_hzz, self.i_hxz, self.r_f, self.m_f,
            self.i_fxx, self.i_fyy,
        ]
    }
}

/// The benchmark coefficient matrices of `M q'' + v C1 q' + (g K0 + v² K2) q = f`,
/// q = (roll phi, steer delta).
#[derive(Clone, Debug, PartialEq)]
pub struct BenchmarkMatrices {
    /// Mass matrix M.
    pub m: DMatrix<f64>,
    /// Velocity-proportional damping-like matrix C1.
    pub c1: DMatrix<f64>,
    /// Gravity-proportional stiffness K0.
    pub k0: DMatrix<f64>,
    /// Velocity-squared-proportional stiffness K2.
    pub k2: DMatrix<f64>,
}

/// The benchmark matrices from the 25 parameters (the paper's appendix A formulas; the
/// wheels' zz inertias equal their xx ones). Unlike the original's function it does
/// not write `IRzz` and `IFzz` into its input.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::systems::{benchmark_par_to_canonical, BenchmarkParameters};
/// let m = benchmark_par_to_canonical(&BenchmarkParameters::default());
/// assert!((m.k0[(0, 0)] - -80.95).abs() < 1e-12);
/// ```
pub fn benchmark_par_to_canonical(p: &BenchmarkParameters) -> BenchmarkMatrices {
    let (i_rzz, i_fzz) = (p.i_rxx, p.i_fxx);
    let (sl, cl) = p.lam.sin_cos();
    let m_t = p.m_r + p.m_b + p.m_h + p.m_f;
    let x_t = (p.x_b * p.m_b + p.x_h * p.m_h + p.w * p.m_f) / m_t;
    let z_t = (-p.r_r * p.m_r + p.z_b * p.m_b + p.z_h * p.m_h - p.r_f * p.m_f) / m_t;
    let i_txx = p.i_rxx
        + p.i_bxx
        + p.i_hxx
        + p.i_fxx
        + p.m_r * p.r_r.powi(2)
        + p.m_b * p.z_b.powi(2)
        + p.m_h * p.z_h.powi(2)
        + p.m_f * p.r_f.powi(2);
    let i_txz =
        p.i_bxz + p.i_hxz - p.m_b * p.x_b * p.z_b - p.m_h * p.x_h * p.z_h + p.m_f * p.w * p.r_f;
    let i_tzz = i_rzz
        + p.i_bzz
        + p.i_hzz
        + i_fzz
        + p.m_b * p.x_b.powi(2)
        + p.m_h * p.x_h.powi(2)
        + p.m_f * p.w.powi(2);
    let m_a = p.m_h + p.m_f;
    let x_a = (p.x_h * p.m_h + p.w * p.m_f) / m_a;
    let z_a = (p.z_h * p.m_h - p.r_f * p.m_f) / m_a;
    let i_axx = p.i_hxx + p.i_fxx + p.m_h * (p.z_h - z_a).powi(2) + p.m_f * (p.r_f + z_a).powi(2);
    let i_axz =
        p.i_hxz - p.m_h * (p.x_h - x_a) * (p.z_h - z_a) + p.m_f * (p.w - x_a) * (p.r_f + z_a);
    let i_azz = p.i_hzz + i_fzz + p.m_h * (p.x_h - x_a).powi(2) + p.m_f * (p.w - x_a).powi(2);
    let u_a = (x_a - p.w - p.c) * cl - z_a * sl;
    let i_all = m_a * u_a.powi(2) + i_axx * sl.powi(2) + 2.0 * i_axz * sl * cl + i_azz * cl.powi(2);
    let i_alx = -m_a * u_a * z_a + i_axx * sl + i_axz * cl;
    let i_alz = m_a * u_a * x_a + i_axz * sl + i_azz * cl;
    let mu = p.c / p.w * cl;
    let s_r = p.i_ryy / p.r_r;
    let s_f = p.i_fyy / p.r_f;
    let s_t = s_r + s_f;
    let s_a = m_a * u_a + mu * m_t * x_t;
    let m12 = i_alx + mu * i_txz;
    BenchmarkMatrices {
        m: dmatrix![i_txx, m12; m12, i_all + 2.0 * mu * i_alz + mu.powi(2) * i_tzz],
        k0: dmatrix![m_t * z_t, -s_a; -s_a, -s_a * sl],
        k2: dmatrix![0.0, (s_t - m_t * z_t) / p.w * cl; 0.0, (s_a + s_f * sl) / p.w * cl],
        c1: dmatrix![
            0.0, mu * s_t + s_f * cl + i_txz / p.w * cl - mu * m_t * z_t;
            -(mu * s_t + s_f * cl), i_alz / p.w * cl + mu * (s_a + i_tzz / p.w * cl)
        ],
    }
}

/// The Whipple bicycle of the Meijaard et al. (2007) benchmark, linearized about upright
/// straight running at speed `v` (the original's `BicycleSystem`): constants, in the
/// original's order, `v` 4.6 m/s, `w`, `c`, `lam`, `g` 9.81 m/s² and the other 22
/// benchmark parameters (`rR`, `mR`, `IRxx`, ..., `IFyy`; no `IRzz` or `IFzz`, which
/// equal the xx ones), coordinates roll `phi` and steer `delta` (0 rad), speeds
/// `phidot` 0.5 rad/s and `deltadot` 0; `M = M`, `C = v C1`, `K = g K0 + v² K2`, which
/// are not symmetric, so use `damped_modes()`. Stable between the weave speed 4.292382
/// m/s and the capsize speed 6.024262 m/s.
///
/// ```text
///    rear view          top view
///       O  rider          ___/  front wheel steered by delta
///       |  rolled by phi  |
///      /|\              |  frame, wheelbase w
///     //                 |
///    ===== ground        |  rear wheel
/// ```
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut bicycle = resonance::systems::bicycle();
/// bicycle.set_constant("v", 2.0)?;
/// assert_eq!(bicycle.damped_modes()?.stability().to_string(), "unstable"); // too slow
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn bicycle() -> MultiDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<MultiDoFLinearSystem> {
    let mut sys = MultiDoFLinearSystem::named("BicycleSystem");
    // The original's order: v, then w, c and lam, then g, then the other 22.
    sys.add_constant("v", 4.6)?;
    sys.set_unit("v", "m/s")?;
    let defaults = BenchmarkParameters::default().to_array();
    for (k, ((name, value), unit)) in NAMES.iter().zip(defaults).zip(UNITS).enumerate() {
        if k == 3 {
            sys.add_constant("g", 9.81)?;
            sys.set_unit("g", "m/s^2")?;
        }
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    sys.add_coordinate_with_speed("phi", 0.0, "phidot", 0.5)?;
    sys.set_unit("phi", "rad")?;
    sys.add_coordinate_with_speed("delta", 0.0, "deltadot", 0.0)?;
    sys.set_unit("delta", "rad")?;
    let mut arguments = ["v"; 27];
    arguments[1] = "g";
    arguments[2..].copy_from_slice(&NAMES);
    sys.set_canonical_matrices(by_name(arguments, |a: [f64; 27]| {
        let (v, g) = (a[0], a[1]);
        let mut p = [0.0; 25];
        p.copy_from_slice(&a[2..]);
        let b = benchmark_par_to_canonical(&BenchmarkParameters::from_array(&p));
        (b.m, b.c1 * v, b.k0 * g + b.k2 * (v * v))
    }))?;
    crate::plot::builtin::draw_bicycle(&mut sys)?;
    Ok(sys)
}
