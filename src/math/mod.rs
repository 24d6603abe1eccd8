//! Numerics shared by the physics, each written once: forward-mode dual numbers ([`dual`]),
//! Gauss–Legendre quadrature ([`quadrature`]), half-integer powers ([`powers`]), bracketing root
//! finders ([`roots`]) and the rotations between the frames of the model ([`rotation`]). Safe
//! Rust, no allocation on the hot paths, nothing FMI-specific.

pub mod dual;
pub mod powers;
pub mod quadrature;
pub mod roots;
pub mod rotation;

pub use dual::Dual;
