//! The model's errors, one enum for the crate: the messages are the ones the FMU logs, the
//! fields what a caller needs to act on them.

use crate::{FullState, ParamError};

/// Why the pair could not be started or stepped.
#[derive(Debug, Clone, thiserror::Error)]
pub enum Error {
    /// A parameter out of its range ([`crate::Params::new`]).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The start state is not finite.
    #[error("the initial state ({state}) is not finite")]
    NonFiniteStart { state: FullState },
    /// The step limit needs more internal steps than allowed, known before stepping.
    #[error(
        "communication step {step_s} s needs about {estimate:.0} internal steps, more than max_substeps = {max_substeps}: use a shorter communication step or raise max_substeps"
    )]
    StepTooLong {
        /// The communication step, s.
        step_s: f64,
        /// Internal steps the step limit asks for.
        estimate: f64,
        max_substeps: u64,
    },
    /// More internal steps than allowed were taken (the pinion sped up within the step).
    #[error("more than max_substeps = {max_substeps} internal steps in one communication step")]
    TooManySubsteps { max_substeps: u64 },
    /// The state became non-finite within the step.
    #[error(
        "the state became non-finite at t = {t_s} s ({state}): a parameter or input is extreme or the internal step too coarse"
    )]
    NonFinite {
        /// Time reached, s.
        t_s: f64,
        state: FullState,
    },
    /// The impact law's pair penetrates deeper than the internal step was sized for.
    #[error(
        "a tooth pair penetrates {depth_m:.4e} m at t = {t_s:.6e} s, deeper than impact_penetration_max = {max_m:.4e} m, for which the internal step is sized: raise impact_penetration_max"
    )]
    TooDeep {
        /// The deepest penetration, m.
        depth_m: f64,
        /// The step's end, s.
        t_s: f64,
        /// impact_penetration_max, m.
        max_m: f64,
    },
}
