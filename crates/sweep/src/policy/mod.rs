//! What a sweep does with a point beyond running it once: [`escalate`] a failed point to a finer
//! N, [`extend`] an undecided one past its duration, and [`refine`] a regime boundary by adding
//! the points halfway between neighbours whose labels differ.

pub mod escalate;
pub mod extend;
pub mod refine;
