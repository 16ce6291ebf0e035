//! The lumped law ([`Mesh`]) as a [`MeshLaw`]: three regions of one dead-zone force, the
//! crossings being x = ±b. Without backlash the regions' laws coincide, so nothing is
//! located and the region is taken from where the step ends.

use super::{Location, MeshLaw, Transition};
use crate::excitation::TeValue;
use crate::state::Translations;
use crate::{Contact, Mesh, MeshState, State};

/// A boundary of the dead zone being crossed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Crossing {
    /// The DTE on the boundary, ±b, m.
    level_m: f64,
    /// The region on its far side.
    entered: Contact,
}

impl MeshLaw for Mesh<'_> {
    type Region = Contact;
    type Piece = Contact;
    type Excitation = (f64, TeValue);
    type At = MeshState;
    type Event = Crossing;

    #[inline]
    fn mesh(&self) -> &Mesh<'_> {
        self
    }

    #[inline]
    fn piece(&self, r: &Contact) -> Contact {
        *r
    }

    #[inline]
    fn excitation(&self, phi1_rad: f64) -> (f64, TeValue) {
        self.p.excitation.at(phi1_rad)
    }

    #[inline]
    fn at<L: Translations>(&self, piece: &Contact, y: &State<L>, ex: (f64, TeValue)) -> MeshState {
        self.state_with(y, *piece, ex)
    }

    #[inline]
    fn force_dte(m: &MeshState) -> (f64, f64) {
        (m.force, m.x)
    }

    #[inline]
    fn contact(r: &Contact) -> Contact {
        *r
    }

    #[inline]
    fn crossed(&self, r: &Contact, end: &MeshState) -> impl Iterator<Item = Crossing> {
        let target = Mesh::classify(self, end.x);
        let crossing = (self.p.backlash_half > 0.0 && target != *r).then(|| {
            let (level_m, entered) = self.boundary(*r, target);
            Crossing { level_m, entered }
        });
        crossing.into_iter()
    }

    #[inline]
    fn crossing(e: &Crossing, m: &MeshState) -> f64 {
        m.x - e.level_m
    }

    /// To the crossed side: the state at the fraction found has crossed (or sits on) the
    /// boundary; a graze inside the step is taken at its end.
    #[inline]
    fn location(_: &Crossing, _: &MeshState) -> Location {
        Location {
            at_point: 0.0,
            at_end: 1e-15,
            graze: 1.0,
        }
    }

    #[inline]
    fn enter(&self, r: &mut Contact, e: Crossing, _: &MeshState) {
        *r = e.entered;
    }

    #[inline]
    fn transition(before: &Contact, after: &Contact) -> Option<Transition> {
        match (before, after) {
            (Contact::Drive, Contact::Separated) => Some(Transition::ContactLoss),
            (Contact::Separated, Contact::Back) => Some(Transition::BackImpact),
            _ => None,
        }
    }

    #[inline]
    fn settled(&self, _: Contact, end: &MeshState) -> Contact {
        Mesh::classify(self, end.x)
    }

    #[inline]
    fn classify<L: Translations>(&self, _: &State<L>, end: &MeshState) -> Contact {
        Mesh::classify(self, end.x)
    }
}
