//! Earth model: shape (WGS-84 ellipsoid or sphere), J2 gravitation, rotation, and the
//! conversions between Earth-centred Earth-fixed (ECEF) positions, geodetic coordinates and local
//! North-East-Down (NED) axes.
//!
//! Frames: ECEF has its origin at the Earth's centre, x towards latitude 0 / longitude 0, z
//! towards the north pole, y completing the right-handed triad (towards 90° E). The ECI frame
//! used with [`EarthModel::gravitation`] shares the z axis; ECEF rotates relative to it at
//! [`EarthModel::rotation_vector`]. Units: metres, radians, seconds.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// WGS-84 semi-major axis (equatorial radius), m.
pub const WGS84_EQUATORIAL_RADIUS_M: f64 = 6_378_137.0;
/// WGS-84 inverse flattening 1/f, dimensionless.
pub const WGS84_INVERSE_FLATTENING: f64 = 298.257_223_563;
/// Earth's gravitational parameter GM (WGS-84, as in NASA/TM-2015-218675), m³/s².
pub const EARTH_GM_M3_S2: f64 = 3.986_004_418e14;
/// Earth's second zonal harmonic J2 (value of NASA/TM-2015-218675), dimensionless.
pub const EARTH_J2: f64 = 1.082_629_82e-3;
/// Earth's rotation rate relative to inertial space, rad/s.
pub const EARTH_ROTATION_RATE_RAD_S: f64 = 7.292_115e-5;
/// Mean Earth radius used for the spherical models, m. The thesis does not state a radius; this
/// is the IUGG mean radius 6 371 km.
pub const EARTH_MEAN_RADIUS_M: f64 = 6_371_000.0;

/// Beyond this multiple of the equatorial radius the geodetic latitude equals the geocentric one
/// to double precision (2 / ε), and the ellipsoid algorithm would overflow; a spherical
/// treatment is used instead.
const FAR_FIELD_RADII: f64 = 2.0 / f64::EPSILON;

/// Shape of the Earth used for altitude and latitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum EarthShape {
    /// Oblate ellipsoid of revolution (equatorial radius and flattening of the [`EarthModel`]);
    /// latitude is geodetic, altitude is measured along the ellipsoid normal.
    Wgs84,
    /// Sphere of radius `equatorial_radius_m` (flattening ignored); latitude is geocentric,
    /// altitude is |r| - R.
    Sphere,
}

/// Geodetic (ellipsoid) or geocentric (sphere) coordinates of a point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Geodetic {
    /// Latitude, rad, in [-π/2, π/2] (geodetic for [`EarthShape::Wgs84`], geocentric for
    /// [`EarthShape::Sphere`]).
    pub latitude_rad: f64,
    /// Longitude, rad, east positive, in [-π, π].
    pub longitude_rad: f64,
    /// Altitude above the reference surface, m (negative below it).
    pub altitude_m: f64,
}

/// A position located on the Earth model by [`EarthModel::locate`]: the altitude, with the
/// latitude and longitude kept as the directions that define them. The angles (two `atan2`) are
/// computed only when asked for, and the local NED axes need no trigonometric function at all;
/// the right-hand side uses only the altitude (and the axes with wind or NED control).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeodeticPoint {
    /// Altitude above the reference surface, m (negative below it); as
    /// [`EarthModel::geodetic_from_ecef`].
    pub altitude_m: f64,
    /// (sin φ, cos φ) times a positive factor; φ is geodetic for [`EarthShape::Wgs84`],
    /// geocentric for [`EarthShape::Sphere`].
    latitude_direction: (f64, f64),
    /// The ECEF (y, x) of the point, m: the longitude is atan2(y, x).
    longitude_direction: (f64, f64),
}

impl GeodeticPoint {
    /// Latitude, rad, in [-π/2, π/2].
    pub fn latitude_rad(&self) -> f64 {
        self.latitude_direction.0.atan2(self.latitude_direction.1)
    }

    /// Longitude, rad, east positive, in [-π, π].
    pub fn longitude_rad(&self) -> f64 {
        self.longitude_direction.0.atan2(self.longitude_direction.1)
    }

    /// The angles: equal to [`EarthModel::geodetic_from_ecef`] of the same position.
    pub fn angles(&self) -> Geodetic {
        Geodetic {
            latitude_rad: self.latitude_rad(),
            longitude_rad: self.longitude_rad(),
            altitude_m: self.altitude_m,
        }
    }

    /// The matrix of [`EarthModel::ned_to_ecef`] at this point (columns North, East, Down in
    /// ECEF), from the normalised directions. Where a direction is (0, 0) (the longitude on the
    /// polar axis, the latitude at the centre of the sphere), its angle is that of `atan2`.
    pub fn ned_to_ecef(&self) -> Matrix3<f64> {
        let (sin_lat, cos_lat) = unit(self.latitude_direction);
        let (sin_lon, cos_lon) = unit(self.longitude_direction);
        crate::math::rotation::c_en_from_trig(sin_lat, cos_lat, sin_lon, cos_lon)
    }
}

/// The sine and cosine of atan2(s, c): (s, c) / |(s, c)|, or of atan2's angle for (0, 0).
fn unit((s, c): (f64, f64)) -> (f64, f64) {
    let n = s.hypot(c);
    if n == 0.0 {
        return s.atan2(c).sin_cos();
    }
    (s / n, c / n)
}

/// Shape, gravitation and rotation of the Earth.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EarthModel {
    /// Ellipsoid or sphere.
    pub shape: EarthShape,
    /// Equatorial radius a (sphere radius for [`EarthShape::Sphere`]), m. Also the reference
    /// radius of the J2 term.
    pub equatorial_radius_m: f64,
    /// Flattening f = (a - b) / a, dimensionless, in [0, 1) (ignored for a sphere).
    pub flattening: f64,
    /// Gravitational parameter GM, m³/s².
    pub gm_m3_s2: f64,
    /// Second zonal harmonic J2, dimensionless (used whatever the shape; 0 for point-mass
    /// gravitation).
    pub j2: f64,
    /// Rotation rate about the polar (z) axis relative to inertial space, rad/s.
    pub rotation_rate_rad_s: f64,
}

impl Default for EarthModel {
    /// [`EarthModel::wgs84_j2`].
    fn default() -> Self {
        Self::wgs84_j2()
    }
}

crate::choice_enum! {
    /// Which Earth a run uses (`environment.earth`).
    pub enum EarthKind: "Earth", "Earth model (shape, gravitation, rotation)" {
        /// [`EarthModel::wgs84_j2`].
        #[default]
        Wgs84J2 = 1 => ("wgs84_j2", "WGS-84 ellipsoid with J2 gravitation, rotating"),
        /// [`EarthModel::spherical_rotating`] (the thesis's Earth).
        SphereRotating = 2 => ("sphere_rotating", "sphere with central gravitation, rotating (thesis)"),
        /// [`EarthModel::spherical_fixed`].
        SphereFixed = 3 => ("sphere_fixed", "sphere with central gravitation, not rotating"),
    }
}

impl EarthKind {
    /// The Earth model of this choice.
    pub fn model(self) -> EarthModel {
        match self {
            EarthKind::Wgs84J2 => EarthModel::wgs84_j2(),
            EarthKind::SphereRotating => EarthModel::spherical_rotating(),
            EarthKind::SphereFixed => EarthModel::spherical_fixed(),
        }
    }
}

impl EarthModel {
    /// Rotating WGS-84 ellipsoid with J2 gravitation, the setup of the NASA 6-DOF check cases
    /// (NASA/TM-2015-218675): a = 6 378 137 m, 1/f = 298.257223563, GM = 3.986004418e14 m³/s²,
    /// J2 = 1.08262982e-3, ω = 7.292115e-5 rad/s.
    pub fn wgs84_j2() -> Self {
        Self {
            shape: EarthShape::Wgs84,
            equatorial_radius_m: WGS84_EQUATORIAL_RADIUS_M,
            flattening: 1.0 / WGS84_INVERSE_FLATTENING,
            gm_m3_s2: EARTH_GM_M3_S2,
            j2: EARTH_J2,
            rotation_rate_rad_s: EARTH_ROTATION_RATE_RAD_S,
        }
    }

    /// The thesis's Earth: a rotating sphere with point-mass gravitation. Radius 6 371 000 m
    /// (the mean radius; the thesis does not state one), GM = 3.986004418e14 m³/s², J2 = 0,
    /// ω = 7.292115e-5 rad/s.
    pub fn spherical_rotating() -> Self {
        Self {
            shape: EarthShape::Sphere,
            equatorial_radius_m: EARTH_MEAN_RADIUS_M,
            flattening: 0.0,
            gm_m3_s2: EARTH_GM_M3_S2,
            j2: 0.0,
            rotation_rate_rad_s: EARTH_ROTATION_RATE_RAD_S,
        }
    }

    /// As [`EarthModel::spherical_rotating`] but not rotating (ω = 0).
    pub fn spherical_fixed() -> Self {
        Self {
            rotation_rate_rad_s: 0.0,
            ..Self::spherical_rotating()
        }
    }

    /// First eccentricity squared e² = f (2 - f) of the reference surface (0 for a sphere).
    pub fn eccentricity_squared(&self) -> f64 {
        match self.shape {
            EarthShape::Wgs84 => self.flattening * (2.0 - self.flattening),
            EarthShape::Sphere => 0.0,
        }
    }

    /// Polar radius b = a (1 - f) of the reference surface (a for a sphere), m.
    pub fn polar_radius_m(&self) -> f64 {
        match self.shape {
            EarthShape::Wgs84 => self.equatorial_radius_m * (1.0 - self.flattening),
            EarthShape::Sphere => self.equatorial_radius_m,
        }
    }

    /// Gravitational potential energy per unit mass V (J/kg, negative; g = -∇V) of the point
    /// mass plus J2 field at an Earth-centred position `r_m` (m):
    /// V = -GM/r [1 - J2 (a/r)² (3 z²/r² - 1)/2]. Returns -∞ at the centre.
    pub fn gravitational_potential_j_kg(&self, r_m: &Vector3<f64>) -> f64 {
        let r = r_m.norm();
        if r == 0.0 {
            return f64::NEG_INFINITY;
        }
        let a_over_r = self.equatorial_radius_m / r;
        let sin_lat = r_m.z / r;
        let p2 = 0.5 * (3.0 * sin_lat * sin_lat - 1.0);
        -self.gm_m3_s2 / r * (1.0 - self.j2 * a_over_r * a_over_r * p2)
    }

    /// Gravitational acceleration (no centrifugal term) at an Earth-centred position `r_m` (m),
    /// in the same axes as the position, m/s². Valid in ECEF and in ECI, because the J2 field is
    /// symmetric about the polar z axis that both frames share:
    ///
    /// g_x,y = -GM x,y / r³ [1 + 1.5 J2 (a/r)² (1 - 5 z²/r²)],
    /// g_z   = -GM z / r³ [1 + 1.5 J2 (a/r)² (3 - 5 z²/r²)].
    ///
    /// Returns the zero vector at the centre (r = 0).
    pub fn gravitation(&self, r_m: &Vector3<f64>) -> Vector3<f64> {
        let r = r_m.norm();
        if r == 0.0 {
            return Vector3::zeros();
        }
        let unit = r_m / r;
        let a_over_r = self.equatorial_radius_m / r;
        let k = 1.5 * self.j2 * a_over_r * a_over_r;
        let five_sin2 = 5.0 * unit.z * unit.z;
        let g_over_r2 = self.gm_m3_s2 / r / r;
        let horizontal = -g_over_r2 * (1.0 + k * (1.0 - five_sin2));
        let polar = -g_over_r2 * (1.0 + k * (3.0 - five_sin2));
        Vector3::new(horizontal * unit.x, horizontal * unit.y, polar * unit.z)
    }

    /// Centrifugal acceleration -ω × (ω × r) of the rotating ECEF frame at ECEF position
    /// `r_ecef_m` (m), m/s².
    pub fn centrifugal_acceleration(&self, r_ecef_m: &Vector3<f64>) -> Vector3<f64> {
        let w2 = self.rotation_rate_rad_s * self.rotation_rate_rad_s;
        Vector3::new(w2 * r_ecef_m.x, w2 * r_ecef_m.y, 0.0)
    }

    /// Gravity (gravitation plus the centrifugal term of the rotating Earth) at ECEF position
    /// `r_ecef_m` (m), in ECEF axes, m/s².
    pub fn gravity_ecef(&self, r_ecef_m: &Vector3<f64>) -> Vector3<f64> {
        self.gravitation(r_ecef_m) + self.centrifugal_acceleration(r_ecef_m)
    }

    /// Earth rotation vector relative to inertial space, (0, 0, ω) rad/s, in ECEF (= ECI) axes.
    pub fn rotation_vector(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, self.rotation_rate_rad_s)
    }

    /// Geodetic coordinates of an ECEF position `r_ecef_m` (m).
    ///
    /// [`EarthShape::Wgs84`]: geodetic latitude by the closed form of Vermeille (J. Geodesy
    /// 2011), arranged to avoid cancellation and valid everywhere: at the poles, on the equator
    /// and inside the evolute near the centre (where the nearest surface point is returned).
    /// The height along the normal is then evaluated in double-double arithmetic. Against a
    /// 60-digit reference (see the tests) the latitude is within 2e-16 rad and the height within
    /// 1.5 ulp of itself: below 2e-10 m from -5 km to 1 000 km altitude, 1.3e-9 m deep inside
    /// the Earth (|h| > 4 194 km, where one ulp is 9.3e-10 m). Far beyond the Earth (|r| > 2a/ε)
    /// the geocentric latitude and |r| - a are returned (equal to double precision). At the
    /// poles the longitude is `atan2(y, x)` (0 on the axis itself).
    ///
    /// [`EarthShape::Sphere`]: geocentric latitude and altitude |r| - R.
    pub fn geodetic_from_ecef(&self, r_ecef_m: &Vector3<f64>) -> Geodetic {
        self.locate(r_ecef_m).angles()
    }

    /// The position `r_ecef_m` (m, ECEF) on the Earth model, as [`Self::geodetic_from_ecef`]
    /// finds it (same method and accuracy), with the angles left to [`GeodeticPoint`]. The
    /// ellipsoid height is evaluated from the normalised latitude direction (h is stationary
    /// in the latitude at the foot of the normal, so this is as accurate as from the angle).
    pub fn locate(&self, r_ecef_m: &Vector3<f64>) -> GeodeticPoint {
        let (x, y, z) = (r_ecef_m.x, r_ecef_m.y, r_ecef_m.z);
        let a = self.equatorial_radius_m;
        let rho = x.hypot(y);
        let distance = rho.hypot(z);
        let longitude_direction = (y, x);
        let e2 = self.eccentricity_squared();
        if e2 == 0.0 || distance > FAR_FIELD_RADII * a {
            return GeodeticPoint {
                altitude_m: distance - a,
                latitude_direction: (z, rho),
                longitude_direction,
            };
        }
        let latitude_direction = ellipsoid_latitude(rho, z, a, e2);
        let (s, c) = unit(latitude_direction);
        GeodeticPoint {
            altitude_m: ellipsoid_height(x, y, z, a, self.flattening, s, c),
            latitude_direction,
            longitude_direction,
        }
    }

    /// ECEF position (m) of geodetic coordinates `g` (geocentric latitude for a sphere).
    pub fn ecef_from_geodetic(&self, g: &Geodetic) -> Vector3<f64> {
        let (sin_lat, cos_lat) = g.latitude_rad.sin_cos();
        let (sin_lon, cos_lon) = g.longitude_rad.sin_cos();
        let a = self.equatorial_radius_m;
        let e2 = self.eccentricity_squared();
        // Prime-vertical radius of curvature N (= a for a sphere).
        let n = a / (1.0 - e2 * sin_lat * sin_lat).sqrt();
        let horizontal = (n + g.altitude_m) * cos_lat;
        Vector3::new(
            horizontal * cos_lon,
            horizontal * sin_lon,
            (n * (1.0 - e2) + g.altitude_m) * sin_lat,
        )
    }

    /// Rotation matrix whose columns are the local North, East and Down unit vectors expressed in
    /// ECEF, so that v_ecef = m · v_ned (and v_ned = mᵀ · v_ecef). Latitude (rad) is geodetic
    /// for the ellipsoid (Down is the inward ellipsoid normal) and geocentric for the sphere
    /// (Down is -r̂); longitude in rad.
    pub fn ned_to_ecef(&self, latitude_rad: f64, longitude_rad: f64) -> Matrix3<f64> {
        crate::math::rotation::c_en(latitude_rad, longitude_rad)
    }
}

/// Geodetic latitude on an oblate ellipsoid (0 < e² < 1) by Vermeille's closed form, from the
/// distance to the polar axis `rho` (m) and the height above the equatorial plane `z` (m), with
/// equatorial radius `a` (m) and first eccentricity squared `e2`. Returns the sine and cosine
/// of the latitude, up to a common positive factor.
fn ellipsoid_latitude(rho: f64, z: f64, a: f64, e2: f64) -> (f64, f64) {
    let e2m = 1.0 - e2;
    let e4 = e2 * e2;
    let p = (rho / a) * (rho / a);
    let q = e2m * (z / a) * (z / a);
    let r = (p + q - e4) / 6.0;
    if e4 * q == 0.0 && r <= 0.0 {
        // On the equatorial plane within a e² of the centre (inside the evolute): the general
        // formulas give 0/0; take their limit z → 0 (k → 0). The nearest surface points are
        // off the plane; the northern one is returned (the southern one for z = -0).
        let zz = ((e4 - p) / e2m).sqrt();
        let xx = p.sqrt();
        return (if z.is_sign_negative() { -zz } else { zz }, xx);
    }
    // Outside the evolute (disc >= 0) the cubic resolvent has one real root; inside it, three.
    let s = e4 * p * q / 4.0;
    let r2 = r * r;
    let r3 = r * r2;
    let disc = s * (2.0 * r3 + s);
    let mut u = r;
    if disc >= 0.0 {
        // Choose the sign of the root that maximises |t3| (no cancellation).
        let mut t3 = s + r3;
        t3 += if t3 < 0.0 { -disc.sqrt() } else { disc.sqrt() };
        let t = t3.cbrt();
        u += t + if t == 0.0 { 0.0 } else { r2 / t };
    } else {
        // disc < 0 implies r < 0; take the root that avoids cancellation.
        let angle = (-disc).sqrt().atan2(-(s + r3));
        u += 2.0 * r * (angle / 3.0).cos();
    }
    let v = (u * u + e4 * q).sqrt();
    // u + v, written to avoid cancellation when u < 0; always > 0 here.
    let uv = if u < 0.0 { e4 * q / (v - u) } else { u + v };
    let w = (e2 * (uv - q) / (2.0 * v)).max(0.0);
    // k = sqrt(u + v + w²) - w without the subtraction.
    let k = uv / ((uv + w * w).sqrt() + w);
    (z / k, rho / (k + e2))
}

/// Height (m) of the point (x, y, z) (m, ECEF) above the ellipsoid (equatorial radius `a` m,
/// flattening `f`) along the normal at the geodetic latitude whose sine and cosine are `s`, `c`.
///
/// With c and s as rounded and n = |(c, s)|, the height along the normal of the
/// angle atan2(s, c) is h = [ρ c + z s - a sqrt(c² + (1 - f)² s²)] / n. The bracket is a
/// difference of two numbers close to |r|, so it is evaluated in double-double arithmetic; an
/// error δ in the latitude changes h only by about |r| δ² / 2 (h is stationary at the foot of
/// the normal), so the result is accurate to its own rounding.
fn ellipsoid_height(x: f64, y: f64, z: f64, a: f64, f: f64, s: f64, c: f64) -> f64 {
    let rho = DoubleDouble::product(x, x)
        .add(DoubleDouble::product(y, y))
        .sqrt();
    let projection = rho.scale(c).add(DoubleDouble::product(z, s));
    let one_minus_f = DoubleDouble::sum(1.0, -f);
    let b_over_a_squared = one_minus_f.mul(one_minus_f);
    let q = DoubleDouble::product(c, c).add(b_over_a_squared.scale(s).scale(s));
    let surface = q.sqrt().scale(a);
    let bracket = projection.add(surface.neg());
    (bracket.hi + bracket.lo) / (c * c + s * s).sqrt()
}

/// An unevaluated sum hi + lo of two doubles with |lo| ≤ ulp(hi) / 2 (about 106 significant
/// bits), built from error-free transformations (Knuth's two-sum, Dekker's two-product with
/// Veltkamp splitting; no fused multiply-add needed). Finite inputs below about 1e300 only;
/// used for the ellipsoid height.
#[derive(Debug, Clone, Copy)]
struct DoubleDouble {
    hi: f64,
    lo: f64,
}

impl DoubleDouble {
    /// Exact sum of two doubles.
    fn sum(a: f64, b: f64) -> Self {
        let hi = a + b;
        let b_virtual = hi - a;
        let lo = (a - (hi - b_virtual)) + (b - b_virtual);
        Self { hi, lo }
    }

    /// Renormalises hi + lo when |hi| ≥ |lo|.
    fn quick(hi: f64, lo: f64) -> Self {
        let s = hi + lo;
        Self {
            hi: s,
            lo: lo - (s - hi),
        }
    }

    /// Veltkamp split of a double into two 26-bit halves.
    fn split(a: f64) -> (f64, f64) {
        let t = 134_217_729.0 * a; // 2^27 + 1
        let hi = t - (t - a);
        (hi, a - hi)
    }

    /// Exact product of two doubles.
    fn product(a: f64, b: f64) -> Self {
        let hi = a * b;
        let (a_hi, a_lo) = Self::split(a);
        let (b_hi, b_lo) = Self::split(b);
        let lo = ((a_hi * b_hi - hi) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo;
        Self { hi, lo }
    }

    fn neg(self) -> Self {
        Self {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    fn add(self, other: Self) -> Self {
        let s = Self::sum(self.hi, other.hi);
        let t = Self::sum(self.lo, other.lo);
        let first = Self::quick(s.hi, s.lo + t.hi);
        Self::quick(first.hi, first.lo + t.lo)
    }

    fn scale(self, b: f64) -> Self {
        let p = Self::product(self.hi, b);
        Self::quick(p.hi, p.lo + self.lo * b)
    }

    fn mul(self, other: Self) -> Self {
        let p = Self::product(self.hi, other.hi);
        Self::quick(p.hi, p.lo + (self.hi * other.lo + self.lo * other.hi))
    }

    /// Square root (0 for 0), one Newton step from the double root.
    fn sqrt(self) -> Self {
        if self.hi <= 0.0 {
            return Self {
                hi: self.hi.max(0.0).sqrt(),
                lo: 0.0,
            };
        }
        let root = self.hi.sqrt();
        let square = Self::product(root, root);
        let correction = ((self.hi - square.hi) - square.lo + self.lo) / (2.0 * root);
        Self::quick(root, correction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    fn angle_diff(a: f64, b: f64) -> f64 {
        let d = (a - b).rem_euclid(2.0 * PI);
        d.min(2.0 * PI - d)
    }

    const LATITUDES_DEG: [f64; 19] = [
        -90.0,
        -89.999_999,
        -89.9,
        -75.0,
        -60.0,
        -45.0,
        -30.0,
        -10.0,
        -1e-7,
        0.0,
        1e-9,
        5.0,
        30.0,
        45.0,
        54.7,
        70.0,
        89.0,
        89.999_999_9,
        90.0,
    ];
    const LONGITUDES_DEG: [f64; 7] = [-180.0, -135.0, -45.0, 0.0, 10.0, 90.0, 179.9];
    const ALTITUDES_M: [f64; 9] = [
        -5_000.0,
        -10.0,
        0.0,
        1e-3,
        9_144.0,
        30_000.0,
        86_000.0,
        400_000.0,
        1_000_000.0,
    ];

    #[test]
    fn geodetic_ecef_round_trip_wgs84() {
        // Brief: 1e-6 m; the algorithm reaches the rounding level (about 1e-9 m, 1e-15 rad).
        let earth = EarthModel::wgs84_j2();
        let mut max_height_error_m: f64 = 0.0;
        let mut max_latitude_error_rad: f64 = 0.0;
        let mut max_position_error_m: f64 = 0.0;
        for &lat in &LATITUDES_DEG {
            for &lon in &LONGITUDES_DEG {
                for &alt in &ALTITUDES_M {
                    let g = Geodetic {
                        latitude_rad: lat.to_radians(),
                        longitude_rad: lon.to_radians(),
                        altitude_m: alt,
                    };
                    let r = earth.ecef_from_geodetic(&g);
                    let back = earth.geodetic_from_ecef(&r);
                    let r_back = earth.ecef_from_geodetic(&back);
                    max_height_error_m = max_height_error_m.max((back.altitude_m - alt).abs());
                    max_latitude_error_rad =
                        max_latitude_error_rad.max((back.latitude_rad - g.latitude_rad).abs());
                    max_position_error_m = max_position_error_m.max((r_back - r).norm());
                    if lat.abs() < 89.0 {
                        assert!(
                            angle_diff(back.longitude_rad, g.longitude_rad) < 1e-15,
                            "{g:?} -> {back:?}"
                        );
                    }
                }
            }
        }
        assert!(
            max_height_error_m < 1e-8,
            "height error {max_height_error_m} m"
        );
        assert!(
            max_latitude_error_rad < 1e-14,
            "lat error {max_latitude_error_rad} rad"
        );
        assert!(
            max_position_error_m < 1e-8,
            "position error {max_position_error_m} m"
        );
    }

    #[test]
    fn geodetic_matches_high_precision_reference() {
        // Reference: computed for this test with mpmath at 60 digits (fixed-point iteration of
        // tan φ = (z + e² N sin φ) / ρ to convergence, h = ρ cos φ + z sin φ - a W) for the
        // exact double inputs, WGS-84 a = 6378137 m, 1/f = 298.257223563.
        // Tolerances: 1e-15 rad, 1e-9 m.
        let reference: [(f64, f64, f64, f64, f64); 8] = [
            (4e6, 3e6, 3.5e6, 0.6140241084272591, -267801.4496189551),
            (6_387_280.999_951_441, 0.0, 0.0, 0.0, 9143.999951440841),
            (1e3, -2e3, 6.356e6, 1.5704468779214924, -751.9235494578057),
            (-5e6, 4e6, -3e6, -0.4404792945116556, 696793.885042874),
            (7e6, 0.0, 3e6, 0.40693065559580743, 1240965.4852693987),
            (100.0, 100.0, -6.4e6, -1.5707743766413267, 43247.68730693075),
            (
                6_378_137.0,
                0.0,
                1.0,
                1.578422502906833e-07,
                7.892112514534183e-08,
            ),
            (1e-3, 0.0, 7.4e6, 1.5707963266605394, 1043247.6857548205),
        ];
        let earth = EarthModel::wgs84_j2();
        for (x, y, z, latitude_rad, altitude_m) in reference {
            let g = earth.geodetic_from_ecef(&Vector3::new(x, y, z));
            assert!(
                (g.latitude_rad - latitude_rad).abs() < 1e-15,
                "({x}, {y}, {z}): {g:?}"
            );
            assert!(
                (g.altitude_m - altitude_m).abs() < 1e-9,
                "({x}, {y}, {z}): {g:?}"
            );
        }
    }

    #[test]
    fn geodetic_ecef_round_trip_sphere() {
        let earth = EarthModel::spherical_rotating();
        for &lat in &LATITUDES_DEG {
            for &lon in &LONGITUDES_DEG {
                for &alt in &ALTITUDES_M {
                    let g = Geodetic {
                        latitude_rad: lat.to_radians(),
                        longitude_rad: lon.to_radians(),
                        altitude_m: alt,
                    };
                    let r = earth.ecef_from_geodetic(&g);
                    assert!((r.norm() - (EARTH_MEAN_RADIUS_M + alt)).abs() < 1e-8);
                    let back = earth.geodetic_from_ecef(&r);
                    assert!((back.altitude_m - alt).abs() < 1e-6);
                    assert!((back.latitude_rad - g.latitude_rad).abs() < 1e-14);
                    assert!((earth.ecef_from_geodetic(&back) - r).norm() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn geodetic_near_centre_and_on_axes() {
        // Inside the evolute (|r| below about a e² = 43 km) several normals pass through a
        // point; the conversion must still return a surface point whose normal does, at the
        // distance of the nearest one.
        let earth = EarthModel::wgs84_j2();
        let a = WGS84_EQUATORIAL_RADIUS_M;
        let e2 = earth.eccentricity_squared();
        let b = earth.polar_radius_m();
        let points = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-20_000.0, 5_000.0, 0.0),
            Vector3::new(0.0, 42_000.0, 0.0),
            Vector3::new(a * e2, 0.0, 0.0),
            Vector3::new(50_000.0, 0.0, 0.0),
            Vector3::new(1_000.0, 0.0, 1e-3),
            Vector3::new(30_000.0, 0.0, -100.0),
            Vector3::new(10_000.0, 10_000.0, 10_000.0),
            Vector3::new(0.0, 0.0, 42_841.0),
            Vector3::new(0.0, 0.0, -1_000.0),
            Vector3::new(1e-3, 0.0, b),
            Vector3::new(3.0e6, -2.0e6, -4.0e6),
        ];
        for r in points {
            let g = earth.geodetic_from_ecef(&r);
            assert!(
                g.latitude_rad.is_finite() && g.altitude_m.is_finite(),
                "{r:?}"
            );
            let back = earth.ecef_from_geodetic(&g);
            assert!((back - r).norm() < 1e-6, "{r:?} -> {g:?} -> {back:?}");
            // Nearest surface point: compare with a dense scan over latitude in the meridian
            // plane of the point.
            let rho = r.x.hypot(r.y);
            let mut nearest_m = f64::INFINITY;
            for i in 0..=200_000 {
                let phi = -FRAC_PI_2 + PI * f64::from(i) / 200_000.0;
                let n = a / (1.0 - e2 * phi.sin().powi(2)).sqrt();
                let foot = (n * phi.cos(), n * (1.0 - e2) * phi.sin());
                nearest_m = nearest_m.min((rho - foot.0).hypot(r.z - foot.1));
            }
            assert!(
                g.altitude_m.abs() <= nearest_m + 1e-6,
                "{r:?}: |h| = {} > {nearest_m}",
                g.altitude_m.abs()
            );
        }
        // Centre: the poles are the nearest surface points, at b.
        let centre = earth.geodetic_from_ecef(&Vector3::zeros());
        assert!((centre.latitude_rad.abs() - FRAC_PI_2).abs() < 1e-15);
        assert!((centre.altitude_m + b).abs() < 1e-6);
        // Poles.
        let north = earth.geodetic_from_ecef(&Vector3::new(0.0, 0.0, b + 100.0));
        assert_eq!(north.latitude_rad, FRAC_PI_2);
        assert!((north.altitude_m - 100.0).abs() < 1e-8);
        let south = earth.geodetic_from_ecef(&Vector3::new(0.0, 0.0, -b));
        assert_eq!(south.latitude_rad, -FRAC_PI_2);
        assert!(south.altitude_m.abs() < 1e-8);
        // Sphere centre.
        let sphere = EarthModel::spherical_fixed();
        let c = sphere.geodetic_from_ecef(&Vector3::zeros());
        assert_eq!(c.latitude_rad, 0.0);
        assert_eq!(c.altitude_m, -EARTH_MEAN_RADIUS_M);
    }

    #[test]
    fn geodetic_extreme_inputs_do_not_panic() {
        let earth = EarthModel::wgs84_j2();
        let nan = earth.geodetic_from_ecef(&Vector3::new(f64::NAN, 1.0, 1.0));
        assert!(nan.latitude_rad.is_nan() && nan.altitude_m.is_nan());
        for r in [
            Vector3::new(f64::MAX, f64::MAX, f64::MAX),
            Vector3::new(1e300, 0.0, -1e300),
            Vector3::new(1e-300, 1e-300, 1e-300),
            Vector3::new(0.0, 0.0, 1e25),
            Vector3::new(1e22, 0.0, 1e22),
        ] {
            let g = earth.geodetic_from_ecef(&r);
            assert!(g.latitude_rad.is_finite(), "{r:?} -> {g:?}");
            assert!(!g.altitude_m.is_nan(), "{r:?} -> {g:?}");
        }
        let far = earth.geodetic_from_ecef(&Vector3::new(1e22, 0.0, 1e22));
        assert!((far.latitude_rad - PI / 4.0).abs() < 1e-15);
    }

    #[test]
    fn nasa_atmos01_position_altitude() {
        // Reference: validation/reference_data/nasa_check_cases/Atmos_01_sim_01.csv, rows t = 0 and
        // t = 30 s: gePosition_m_X/Y/Z and altitudeMsl_m. sim_01's altitudes sit about 4.9e-5 m
        // above the WGS-84 height of its own positions, so the tolerance is 1e-4 m.
        let earth = EarthModel::wgs84_j2();
        let g0 = earth.geodetic_from_ecef(&Vector3::new(6_387_280.999_951_441, 0.0, 0.0));
        assert!((g0.altitude_m - 9_144.0).abs() < 1e-4);
        assert_eq!(g0.latitude_rad, 0.0);
        assert_eq!(g0.longitude_rad, 0.0);
        let g30 = earth.geodetic_from_ecef(&Vector3::new(
            6_382_891.546_500_24,
            6.400_653_548_568_241,
            0.0,
        ));
        assert!((g30.altitude_m - 4_754.546_540_753_28).abs() < 1e-4);
        // Longitude at 30 s (docs/references.md §1: 1.00278e-6 rad).
        assert!((g30.longitude_rad - 1.002_78e-6).abs() < 1e-11);
    }

    #[test]
    fn gravity_at_equator_surface() {
        let earth = EarthModel::wgs84_j2();
        let r = Vector3::new(WGS84_EQUATORIAL_RADIUS_M, 0.0, 0.0);
        let g = earth.gravitation(&r);
        // ≈ 9.814 m/s² gravitation, ≈ 9.780 m/s² with the centrifugal term (normal gravity at
        // the equator is 9.7803 m/s²).
        assert!((g.norm() - 9.814_197).abs() < 1e-5, "{}", g.norm());
        assert!((earth.gravity_ecef(&r).norm() - 9.780_282).abs() < 1e-5);
        assert!(g.y == 0.0 && g.z == 0.0 && g.x < 0.0);
        // Reference: validation/reference_data/nasa_check_cases/Atmos_09_sim_05.csv row t = 0 (sea level, lat 0, lon 0):
        // localGravity_m_s2 = 9.81419735327356 (gravitation only). Tolerance 1e-9 relative.
        assert!(rel(g.norm(), 9.814_197_353_273_56) < 1e-9);
    }

    #[test]
    fn gravity_matches_nasa_atmos01_local_gravity() {
        // Reference: validation/reference_data/nasa_check_cases/Atmos_01_sim_01.csv, column
        // localGravity_m_s2, rows t = 0 (gePosition (6387280.999951441, 0, 0) m, 9144 m at
        // lat 0, lon 0) and t = 30 s. Tolerance 1e-6 relative. The column is the J2
        // *gravitation* without the centrifugal term: subtracting ω²r (0.0340 m/s²) would miss
        // it by 0.35 %, which is checked too.
        let earth = EarthModel::wgs84_j2();
        let r0 = Vector3::new(6_387_280.999_951_441, 0.0, 0.0);
        let g0 = earth.gravitation(&r0).norm();
        assert!(rel(g0, 9.786_072_296_640_24) < 1e-6, "{g0}");
        let with_centrifugal = earth.gravity_ecef(&r0).norm();
        assert!(rel(with_centrifugal, 9.786_072_296_640_24) > 3e-3);
        let r30 = Vector3::new(6_382_891.546_500_24, 6.400_653_548_568_241, 0.0);
        assert!(rel(earth.gravitation(&r30).norm(), 9.799_555_299_077_28) < 1e-6);
    }

    #[test]
    fn gravitation_is_minus_gradient_of_potential() {
        let earth = EarthModel::wgs84_j2();
        let points = [
            Vector3::new(6.4e6, 0.0, 0.0),
            Vector3::new(3.0e6, -4.0e6, 4.2e6),
            Vector3::new(0.0, 0.0, 6.36e6),
            Vector3::new(-1.0e6, 2.0e6, -6.0e6),
            Vector3::new(7.0e6, 1.0e6, 1.0e6),
        ];
        let step_m = 1.0;
        for r in points {
            let g = earth.gravitation(&r);
            for axis in 0..3 {
                let mut dr = Vector3::zeros();
                dr[axis] = step_m;
                let gradient = (earth.gravitational_potential_j_kg(&(r + dr))
                    - earth.gravitational_potential_j_kg(&(r - dr)))
                    / (2.0 * step_m);
                assert!((g[axis] + gradient).abs() < 1e-6, "{r:?} axis {axis}");
            }
        }
        // J2 makes gravitation stronger on the equator and weaker at the poles than GM/r².
        let r = 6.5e6;
        let point_mass = EARTH_GM_M3_S2 / (r * r);
        assert!(earth.gravitation(&Vector3::new(r, 0.0, 0.0)).norm() > point_mass);
        let polar = earth.gravitation(&Vector3::new(0.0, 0.0, r));
        assert!(polar.norm() < point_mass && polar.z < 0.0);
        assert!(polar.x == 0.0 && polar.y == 0.0);
        // Centre: defined, zero.
        assert_eq!(earth.gravitation(&Vector3::zeros()), Vector3::zeros());
    }

    #[test]
    fn gravitation_point_mass_and_axial_symmetry() {
        let sphere = EarthModel::spherical_fixed();
        let r = Vector3::new(1.0e6, -3.0e6, 5.0e6);
        let g = sphere.gravitation(&r);
        let expected = -EARTH_GM_M3_S2 * r / r.norm().powi(3);
        assert!((g - expected).norm() < 1e-12 * expected.norm());
        // Rotating the position about z rotates the J2 gravitation the same way.
        let earth = EarthModel::wgs84_j2();
        let angle: f64 = 0.7;
        let rot = Matrix3::new(
            angle.cos(),
            -angle.sin(),
            0.0,
            angle.sin(),
            angle.cos(),
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let lhs = earth.gravitation(&(rot * r));
        let rhs = rot * earth.gravitation(&r);
        assert!((lhs - rhs).norm() < 1e-14 * rhs.norm());
    }

    #[test]
    fn located_point_gives_the_ned_axes_of_its_angles() {
        // GeodeticPoint's NED axes come from the normalised directions, without sin/cos: the
        // reference is c_en of the angles, to rounding (1e-15 per element), on the ellipsoid
        // and the sphere, on the poles (longitude direction (0, 0)) and at the centre.
        for earth in [EarthModel::wgs84_j2(), EarthModel::spherical_rotating()] {
            let mut points = vec![
                Vector3::new(0.0, 0.0, 6.4e6),
                Vector3::new(0.0, 0.0, -6.4e6),
                Vector3::zeros(),
            ];
            for &lat in &LATITUDES_DEG {
                for &lon in &LONGITUDES_DEG {
                    for &alt in &ALTITUDES_M {
                        points.push(earth.ecef_from_geodetic(&Geodetic {
                            latitude_rad: lat.to_radians(),
                            longitude_rad: lon.to_radians(),
                            altitude_m: alt,
                        }));
                    }
                }
            }
            for r in points {
                let p = earth.locate(&r);
                let g = p.angles();
                let reference = earth.ned_to_ecef(g.latitude_rad, g.longitude_rad);
                let m = p.ned_to_ecef();
                assert!((m - reference).amax() < 1e-15, "{r:?}: {m} vs {reference}");
            }
        }
    }

    #[test]
    fn ned_matrix_is_orthonormal_and_down_is_inward() {
        let earth = EarthModel::wgs84_j2();
        for &lat in &LATITUDES_DEG {
            for &lon in &LONGITUDES_DEG {
                let m = earth.ned_to_ecef(lat.to_radians(), lon.to_radians());
                assert!((m.transpose() * m - Matrix3::identity()).norm() < 1e-15);
                assert!((m.determinant() - 1.0).abs() < 1e-15);
                // Columns are N, E, D: they are the directions in which the ECEF position moves
                // with latitude, longitude and minus altitude.
                let g = Geodetic {
                    latitude_rad: lat.to_radians().clamp(-1.5, 1.5),
                    longitude_rad: lon.to_radians(),
                    altitude_m: 1_000.0,
                };
                let m = earth.ned_to_ecef(g.latitude_rad, g.longitude_rad);
                let r = earth.ecef_from_geodetic(&g);
                let shifted = |dlat: f64, dlon: f64, dalt: f64| {
                    earth.ecef_from_geodetic(&Geodetic {
                        latitude_rad: g.latitude_rad + dlat,
                        longitude_rad: g.longitude_rad + dlon,
                        altitude_m: g.altitude_m + dalt,
                    }) - r
                };
                let north = shifted(1e-7, 0.0, 0.0).normalize();
                let east = shifted(0.0, 1e-7, 0.0).normalize();
                let down = shifted(0.0, 0.0, -1_000.0).normalize();
                assert!((north - m.column(0)).norm() < 1e-6);
                assert!((east - m.column(1)).norm() < 1e-6);
                assert!((down - m.column(2)).norm() < 1e-9);
            }
        }
        // At the equator (lat 0, lon 0) Down is -r̂ = -x, North is +z, East is +y.
        let m = earth.ned_to_ecef(0.0, 0.0);
        let r = earth.ecef_from_geodetic(&Geodetic {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            altitude_m: 0.0,
        });
        assert!((m.column(2) + r.normalize()).norm() < 1e-15);
        assert_eq!(m.column(0).into_owned(), Vector3::z());
        assert_eq!(m.column(1).into_owned(), Vector3::y());
        // Sphere: Down is -r̂ everywhere.
        let sphere = EarthModel::spherical_rotating();
        let g = Geodetic {
            latitude_rad: 0.6,
            longitude_rad: -2.0,
            altitude_m: 5_000.0,
        };
        let r = sphere.ecef_from_geodetic(&g);
        let d = sphere
            .ned_to_ecef(g.latitude_rad, g.longitude_rad)
            .column(2)
            .into_owned();
        assert!((d + r.normalize()).norm() < 1e-15);
    }

    #[test]
    fn constructors_and_rotation() {
        let w = EarthModel::wgs84_j2();
        assert_eq!(w, EarthModel::default());
        assert_eq!(w.shape, EarthShape::Wgs84);
        assert!((w.polar_radius_m() - 6_356_752.314_245).abs() < 1e-6);
        assert_eq!(w.rotation_vector(), Vector3::new(0.0, 0.0, 7.292_115e-5));
        let s = EarthModel::spherical_rotating();
        assert_eq!(s.shape, EarthShape::Sphere);
        assert_eq!(s.equatorial_radius_m, 6_371_000.0);
        assert_eq!(s.j2, 0.0);
        assert_eq!(s.rotation_rate_rad_s, 7.292_115e-5);
        let f = EarthModel::spherical_fixed();
        assert_eq!(f.rotation_vector(), Vector3::zeros());
        assert_eq!(f.gm_m3_s2, 3.986_004_418e14);
        // Centrifugal term: ω²a ≈ 0.0339 m/s² outward at the equator, none at the poles.
        let c = w.centrifugal_acceleration(&Vector3::new(WGS84_EQUATORIAL_RADIUS_M, 0.0, 0.0));
        assert!((c.x - 0.033_915).abs() < 1e-6 && c.y == 0.0 && c.z == 0.0);
        assert_eq!(
            w.centrifugal_acceleration(&Vector3::new(0.0, 0.0, 6.0e6)),
            Vector3::zeros()
        );
    }
}
