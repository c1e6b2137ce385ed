//! Time stepping: one semi-implicit step's linear system ([`stepper`]), solved directly or by
//! the preconditioned GMRES of [`krylov`], the coefficients of the variable-step schemes
//! ([`sbdf`]), and the step-size controller ([`adaptive`]).

pub mod adaptive;
pub mod krylov;
pub mod sbdf;
pub mod stepper;
