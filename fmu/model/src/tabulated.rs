//! The excitation tabulated once, when the parameters are set, so that an evaluation costs the
//! same at any number of harmonics and needs no sincos.
//!
//! - k(ψ), e(ψ) and de/dψ of the mesh-periodic series: quintic Hermite pieces (value and first
//!   two derivatives, from [`FourierSeries::derivatives`], matched at both ends) on
//!   [`CELLS`] cells of one mesh cycle;
//! - the terms periodic over a revolution of a gear (the runouts, the pitch deviations: z mesh
//!   cycles, not one): quintics through six samples of [`Excitation::pinion_periodic`] and
//!   [`Excitation::gear_periodic`] on [`SUB_CELLS`] cells of each tooth's mesh cycle.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::ops::Deref;
use std::sync::Arc;

use crate::excitation::{Excitation, Harmonics, TeValue};

/// Cells over one mesh cycle, count. A quintic Hermite piece of width h interpolates a
/// harmonic n to (n·h)⁶/46080 of its amplitude: 1.2e-9 for the 32nd at h = 2π/1024 rad.
pub const CELLS: usize = 1024;

/// Cells per tooth's mesh cycle of the per-revolution terms, count (a power of 2 dividing
/// [`CELLS`]). They turn at most half a turn per mesh cycle (the pitch blend's πs; a runout
/// 1/z turn), so a cell spans at most 2π/32 rad of them, which six samples interpolate to
/// ~1e-10 of their amplitude.
pub const SUB_CELLS: usize = 32;

/// Most teeth on either gear whose per-revolution terms are tabulated, teeth (beyond: the
/// analytic series is evaluated).
const MAX_TABULATED_TEETH: u32 = 1024;

/// A quintic in the cell's local coordinate t ∈ [0, 1], coefficients of t⁰…t⁵.
type Quintic = [f64; 6];

/// Two quintics, coefficient by coefficient: evaluated together, two lanes of one vector.
type QuinticPair = [[f64; 2]; 6];

fn pair(a: Quintic, b: Quintic) -> QuinticPair {
    std::array::from_fn(|i| [a[i], b[i]])
}

/// One cell of the mesh cycle.
#[derive(Clone, Copy)]
struct Cell {
    /// k (N/m) and e (m) of the mesh-periodic series.
    k_e: QuinticPair,
    /// de/dφ1 = z1·de/dψ of the mesh-periodic series, m/rad.
    de: Quintic,
}

/// A TE on one cell: e (m) and de/dφ1 (m/rad).
#[derive(Clone, Copy)]
struct TeCell {
    e_de: QuinticPair,
}

/// A TE periodic over a revolution of a gear on [`SUB_CELLS`] cells of each tooth's cycle.
struct Revolution {
    cells: Vec<TeCell>,
    /// The gear's turns per radian of pinion angle, 1/(2π) or z1/(z2·2π), 1/rad.
    turns_per_rad: f64,
    /// z·SUB_CELLS.
    cells_per_turn: f64,
}

struct Table {
    cells: Box<[Cell; CELLS]>,
    /// Mesh cells per radian of pinion angle, z1·CELLS/(2π), 1/rad.
    cells_per_rad: f64,
    /// [`Excitation::pinion_periodic`] and [`Excitation::gear_periodic`] (None: 0).
    revolutions: [Option<Revolution>; 2],
}

/// The quintic at `t`, by Estrin's scheme: half the dependency chain of Horner's.
#[inline]
fn quintic_at(p: &Quintic, t: f64) -> f64 {
    let t2 = t * t;
    (p[0] + p[1] * t) + t2 * ((p[2] + p[3] * t) + t2 * (p[4] + p[5] * t))
}

/// [`quintic_at`] of both quintics of a pair.
#[inline]
fn quintic_pair_at(p: &QuinticPair, t: f64) -> [f64; 2] {
    let t2 = t * t;
    std::array::from_fn(|j| {
        (p[0][j] + p[1][j] * t) + t2 * ((p[2][j] + p[3][j] * t) + t2 * (p[4][j] + p[5][j] * t))
    })
}

/// ⌊x⌋ for |x| < 2⁵¹ without a libm call or an integer conversion (baseline x86-64 has no
/// rounding instruction): adding and taking away 1.5·2⁵² leaves an integer within 1 of x in
/// any rounding mode, which the comparison corrects.
#[inline]
pub(crate) fn floor(x: f64) -> f64 {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let r = (x + SHIFT) - SHIFT;
    if r > x {
        r - 1.0
    } else {
        r
    }
}

/// ⌈x⌉ for |x| < 2⁵¹, as [`floor`].
#[inline]
pub(crate) fn ceil(x: f64) -> f64 {
    -floor(-x)
}

/// The quintic on [0, 1] with value, first and second derivative `f0` at 0 and `f1` at 1.
fn quintic_hermite(f0: [f64; 3], f1: [f64; 3]) -> Quintic {
    let ([v0, d0, s0], [v1, d1, s1]) = (f0, f1);
    let dv = v1 - v0;
    [
        v0,
        d0,
        0.5 * s0,
        10.0 * dv - 6.0 * d0 - 4.0 * d1 - 0.5 * (3.0 * s0 - s1),
        -15.0 * dv + 8.0 * d0 + 7.0 * d1 + 0.5 * (3.0 * s0 - 2.0 * s1),
        6.0 * dv - 3.0 * (d0 + d1) - 0.5 * (s0 - s1),
    ]
}

/// The quintic through `v` at t = 0, 1/5, …, 1 (Newton's divided differences, expanded).
fn quintic_through(v: [f64; 6]) -> Quintic {
    let node = |k: usize| k as f64 / 5.0;
    let mut d = v;
    for j in 1..6 {
        for k in (j..6).rev() {
            d[k] = (d[k] - d[k - 1]) / (node(k) - node(k - j));
        }
    }
    // p = d0 + (t − t0)·(d1 + (t − t1)·(…)), multiplied out from the innermost factor.
    let mut p = [0.0; 6];
    p[0] = d[5];
    for k in (0..5).rev() {
        // p ← p·(t − t_k) + d_k
        for i in (1..6).rev() {
            p[i] = p[i - 1] - node(k) * p[i];
        }
        p[0] = d[k] - node(k) * p[0];
    }
    p
}

/// ⌊x⌋ as an integer and as a float, |x| < 2⁶³: truncation, corrected below 0, so that a
/// table index waits for two conversions only.
#[inline]
fn floor_parts(x: f64) -> (i64, f64) {
    let k = x as i64;
    let kf = k as f64;
    if kf > x {
        (k - 1, kf - 1.0)
    } else {
        (k, kf)
    }
}

impl Revolution {
    /// The TE at pinion angle `phi1` (rad): the gear's turns, the fraction of the current one,
    /// its cell and the coordinate in that cell.
    #[inline]
    fn at(&self, phi1: f64) -> TeValue {
        let turns = phi1 * self.turns_per_rad;
        let v = (turns - floor_parts(turns).1) * self.cells_per_turn;
        // v < z·SUB_CELLS but for rounding at the turn's end.
        let i = (v as u32 as usize).min(self.cells.len() - 1);
        let u = v - i as f64;
        let [e, de] = quintic_pair_at(&self.cells[i].e_de, u);
        TeValue { e, de }
    }
}

impl Table {
    fn new(ex: &Excitation) -> Option<Self> {
        if ex.z1 > MAX_TABULATED_TEETH || ex.z2 > MAX_TABULATED_TEETH {
            return None;
        }
        let order = ex.stiffness.harmonics().max(ex.te.harmonics());
        // Derivatives with respect to the local coordinate t = ψ/h − i, h the cell width (rad).
        let h = 2.0 * PI / CELLS as f64;
        let node = |i: usize| {
            let h_psi = Harmonics::new(i as f64 * h, order);
            let [k, dk, d2k] = ex.stiffness.derivatives::<3>(&h_psi);
            let [e, de, d2e, d3e] = ex.te.derivatives::<4>(&h_psi);
            let scaled = |f: [f64; 3]| [f[0], f[1] * h, f[2] * h * h];
            // de/dφ1 = z1·de/dψ.
            let z1 = f64::from(ex.z1);
            (
                scaled([k, dk, d2k]),
                scaled([e, de, d2e]),
                scaled([de, d2e, d3e].map(|d| z1 * d)),
            )
        };
        let mut cells = Vec::with_capacity(CELLS);
        let mut left = node(0);
        for i in 0..CELLS {
            // The last node is the first of the next cycle: the series are periodic.
            let right = node(i + 1);
            cells.push(Cell {
                k_e: pair(
                    quintic_hermite(left.0, right.0),
                    quintic_hermite(left.1, right.1),
                ),
                de: quintic_hermite(left.2, right.2),
            });
            left = right;
        }
        // Tooth j's cycle of either gear is the pinion's mesh cycle j (pinion angle
        // 2π·(j + s)/z1): the gear's runout turns z1/z2 as fast.
        let z1 = f64::from(ex.z1);
        let per_tooth = |teeth: u32, f: &dyn Fn(f64) -> TeValue| {
            (0..teeth as usize * SUB_CELLS)
                .map(|c| {
                    let at = |k: usize| {
                        let s = (c as f64 + k as f64 / 5.0) / SUB_CELLS as f64;
                        f(2.0 * PI * s / z1)
                    };
                    let samples: [TeValue; 6] = std::array::from_fn(at);
                    TeCell {
                        e_de: pair(
                            quintic_through(samples.map(|v| v.e)),
                            quintic_through(samples.map(|v| v.de)),
                        ),
                    }
                })
                .collect()
        };
        let revolution = |on: bool, teeth: u32, f: &dyn Fn(f64) -> TeValue| {
            on.then(|| Revolution {
                cells: per_tooth(teeth, f),
                turns_per_rad: z1 / (f64::from(teeth) * 2.0 * PI),
                cells_per_turn: f64::from(teeth) * SUB_CELLS as f64,
            })
        };
        let pinion_on = ex.runout[0].amplitude != 0.0 || !ex.pitch.is_empty();
        Some(Self {
            cells: cells.into_boxed_slice().try_into().ok()?,
            cells_per_rad: z1 * CELLS as f64 / (2.0 * PI),
            revolutions: [
                revolution(pinion_on, ex.z1, &|phi1| ex.pinion_periodic(phi1)),
                revolution(
                    ex.runout[1].amplitude != 0.0 || !ex.gear_pitch.is_empty(),
                    ex.z2,
                    &|phi1| ex.gear_periodic(phi1),
                ),
            ],
        })
    }
}

/// The excitation with its table: [`Self::at`] evaluates the table, the analytic
/// [`Excitation`] (reached through `Deref`) stays the definition. Serialized as the analytic
/// excitation alone; the table is rebuilt on deserialization.
#[derive(Clone, Serialize, Deserialize)]
#[serde(from = "Excitation", into = "Excitation")]
pub struct TabulatedExcitation {
    analytic: Excitation,
    /// None: evaluate the analytic series (the reference, or teeth beyond the table's reach).
    table: Option<Arc<Table>>,
    /// [`Excitation::highest_resolved_harmonic`], found once.
    resolved_harmonic: usize,
}

impl std::fmt::Debug for TabulatedExcitation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TabulatedExcitation")
            .field("analytic", &self.analytic)
            .field("tabulated", &self.table.is_some())
            .finish()
    }
}

impl Default for TabulatedExcitation {
    fn default() -> Self {
        Excitation::default().into()
    }
}

impl From<Excitation> for TabulatedExcitation {
    fn from(analytic: Excitation) -> Self {
        let table = Table::new(&analytic).map(Arc::new);
        let resolved_harmonic = analytic.highest_resolved_harmonic();
        Self {
            analytic,
            table,
            resolved_harmonic,
        }
    }
}

impl From<TabulatedExcitation> for Excitation {
    fn from(t: TabulatedExcitation) -> Self {
        t.analytic
    }
}

impl Deref for TabulatedExcitation {
    type Target = Excitation;
    fn deref(&self) -> &Excitation {
        &self.analytic
    }
}

impl TabulatedExcitation {
    /// The excitation evaluated from its series at every call, without a table (the reference
    /// that the table is checked against).
    pub fn analytic_only(analytic: Excitation) -> Self {
        Self {
            resolved_harmonic: analytic.highest_resolved_harmonic(),
            table: None,
            analytic,
        }
    }

    /// [`Excitation::highest_resolved_harmonic`].
    #[inline]
    pub fn highest_resolved_harmonic(&self) -> usize {
        self.resolved_harmonic
    }

    /// The analytic excitation.
    pub fn analytic(&self) -> &Excitation {
        &self.analytic
    }

    /// Whether evaluations use the table.
    pub fn is_tabulated(&self) -> bool {
        self.table.is_some()
    }

    /// Stiffness k (N/m) and TE at pinion angle `phi1` (rad): [`Excitation::at`] to within
    /// the table's interpolation error. Always inlined: the integrator's stages then share the
    /// table's addresses and overlap their evaluations.
    #[inline(always)]
    pub fn at(&self, phi1: f64) -> (f64, TeValue) {
        let Some(table) = &self.table else {
            return self.analytic.at(phi1);
        };
        let (i, start) = floor_parts(phi1 * table.cells_per_rad);
        let t = phi1 * table.cells_per_rad - start;
        // i mod CELLS, CELLS a power of 2, also for negative i.
        let cell = &table.cells[i as usize & (CELLS - 1)];
        let [k, e] = quintic_pair_at(&cell.k_e, t);
        let mut te = TeValue {
            e,
            de: quintic_at(&cell.de, t),
        };
        for revolution in table.revolutions.iter().flatten() {
            let part = revolution.at(phi1);
            te.e += part.e;
            te.de += part.de;
        }
        (k, te)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::FourierSeries;

    /// 32 + 32 harmonics of equal weight (the hardest to interpolate), both runouts, pitch.
    fn sample(z1: u32, z2: u32) -> Excitation {
        let n = 32;
        Excitation {
            z1,
            z2,
            stiffness: FourierSeries {
                mean: 5e7,
                cos: (1..=n).map(|i| 3e5 * (i as f64 * 0.7).cos()).collect(),
                sin: (1..=n).map(|i| 3e5 * (i as f64 * 1.3).sin()).collect(),
            },
            te: FourierSeries {
                mean: 0.0,
                cos: (1..=n).map(|i| 1e-7 * (i as f64 * 0.4).cos()).collect(),
                sin: (1..=n).map(|i| 1e-7 * (i as f64 * 2.1).sin()).collect(),
            },
            pitch: (0..z1).map(|i| 1e-6 * ((i * 7) % 5) as f64).collect(),
            gear_pitch: (0..z2).map(|i| 6e-7 * ((i * 5) % 3) as f64).collect(),
            ..crate::excitation::tests::sample()
        }
    }

    #[test]
    fn hermite_pieces_match_their_end_conditions() {
        let q = quintic_hermite([1.0, -2.0, 3.0], [0.5, 4.0, -1.0]);
        let d =
            |t: f64| q[1] + t * (2.0 * q[2] + t * (3.0 * q[3] + t * (4.0 * q[4] + t * 5.0 * q[5])));
        let d2 = |t: f64| 2.0 * q[2] + t * (6.0 * q[3] + t * (12.0 * q[4] + t * 20.0 * q[5]));
        for (t, want) in [(0.0, [1.0, -2.0, 3.0]), (1.0, [0.5, 4.0, -1.0])] {
            let got = [quintic_at(&q, t), d(t), d2(t)];
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() < 1e-13, "{got:?} vs {want:?} at {t}");
            }
        }
    }

    #[test]
    fn floors_and_ceil_match_the_standard_ones() {
        let xs = [
            -2.5,
            -2.0,
            -1e-300,
            -0.0,
            0.0,
            1e-300,
            0.5,
            1.0,
            3.999,
            1e15 + 0.5,
        ];
        for x in xs.into_iter().chain([-7e14 - 0.25]) {
            assert_eq!(floor(x), x.floor(), "{x}");
            assert_eq!(ceil(x), x.ceil(), "{x}");
            let (k, kf) = floor_parts(x);
            assert_eq!((k as f64, kf), (x.floor(), x.floor()), "{x}");
        }
    }

    /// The table against the series over several revolutions of both gears, also at large
    /// angles and negative ones: k within 1e-9 of the stiffness variation, e within 1e-9 of the
    /// TE's scale, de/dφ1 within 1e-9 of its scale.
    #[test]
    fn table_matches_the_analytic_series() {
        for (z1, z2) in [(20, 26), (1, 3), (13, 16)] {
            let ex = sample(z1, z2);
            let tab = TabulatedExcitation::from(ex.clone());
            assert!(tab.is_tabulated());
            let (mut dk, mut de, mut dde) = (0.0f64, 0.0f64, 0.0f64);
            for i in 0..20_000 {
                let phi = -40.0 + i as f64 * 0.004_123_7;
                for phi in [phi, phi + 1.0e4] {
                    let (k0, t0) = ex.at(phi);
                    let (k1, t1) = tab.at(phi);
                    dk = dk.max((k1 - k0).abs());
                    de = de.max((t1.e - t0.e).abs());
                    dde = dde.max((t1.de - t0.de).abs());
                }
            }
            let z = f64::from(z1);
            // Scales: the series' amplitude sums, and for de/dφ1 z1·Σ n·|coefficient|.
            let (k_scale, e_scale) = (32.0 * 3e5, 32.0 * 1e-7 + 8e-6 + 4e-6);
            let de_scale = z * (528.0 * 1e-7 + 4e-6) + 8e-6;
            println!("z {z1}/{z2}: |dk| {dk:.3e} N/m, |de| {de:.3e} m, |dde| {dde:.3e} m/rad");
            assert!(dk < 1e-9 * k_scale, "k: {dk}");
            assert!(de < 1e-9 * e_scale, "e: {de}");
            assert!(dde < 1e-9 * de_scale, "de: {dde}");
        }
    }

    #[test]
    fn serialized_as_the_analytic_excitation_and_rebuilt() {
        let tab = TabulatedExcitation::from(sample(20, 26));
        let json = serde_json::to_string(&tab).unwrap();
        assert_eq!(json, serde_json::to_string(tab.analytic()).unwrap());
        let back: TabulatedExcitation = serde_json::from_str(&json).unwrap();
        assert!(back.is_tabulated());
        assert_eq!(back.at(0.37).0, tab.at(0.37).0);
    }
}
