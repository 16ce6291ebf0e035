//! The excitation tabulated once, when the parameters are set, so that an evaluation costs the
//! same at any number of harmonics and needs no sincos.
//!
//! - k(ψ), e(ψ) and de/dψ of the mesh-periodic series: quintic Hermite pieces (value and first
//!   two derivatives, from [`FourierSeries::derivatives`], matched at both ends) on
//!   [`CELLS`] cells of one mesh cycle;
//! - the per-revolution terms (the runouts, the pitch deviations: periodic over a revolution of
//!   a gear, z mesh cycles, not over one) keep their own formulas ([`Runout::te`],
//!   [`pitch_blend`]); only the rotations they need are composed from tables: a per-tooth
//!   rotation, a per-cell rotation and the short remainder within the cell by its Taylor series.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::ops::Deref;
use std::sync::Arc;

use crate::excitation::{pitch_blend, Excitation, Harmonics, TeValue};

/// Cells over one mesh cycle, count. A quintic Hermite piece of width h interpolates a
/// harmonic n to (n·h)⁶/46080 of its amplitude: 1.2e-9 for the 32nd at h = 2π/1024 rad.
pub const CELLS: usize = 1024;

/// Most teeth on either gear for which the per-tooth rotations are tabulated, teeth (beyond:
/// the analytic series is evaluated).
const MAX_TABULATED_TEETH: u32 = 4096;

/// A quintic in the cell's local coordinate t ∈ [0, 1], coefficients of t⁰…t⁵.
type Quintic = [f64; 6];

/// One cell of the mesh cycle.
#[derive(Clone, Copy)]
struct Cell {
    /// k, N/m.
    k: Quintic,
    /// e of the mesh-periodic series, m.
    e: Quintic,
    /// de/dψ of the mesh-periodic series, m/rad.
    de: Quintic,
    /// (cos, sin) of 2π·r·s at the cell's start s (mesh cycles), for the rotation rates r
    /// (turns per mesh cycle) of the pinion runout 1/z1, the gear runout 1/z2 and the pitch
    /// blend's πs, 1/2.
    turn: [(f64, f64); 3],
}

/// A pinion tooth.
#[derive(Clone, Copy)]
struct PinionTooth {
    /// (cos, sin) of the pinion runout's angle φ1 + phase at the tooth's mesh cycle's start.
    turn: (f64, f64),
    /// Pitch deviation of this tooth and of the next, m.
    pitch: (f64, f64),
}

struct Table {
    cells: Box<[Cell; CELLS]>,
    pinion: Vec<PinionTooth>,
    /// (cos, sin) of the gear runout's angle at the start of each of the gear's mesh cycles.
    gear: Vec<(f64, f64)>,
    /// Each rotation's angle per cell, 2π·rate/[`CELLS`] rad, for the rates of
    /// [`Cell::turn`].
    turn_per_cell: [f64; 3],
    /// [`Excitation::runout_rates`].
    runout_rates: [f64; 2],
    /// 1/(z·CELLS) for the pinion and the gear.
    per_cell_z: [f64; 2],
}

/// `(cos, sin)` of the sum of two angles given as `(cos, sin)`.
#[inline]
fn rotate((c1, s1): (f64, f64), (c2, s2): (f64, f64)) -> (f64, f64) {
    (c1 * c2 - s1 * s2, s1 * c2 + c1 * s2)
}

/// `(cos ε, sin ε)` for |ε| ≤ 2π/[`CELLS`] rad by Taylor series (remainders ε⁶/720 < 1e-16
/// and ε⁵/120 < 1e-13).
#[inline]
fn small_turn(eps: f64) -> (f64, f64) {
    let e2 = eps * eps;
    (
        1.0 - e2 * (0.5 - e2 * (1.0 / 24.0)),
        eps * (1.0 - e2 * (1.0 / 6.0)),
    )
}

/// The quintic at `t`, by Estrin's scheme: half the dependency chain of Horner's.
#[inline]
fn quintic_at(p: &Quintic, t: f64) -> f64 {
    let t2 = t * t;
    (p[0] + p[1] * t) + t2 * ((p[2] + p[3] * t) + t2 * (p[4] + p[5] * t))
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

/// `m mod z`, the tooth of mesh cycle m = ⌊x/[`CELLS`]⌋, with `per_cell_z` = 1/(z·CELLS): the
/// quotient ⌊x/(z·CELLS)⌋ is floored from x itself, alongside m, rather than from m; its
/// rounding at a tooth's edge is corrected like that of any quotient.
#[inline]
fn tooth(x: f64, m: f64, z: f64, per_cell_z: f64) -> usize {
    let mut r = m - z * floor(x * per_cell_z);
    if r < 0.0 {
        r += z;
    } else if r >= z {
        r -= z;
    }
    r as u32 as usize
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
            (
                scaled([k, dk, d2k]),
                scaled([e, de, d2e]),
                scaled([de, d2e, d3e]),
            )
        };
        let rates = [1.0 / f64::from(ex.z1), 1.0 / f64::from(ex.z2), 0.5];
        let turn = |angle: f64| {
            let (s, c) = angle.sin_cos();
            (c, s)
        };
        let mut cells = Vec::with_capacity(CELLS);
        let mut left = node(0);
        for i in 0..CELLS {
            // The last node is the first of the next cycle: the series are periodic.
            let right = node(i + 1);
            let s = i as f64 / CELLS as f64;
            cells.push(Cell {
                k: quintic_hermite(left.0, right.0),
                e: quintic_hermite(left.1, right.1),
                de: quintic_hermite(left.2, right.2),
                turn: rates.map(|r| turn(2.0 * PI * r * s)),
            });
            left = right;
        }
        let [r1, r2] = ex.runout;
        let z1 = ex.z1 as usize;
        let pitch = |j: usize| ex.pitch.get(j % z1).copied().unwrap_or(0.0);
        let pinion = (0..z1)
            .map(|j| PinionTooth {
                turn: turn(2.0 * PI * j as f64 / f64::from(ex.z1) + r1.phase),
                pitch: (pitch(j), pitch(j + 1)),
            })
            .collect();
        let gear = (0..ex.z2)
            .map(|j| turn(2.0 * PI * f64::from(j) / f64::from(ex.z2) + r2.phase))
            .collect();
        Some(Self {
            cells: cells.into_boxed_slice().try_into().ok()?,
            pinion,
            gear,
            turn_per_cell: rates.map(|r| 2.0 * PI * r / CELLS as f64),
            runout_rates: ex.runout_rates(),
            per_cell_z: [ex.z1, ex.z2].map(|z| 1.0 / (f64::from(z) * CELLS as f64)),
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
            table: None,
            ..analytic.into()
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
    /// the table's interpolation error.
    #[inline]
    pub fn at(&self, phi1: f64) -> (f64, TeValue) {
        let Some(table) = &self.table else {
            return self.analytic.at(phi1);
        };
        let ex = &self.analytic;
        let z1 = f64::from(ex.z1);
        // Cells from φ1 = 0, the cell's start, and the mesh cycle, floored from x alongside
        // (cells are a power of 2: the scalings are exact and ⌊x/CELLS⌋ = ⌊⌊x⌋/CELLS⌋).
        let x = z1 * phi1 * (CELLS as f64 / (2.0 * PI));
        let start = floor(x);
        let t = x - start;
        let m = floor(x * (1.0 / CELLS as f64));
        let cell = &table.cells[(start - m * CELLS as f64) as u32 as usize & (CELLS - 1)];
        let k = quintic_at(&cell.k, t);
        let mut te = TeValue {
            e: quintic_at(&cell.e, t),
            de: z1 * quintic_at(&cell.de, t),
        };
        // The rotation at rate j since the start of mesh cycle m.
        let within = |j: usize| rotate(cell.turn[j], small_turn(table.turn_per_cell[j] * t));
        let pinion = &table.pinion[tooth(x, m, z1, table.per_cell_z[0])];
        let [r1, r2] = &ex.runout;
        if r1.amplitude != 0.0 {
            let turn = rotate(pinion.turn, within(0));
            let (e, de) = r1.te(table.runout_rates[0], turn);
            te.e += e;
            te.de += de;
        }
        if r2.amplitude != 0.0 {
            let gear = table.gear[tooth(x, m, f64::from(ex.z2), table.per_cell_z[1])];
            let (e, de) = r2.te(table.runout_rates[1], rotate(gear, within(1)));
            te.e += e;
            te.de += de;
        }
        if !ex.pitch.is_empty() {
            let (this, next) = pinion.pitch;
            let (e, de) = pitch_blend(this, next, z1, within(2));
            te.e += e;
            te.de += de;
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
    fn floor_matches_the_standard_one() {
        for x in [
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
        ] {
            assert_eq!(floor(x), x.floor(), "{x}");
            assert_eq!(ceil(x), x.ceil(), "{x}");
        }
    }

    #[test]
    fn tooth_index_is_the_euclidean_remainder() {
        let cells = CELLS as f64;
        for m in -100i64..100 {
            for z in [1, 2, 7, 20, 26] {
                let per = 1.0 / (z as f64 * cells);
                // At a cycle's first and last cell and within.
                for x in [0.0, 0.5, cells - 1e-9].map(|d| m as f64 * cells + d) {
                    let got = tooth(x, m as f64, z as f64, per);
                    assert_eq!(got as i64, m.rem_euclid(z), "{m} mod {z} at {x}");
                }
            }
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
