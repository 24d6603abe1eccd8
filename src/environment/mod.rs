//! The environment of the vehicle: the atmosphere and the Earth.
//!
//! * [`atmosphere`]: air state (temperature, pressure, density, speed of sound) as a function of
//!   geometric altitude above mean sea level — US Standard Atmosphere 1976 ([`Us1976`]), the
//!   thesis's exponential density law ([`Exponential`], Eq. A.13) and a constant sea-level
//!   atmosphere ([`ConstantSeaLevel`]), selected at run time by [`AtmosphereModel`].
//! * [`earth`]: the Earth's shape (WGS-84 ellipsoid or sphere), J2 gravitation, rotation rate
//!   and the ECEF ↔ geodetic ↔ NED conversions ([`EarthModel`]).
//!
//! # Frames
//! * **ECEF** (Earth-centred, Earth-fixed): origin at the centre of the Earth, x axis towards
//!   latitude 0 / longitude 0 (equator, prime meridian), z axis towards the north pole, y axis
//!   completing the right-handed triad (towards longitude 90° E). It rotates relative to
//!   inertial space at ω about z ([`EarthModel::rotation_vector`]).
//! * **NED** (local North-East-Down): at a point of latitude φ and longitude λ, x towards
//!   north, y towards east, z down (along the inward ellipsoid normal for the WGS-84 shape,
//!   along -r̂ for the sphere). [`EarthModel::ned_to_ecef`] gives the rotation matrix whose
//!   columns are those axes in ECEF: v_ecef = M v_ned.
//! * Latitude is geodetic for the ellipsoid and geocentric for the sphere; longitude is east
//!   positive.
//!
//! # Units
//! SI throughout, stated in every name: metres (`_m`), seconds, radians (`_rad`), kelvin
//! (`_k`), pascals (`_pa`), kg/m³ (`_kg_m3`), m/s (`_m_s`), m/s² (`_m_s2`), m³/s² (`_m3_s2`).
//! Altitudes passed to an [`Atmosphere`] are geometric heights above mean sea level.
//!
//! Nothing here allocates or panics on any input; a NaN input gives NaN in every output that
//! depends on it.

pub mod atmosphere;
pub mod earth;
pub mod ground_track;

pub use atmosphere::{
    Atmosphere, AtmosphereKind, AtmosphereModel, AtmosphereSample, ConstantSeaLevel, Exponential,
    Us1976,
};
pub use earth::{EarthKind, EarthModel, EarthShape, Geodetic, GeodeticPoint};
pub use ground_track::GroundReference;
