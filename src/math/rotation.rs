//! Rotations between the frames of the model (see [`crate::dynamics`] for the frames).
//!
//! A direction cosine matrix `c_ab` maps components in frame b to components in frame a:
//! `v_a = c_ab v_b`. Euler angles are the aerospace 3-2-1 sequence (yaw ψ, pitch θ, roll φ) from
//! local NED to body axes (thesis A.14).

use nalgebra::Matrix3;

/// Rotation about x by `angle`: maps body-axis components into the non-rolling frame when
/// `angle` is the spin angle φ_s (`c_fb`).
#[inline]
pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Inertial → ECEF after `t` seconds of Earth rotation at `omega` rad/s about +z (`c_ei`).
#[inline]
pub fn c_ei(omega: f64, t: f64) -> Matrix3<f64> {
    let (s, c) = (omega * t).sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// NED → ECEF at latitude `latitude_rad` and longitude `longitude_rad` (columns: north, east,
/// down in ECEF). The latitude is geodetic on the ellipsoid, geocentric on a sphere.
pub fn c_en(latitude_rad: f64, longitude_rad: f64) -> Matrix3<f64> {
    let (sin_lat, cos_lat) = latitude_rad.sin_cos();
    let (sin_lon, cos_lon) = longitude_rad.sin_cos();
    c_en_from_trig(sin_lat, cos_lat, sin_lon, cos_lon)
}

/// [`c_en`] from the sines and cosines of the latitude and longitude.
pub fn c_en_from_trig(sin_lat: f64, cos_lat: f64, sin_lon: f64, cos_lon: f64) -> Matrix3<f64> {
    Matrix3::new(
        -sin_lat * cos_lon,
        -sin_lon,
        -cos_lat * cos_lon,
        -sin_lat * sin_lon,
        cos_lon,
        -cos_lat * sin_lon,
        cos_lat,
        0.0,
        -sin_lat,
    )
}

/// NED → body for 3-2-1 Euler angles (φ, θ, ψ) (thesis A.14, L_BV).
pub fn c_bn_from_euler(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )
}

/// 3-2-1 Euler angles (φ, θ, ψ) of a NED → body matrix; θ in [−π/2, π/2], φ and ψ in [−π, π].
pub fn euler_from_c_bn(c_bn: &Matrix3<f64>) -> [f64; 3] {
    let theta = (-c_bn[(0, 2)]).clamp(-1.0, 1.0).asin();
    let phi = c_bn[(1, 2)].atan2(c_bn[(2, 2)]);
    let psi = c_bn[(0, 1)].atan2(c_bn[(0, 0)]);
    [phi, theta, psi]
}

/// Wind → body for angle of attack α and sideslip β (the velocity along wind x).
pub fn c_bw(alpha: f64, beta: f64) -> Matrix3<f64> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Matrix3::new(ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn euler_round_trip() {
        let c = c_bn_from_euler(0.3, -0.7, 2.5);
        let e = euler_from_c_bn(&c);
        assert!((e[0] - 0.3).abs() < 1e-14);
        assert!((e[1] + 0.7).abs() < 1e-14);
        assert!((e[2] - 2.5).abs() < 1e-14);
    }

    #[test]
    fn matrices_are_proper_rotations() {
        for m in [
            rot_x(0.4),
            c_ei(7.3e-5, 1e4),
            c_en(0.6, -2.0),
            c_bn_from_euler(0.1, 0.2, 0.3),
            c_bw(0.2, -0.1),
        ] {
            assert!((m * m.transpose() - Matrix3::identity()).norm() < 1e-14);
            assert!((m.determinant() - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn wind_axes_put_the_velocity_at_alpha_and_beta() {
        // Body-axis air velocity of a unit wind-x velocity: (cos α cos β, sin β, sin α cos β).
        let (a, b) = (0.2, -0.1);
        let v = c_bw(a, b) * Vector3::x();
        assert!((v.z.atan2(v.x) - a).abs() < 1e-15);
        assert!((v.y.asin() - b).abs() < 1e-15);
    }

    #[test]
    fn ned_down_points_to_the_centre_of_a_sphere() {
        // At latitude φ, longitude λ the down axis is −(cos φ cos λ, cos φ sin λ, sin φ).
        let (lat, lon) = (0.6_f64, -2.0_f64);
        let down = c_en(lat, lon) * Vector3::z();
        let r = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
        assert!((down + r).norm() < 1e-15);
    }
}
