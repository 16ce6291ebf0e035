//! The named state of the two-DOF mesh, and the arithmetic RK4 needs on it.

use serde::{Deserialize, Serialize};

/// The state `[φ1, ω1, q, q̇]`, with `q = rb1·φ1 − rb2·φ2` the relative displacement along the
/// line of action. Storing `q` rather than `φ2` keeps the millimetre-scale mesh deflection exact
/// when the angles grow large over a long run.
///
/// A time derivative is a `State` too, each field then holding that field's rate (per second).
/// Adding a degree of freedom means adding its fields here and to [`State::DIM`],
/// `to_array` and `from_array`; the arithmetic follows.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct State {
    /// Pinion angle φ1, rad.
    pub phi1_rad: f64,
    /// Pinion speed ω1, rad/s.
    pub w1_rad_s: f64,
    /// Relative displacement q along the line of action, m.
    pub q_m: f64,
    /// Its rate q̇, m/s.
    pub q_rate_m_s: f64,
}

impl State {
    /// Number of scalar components.
    pub const DIM: usize = 4;

    /// The components in declaration order.
    #[inline]
    pub fn to_array(&self) -> [f64; Self::DIM] {
        [self.phi1_rad, self.w1_rad_s, self.q_m, self.q_rate_m_s]
    }

    /// The state of components `a`, in declaration order.
    #[inline]
    pub fn from_array(a: [f64; Self::DIM]) -> Self {
        let [phi1_rad, w1_rad_s, q_m, q_rate_m_s] = a;
        Self {
            phi1_rad,
            w1_rad_s,
            q_m,
            q_rate_m_s,
        }
    }

    /// `self + s·k`, component by component.
    #[inline]
    pub fn axpy(&self, s: f64, k: &State) -> State {
        let (y, k) = (self.to_array(), k.to_array());
        Self::from_array(std::array::from_fn(|i| y[i] + s * k[i]))
    }

    /// The classical RK4 update `self + h/6·(k1 + 2·k2 + 2·k3 + k4)`.
    #[inline]
    pub fn rk4_update(&self, h: f64, k: [&State; 4]) -> State {
        let mut out = self.to_array();
        let [k1, k2, k3, k4] = k.map(State::to_array);
        for i in 0..Self::DIM {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        Self::from_array(out)
    }

    /// True when every component is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

impl std::fmt::Display for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "phi1 = {}, w1 = {}, q = {}, dq/dt = {}",
            self.phi1_rad, self.w1_rad_s, self.q_m, self.q_rate_m_s
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_round_trip_and_axpy_is_componentwise() {
        let y = State::from_array([1.0, 2.0, 3.0, 4.0]);
        assert_eq!(y.to_array(), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(y.axpy(0.5, &y).to_array(), [1.5, 3.0, 4.5, 6.0]);
        let z = y.rk4_update(6.0, [&y, &y, &y, &y]);
        assert_eq!(z.to_array(), [7.0, 14.0, 21.0, 28.0]);
        assert!(y.is_finite() && !State::from_array([0.0, f64::NAN, 0.0, 0.0]).is_finite());
    }
}
