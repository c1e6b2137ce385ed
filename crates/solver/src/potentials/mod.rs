//! Layer potentials of Stokes flow on a curve and their quadratures: the [`single_layer`]
//! (log-singular on the curve, integrated by the rule of [`log_quadrature`]) and the
//! [`double_layer`] (smooth on the curve, its diagonal from the curvature); and the
//! [`near_singular`] rows of both at targets off a curve (other vesicles' nodes).

pub mod double_layer;
pub mod log_quadrature;
pub mod near_singular;
pub mod single_layer;
