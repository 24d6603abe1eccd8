//! Shape-preserving nose recession of a sphere-capped cone.
//!
//! Geometry (axial coordinate x from the apex of the sharp cone, radius r, cone half-angle θ_c,
//! s = sin θ_c, c = cos θ_c). A sphere of radius r_n tangent to the cone r = x tan θ_c has
//!
//! * its centre on the axis at x_c = r_n/s,
//! * the nose tip at x_tip = x_c − r_n = r_n (1/s − 1) (the tip recession from the sharp apex),
//! * the tangency ring at x_t = r_n c²/s, of radius r_t = r_n c,
//! * a cap of height h = x_t − x_tip = r_n (1 − s).
//!
//! The blunted body of radius r_n is the union of the balls of radius r_n inside the cone, so the
//! body of a larger r_n lies inside that of a smaller one: growing r_n removes material only, the
//! cap stays tangent, and the tip recedes. The material removed relative to the sharp cone is the
//! cone volume up to the tangency plane minus the spherical cap:
//!
//! V(r_n) = (π/3) r_t² x_t − (π/3) h² (3 r_n − h)
//!        = (π/3) r_n³ [c⁴/s − (1 − s)² (2 + s)]  =  K(θ_c) r_n³,
//!
//! hence dV/dr_n = 3 K r_n², ṙ_n = ṁ / (ρ_nose · 3 K r_n²), and the mass removed between two
//! radii is ρ_nose K (r₂³ − r₁³). Valid while the tangency ring stays on the conical part of the
//! body (x_t below the cone–cylinder shoulder).

use core::f64::consts::PI;

/// K(θ_c) = (π/3) [cos⁴θ_c / sin θ_c − (1 − sin θ_c)² (2 + sin θ_c)] so that V = K r_n³
/// (≈ 4.118 for θ_c = 10°). 0 for θ_c outside (0, π/2).
pub fn nose_volume_coefficient(cone_half_angle_rad: f64) -> f64 {
    if !(cone_half_angle_rad > 0.0 && cone_half_angle_rad < core::f64::consts::FRAC_PI_2) {
        return 0.0;
    }
    let (s, c) = cone_half_angle_rad.sin_cos();
    let c2 = c * c;
    let one_minus_s = 1.0 - s;
    (PI / 3.0) * (c2 * c2 / s - one_minus_s * one_minus_s * (2.0 + s))
}

/// Volume removed from the sharp cone by blunting it to nose radius r_n, m³: K(θ_c) r_n³.
pub fn nose_volume_removed_m3(nose_radius_m: f64, cone_half_angle_rad: f64) -> f64 {
    let r = nose_radius_m.max(0.0);
    nose_volume_coefficient(cone_half_angle_rad) * r * r * r
}

/// dV/dr_n = 3 K(θ_c) r_n², m².
pub fn nose_volume_derivative_m2(nose_radius_m: f64, cone_half_angle_rad: f64) -> f64 {
    let r = nose_radius_m.max(0.0);
    3.0 * nose_volume_coefficient(cone_half_angle_rad) * r * r
}

/// Rate of growth of the nose radius, m/s: ṙ_n = ṁ / (ρ_nose dV/dr_n).
///
/// `mass_loss_rate_kg_s` ≥ 0 is the total ablation rate of the tip. Returns 0 when
/// r_n ≤ 0 (a sharp cone has no finite rate), ρ_nose ≤ 0 or θ_c is outside (0, π/2).
pub fn nose_radius_rate_m_s(
    mass_loss_rate_kg_s: f64,
    nose_density_kg_m3: f64,
    nose_radius_m: f64,
    cone_half_angle_rad: f64,
) -> f64 {
    let d = nose_density_kg_m3 * nose_volume_derivative_m2(nose_radius_m, cone_half_angle_rad);
    if d > 0.0 && d.is_finite() {
        mass_loss_rate_kg_s.max(0.0) / d
    } else {
        0.0
    }
}

/// Distance of the nose tip behind the apex of the sharp cone, m: Δs = r_n (1/sin θ_c − 1).
/// The tip of a body blunted from r₁ to r₂ moves aft by Δs(r₂) − Δs(r₁) (the body length
/// shrinks by that much); 0 for θ_c outside (0, π/2).
pub fn tip_recession_m(nose_radius_m: f64, cone_half_angle_rad: f64) -> f64 {
    if !(cone_half_angle_rad > 0.0 && cone_half_angle_rad < core::f64::consts::FRAC_PI_2) {
        return 0.0;
    }
    nose_radius_m.max(0.0) * (1.0 / cone_half_angle_rad.sin() - 1.0)
}

/// Nose radius after removing `mass_removed_kg` from a nose of radius r₁ (exact inverse of the
/// volume law): r₂ = ∛(r₁³ + Δm/(ρ_nose K)). Returns r₁ for non-positive Δm, ρ_nose or K.
/// Integrating the ablated mass and mapping it through this keeps mass and radius exactly
/// consistent.
pub fn nose_radius_after_mass_loss_m(
    nose_radius_m: f64,
    mass_removed_kg: f64,
    nose_density_kg_m3: f64,
    cone_half_angle_rad: f64,
) -> f64 {
    let k = nose_volume_coefficient(cone_half_angle_rad);
    let r1 = nose_radius_m.max(0.0);
    if mass_removed_kg > 0.0 && nose_density_kg_m3 > 0.0 && k > 0.0 {
        (r1 * r1 * r1 + mass_removed_kg / (nose_density_kg_m3 * k)).cbrt()
    } else {
        r1
    }
}
