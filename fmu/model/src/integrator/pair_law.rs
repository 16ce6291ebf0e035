//! The tooth-pair-resolved law ([`crate::pairs`]) as a [`MeshLaw`], the region being a
//! [`PairRegion`] (the pairs on the path, which of them carry drive-flank load, the back
//! flanks). Its crossings:
//!
//! - a pair starts or stops carrying load: x_j − b = 0 (a kink of the force);
//! - a pair's back flank touches or parts: −x − b − separation_back = 0;
//! - a pair enters or leaves the (extended) path: u = j − entry or u = j + εα + exit (a
//!   jump of its stiffness; these depend on the pinion angle alone, located the same way).

use super::{Location, MeshLaw, Transition};
use crate::excitation::TeValue;
use crate::pairs::{PairMesh, PairRegion, PairState, Piece};
use crate::state::Translations;
use crate::{Contact, Mesh, State};

/// The pair law: the equations of motion of `mesh` with the force of `pm`.
pub(crate) struct PairLaw<'a> {
    pub mesh: Mesh<'a>,
    pub pm: &'a PairMesh,
}

/// A change of region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Event {
    /// The pair in this slot starts or stops carrying drive-flank load.
    Pair(usize),
    /// The pair in this slot starts or stops carrying back-flank load.
    Back(usize),
    /// The path changes ahead (u increasing) at this roll position, mesh cycles.
    Ahead(f64),
    /// The path changes behind (u decreasing) at this roll position, mesh cycles.
    Behind(f64),
}

impl MeshLaw for PairLaw<'_> {
    type Region = PairRegion;
    type Piece = Piece;
    type Excitation = TeValue;
    type At = PairState;
    type Event = Event;

    #[inline]
    fn mesh(&self) -> &Mesh<'_> {
        &self.mesh
    }

    #[inline]
    fn piece(&self, r: &PairRegion) -> Piece {
        self.pm.piece(r, self.mesh.p)
    }

    #[inline]
    fn excitation(&self, phi1_rad: f64) -> TeValue {
        self.mesh.p.excitation.at(phi1_rad).1
    }

    #[inline]
    fn at<L: Translations>(&self, piece: &Piece, y: &State<L>, te: TeValue) -> PairState {
        self.pm.state(piece, self.mesh.p, y, te)
    }

    #[inline]
    fn force_dte(m: &PairState) -> (f64, f64) {
        (m.force, m.x)
    }

    #[inline]
    fn contact(r: &PairRegion) -> Contact {
        r.contact()
    }

    #[inline]
    fn crossed(&self, r: &PairRegion, end: &PairState) -> impl Iterator<Item = Event> {
        let on_path = usize::from(r.on_path);
        let oldest = r.newest - on_path as i64 + 1;
        let (ahead, behind) = self.pm.path_events(r.newest, oldest);
        let (loaded, back) = (r.loaded, r.back);
        (0..on_path)
            .map(Event::Pair)
            .chain((0..on_path).map(Event::Back))
            .chain([Event::Ahead(ahead), Event::Behind(behind)])
            .filter(move |e| {
                let g = Self::crossing(e, end);
                match *e {
                    Event::Pair(s) if loaded & (1 << s) != 0 => g <= 0.0,
                    Event::Pair(_) => g > 0.0,
                    Event::Back(s) if back & (1 << s) != 0 => g <= 0.0,
                    Event::Back(_) => g > 0.0,
                    Event::Ahead(_) => g >= 0.0,
                    Event::Behind(_) => g <= 0.0,
                }
            })
    }

    #[inline]
    fn crossing(e: &Event, m: &PairState) -> f64 {
        match *e {
            Event::Pair(s) => m.gap[s],
            Event::Back(s) => m.back_gap[s],
            Event::Ahead(u) | Event::Behind(u) => m.u - u,
        }
    }

    /// To within a tolerance of the boundary, whichever side (the state sits on it within
    /// that); a crossing already due at the start is taken at once (an event simultaneous
    /// with the one just taken: with ideal teeth every pair loses contact together).
    #[inline]
    fn location(e: &Event, end: &PairState) -> Location {
        // The roll position's rounding grows with u: stop there rather than at 1e-15.
        let at_point = match e {
            Event::Ahead(_) | Event::Behind(_) => 4.0 * f64::EPSILON * end.u.abs() + 1e-15,
            _ => 1e-15,
        };
        Location {
            at_point,
            at_end: 0.0,
            graze: 0.0,
        }
    }

    /// A pair's load or the back contact flips; a path change moves the path on, the pairs
    /// staying on it keep their state and an entering pair carries load if its x_j exceeds b.
    fn enter(&self, region: &mut PairRegion, event: Event, m: &PairState) {
        let pm = self.pm;
        let b = self.mesh.p.backlash_half;
        match event {
            Event::Pair(s) => region.loaded ^= 1 << s,
            Event::Back(s) => region.back ^= 1 << s,
            Event::Ahead(_) | Event::Behind(_) => {
                let (newest, on_path) = pm.next_path(
                    (region.newest, region.on_path),
                    matches!(event, Event::Ahead(_)),
                );
                let (mut loaded, mut back) = (0u8, 0u8);
                for s in 0..i64::from(on_path) {
                    let j = newest - s;
                    let old = region.newest - j;
                    let (drive, coast) = if (0..i64::from(region.on_path)).contains(&old) {
                        (
                            region.loaded & (1 << old) != 0,
                            region.back & (1 << old) != 0,
                        )
                    } else {
                        let sigma = m.u - j as f64;
                        let gap = m.x - pm.separation(j, sigma) - b;
                        let back_gap = -m.x - b - pm.back_separation(sigma);
                        (
                            pm.loads(gap, m.x_rate, b),
                            pm.loads_back(back_gap, m.x_rate),
                        )
                    };
                    loaded |= u8::from(drive) << s;
                    back |= u8::from(coast) << s;
                }
                *region = PairRegion {
                    newest,
                    on_path,
                    loaded,
                    back,
                };
            }
        }
    }

    #[inline]
    fn transition(before: &PairRegion, after: &PairRegion) -> Option<Transition> {
        match (before.contact(), after.contact()) {
            (Contact::Drive, Contact::Separated) => Some(Transition::ContactLoss),
            _ if after.back != 0 && before.back == 0 => Some(Transition::BackImpact),
            _ => None,
        }
    }

    #[inline]
    fn settled(&self, r: PairRegion, _: &PairState) -> PairRegion {
        r
    }

    #[inline]
    fn classify<L: Translations>(&self, y: &State<L>, _: &PairState) -> PairRegion {
        self.pm
            .classify(self.mesh.p, y, self.excitation(y.phi1_rad))
    }
}
