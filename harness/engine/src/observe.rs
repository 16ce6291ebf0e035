//! Observers of a running system: a recorder of chosen outputs.

use crate::master::{Handle, System};
use crate::Error;

/// Records outputs at every communication point.
#[derive(Debug, Clone)]
pub struct Recorder {
    pub names: Vec<String>,
    handles: Vec<Handle>,
    /// Per row: time (s), then the values in the order of `names`.
    pub rows: Vec<Vec<f64>>,
}

impl Recorder {
    /// A recorder of `paths` ("component.variable") of `sys`; records the current point.
    pub fn new(sys: &mut System, paths: &[String]) -> Result<Self, Error> {
        let handles = sys.handles(paths)?;
        let mut r = Self {
            names: paths.to_vec(),
            handles,
            rows: Vec::new(),
        };
        r.record(sys);
        Ok(r)
    }
    pub fn record(&mut self, sys: &System) {
        let mut row = Vec::with_capacity(self.handles.len() + 1);
        row.push(sys.time());
        row.extend(self.handles.iter().map(|&h| sys.value(h)));
        self.rows.push(row);
    }
}
