//! The membrane as a closed curve and the spectral tools on it: its [`geometry`] (tangent,
//! normal, curvature, arclength, area, length) from the [`spectral`] derivatives, the initial
//! [`shape`], and what keeps a discrete curve faithful at low resolution — arclength
//! [`redistribute`]-ion, the shape [`filter`], [`antialias`]-ed products, and the area and
//! length [`correction`].

pub mod antialias;
pub mod correction;
pub mod filter;
pub mod geometry;
pub mod redistribute;
pub mod shape;
pub mod spectral;
