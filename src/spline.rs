//! A C² rotation spline through keyframes, like scipy's `RotationSpline`.
//!
//! # The construction
//!
//! Keys `R_0 … R_n` at strictly increasing times `t_0 … t_n`. On segment
//! `i` (length `Δ_i`) the rotation is `R(t) = R_i · exp(θ_i(τ))`,
//! `τ = t − t_i`, where `θ_i` is a cubic rotation vector with `θ_i(0) = 0` and
//! `θ_i(Δ_i) = ρ_i = log(R_i⁻¹ R_{i+1})` (the shortest way; `|ρ_i| ≤ π`, and
//! for keys exactly 180° apart the axis is the canonical one of
//! [`Rotation::to_rotation_vector`]).
//!
//! With `J(θ)` the right Jacobian of SO(3), the body angular velocity is
//! `ω = J(θ) θ̇` and the body angular acceleration is
//! `α = J(θ) θ̈ + N(θ, θ̇)` where `N(θ, v) = (dJ/dε)(θ + ε v)·v`. The
//! unknowns are the body angular velocities `ω_k` at the keys; each cubic is
//! the Hermite cubic with `θ̇_i(0) = ω_i` and `θ̇_i(Δ_i) = J(ρ_i)⁻¹ ω_{i+1}`,
//! so the angular velocity is continuous. Requiring the angular acceleration
//! to be continuous at the inner keys, and zero at both ends (a natural
//! spline), gives for each key `k` (with `J_i = J(ρ_i)`, `N_i` the end-of-
//! segment nonlinear term):
//!
//! ```text
//! k = 0:      (4/Δ₀) ω₀ + (2/Δ₀) J₀⁻¹ ω₁                                  = 6 ρ₀/Δ₀²
//! 0 < k < n:  (2/Δ_{k−1}) J_{k−1} ω_{k−1} + (4/Δ_{k−1} + 4/Δ_k) ω_k
//!                                         + (2/Δ_k) J_k⁻¹ ω_{k+1}       = 6 ρ_{k−1}/Δ_{k−1}² + 6 ρ_k/Δ_k² − N_{k−1}
//! k = n:      (2/Δ_{n−1}) J_{n−1} ω_{n−1} + (4/Δ_{n−1}) ω_n               = 6 ρ_{n−1}/Δ_{n−1}² − N_{n−1}
//! ```
//!
//! a block-tridiagonal system, solved by block elimination; the nonlinear
//! terms are iterated to a fixed point (to rounding, at most 100 rounds).
//! Times are scaled internally by a power of two, so any time unit works.

use glam::{DMat3, DVec3};

use crate::error::Error;
use crate::interpolate::{check_keys, segment};
use crate::rotation::Rotation;

/// The coefficients of a function of θ = |θ| with a removable singularity at
/// 0: its Taylor series below 0.25, its closed form above.
fn series_or(theta: f64, series: impl Fn(f64) -> f64, closed: impl Fn(f64) -> f64) -> f64 {
    if theta < 0.25 {
        series(theta * theta)
    } else {
        closed(theta)
    }
}

/// `Σ_{k≥0} sign^k · coefficient(k) · x^k` for `x = θ²`, terms to k = 10.
fn power_series(x: f64, coefficient: impl Fn(u32) -> f64) -> f64 {
    let mut sum = 0.0;
    let mut power = 1.0;
    for k in 0..=10 {
        sum += coefficient(k) * power;
        power *= x;
    }
    sum
}

fn factorial(n: u32) -> f64 {
    (1..=n).map(f64::from).product()
}

fn one_minus_cos(theta: f64) -> f64 {
    let s = (0.5 * theta).sin();
    2.0 * s * s
}

/// `(1 − cos θ)/θ²`.
fn a(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, |k| (-1f64).powi(k as i32) / factorial(2 * k + 2)),
        |t| one_minus_cos(t) / (t * t),
    )
}

/// `(θ − sin θ)/θ³`.
fn b(theta: f64) -> f64 {
    series_or(
        theta,
        |x| power_series(x, |k| (-1f64).powi(k as i32) / factorial(2 * k + 3)),
        |t| (t - t.sin()) / (t * t * t),
    )
}

/// `(1 − (θ/2)·cot(θ/2))/θ²`.
fn c(theta: f64) -> f64 {
    series_or(
        theta,
        |x| {
            1.0 / 12.0
                + x * (1.0 / 720.0
                    + x * (1.0 / 30240.0
                        + x * (1.0 / 1209600.0
                            + x * (1.0 / 47900160.0 + x * 691.0 / 1307674368000.0))))
        },
        |t| (1.0 - 0.5 * t / (0.5 * t).tan()) / (t * t),
    )
}

/// `a'(θ)/θ`.
fn a_prime_over_theta(theta: f64) -> f64 {
    series_or(
        theta,
        |x| {
            power_series(x, |k| {
                let k = k + 1;
                (-1f64).powi(k as i32) * f64::from(2 * k) / factorial(2 * k + 2)
            })
        },
        |t| t.sin() / (t * t * t) - 2.0 * one_minus_cos(t) / (t * t * t * t),
    )
}

/// `b'(θ)/θ`.
fn b_prime_over_theta(theta: f64) -> f64 {
    series_or(
        theta,
        |x| {
            power_series(x, |k| {
                let k = k + 1;
                (-1f64).powi(k as i32) * f64::from(2 * k) / factorial(2 * k + 3)
            })
        },
        |t| one_minus_cos(t) / (t * t * t * t) - 3.0 * (t - t.sin()) / (t * t * t * t * t),
    )
}

/// `J(θ) v`: the right Jacobian of SO(3) applied to `v`.
fn jacobian(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    v - tv * a(n) + theta.cross(tv) * b(n)
}

/// `J(θ)⁻¹ v`.
fn jacobian_inverse(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    v + tv * 0.5 + theta.cross(tv) * c(n)
}

/// `(d/dε) J(θ + ε v) · v`, the part of the angular acceleration that is
/// quadratic in the rate.
fn jacobian_rate_term(theta: DVec3, v: DVec3) -> DVec3 {
    let n = theta.length();
    let tv = theta.cross(v);
    (tv * -a_prime_over_theta(n) + theta.cross(tv) * b_prime_over_theta(n)) * theta.dot(v)
        + v.cross(tv) * b(n)
}

/// A linear map given by how it acts on vectors, as a matrix.
fn matrix_of(map: impl Fn(DVec3) -> DVec3) -> DMat3 {
    DMat3::from_cols(map(DVec3::X), map(DVec3::Y), map(DVec3::Z))
}

/// `(later − earlier) / scale` without overflow for times near ±f64::MAX
/// (`scale` is a power of two, so the division is exact).
fn scaled_difference(later: f64, earlier: f64, scale: f64) -> f64 {
    let d = later - earlier;
    if d.is_finite() {
        d / scale
    } else {
        (later * 0.5 - earlier * 0.5) / (scale * 0.5)
    }
}

/// Rounds of the nonlinear fixed-point iteration at most.
const MAX_ROUNDS: usize = 100;

/// A C² rotation spline through keyframes: continuous angular velocity and
/// acceleration, zero angular acceleration at both ends (natural). See the
/// [module documentation](self) for the construction.
///
/// ```
/// use rotations::{Rotation, RotationSpline};
/// let keys = vec![
///     Rotation::identity(),
///     Rotation::from_rotation_vector([0.0, 0.0, 1.0])?,
///     Rotation::from_rotation_vector([0.5, 0.0, 1.0])?,
/// ];
/// let spline = RotationSpline::new(vec![0.0, 1.0, 3.0], keys.clone())?;
/// assert!(spline.at(1.0)?.angle_to(&keys[1]) < 1e-15);
/// let w = spline.angular_velocity(0.5)?; // rad per time unit, world frame
/// assert!(w[2] > 0.5);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RotationSpline {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
    /// Times are divided by this power of two inside.
    scale: f64,
    /// Per segment: θ(τ) = c1 τ + c2 τ² + c3 τ³ (τ in scaled time).
    coefficients: Vec<[DVec3; 3]>,
}

impl RotationSpline {
    /// Builds the spline. Needs at least two keys, finite strictly
    /// increasing times and one rotation per time.
    pub fn new(times: Vec<f64>, rotations: Vec<Rotation>) -> Result<RotationSpline, Error> {
        check_keys(&times, &rotations)?;
        let n = times.len() - 1;
        let span = (times[n] * 0.5 - times[0] * 0.5) * 2.0;
        let scale = if span.is_finite() && span > 0.0 {
            2f64.powi(span.log2().round() as i32)
        } else {
            2f64.powi(1023)
        };
        let dt: Vec<f64> = (0..n)
            .map(|i| scaled_difference(times[i + 1], times[i], scale))
            .collect();
        if dt.iter().any(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(Error::Overflow {
                argument: "key time difference",
            });
        }
        let rho: Vec<DVec3> = (0..n)
            .map(|i| {
                DVec3::from_array(
                    rotations[i]
                        .difference(&rotations[i + 1])
                        .to_rotation_vector(),
                )
            })
            .collect();
        let jac: Vec<DMat3> = rho.iter().map(|r| matrix_of(|v| jacobian(*r, v))).collect();
        let jac_inv: Vec<DMat3> = rho
            .iter()
            .map(|r| matrix_of(|v| jacobian_inverse(*r, v)))
            .collect();

        let mut omega = vec![DVec3::ZERO; n + 1];
        let mut nonlinear = vec![DVec3::ZERO; n];
        for _ in 0..MAX_ROUNDS {
            let next = solve_rates(&dt, &rho, &jac, &jac_inv, &nonlinear);
            let change = next
                .iter()
                .zip(&omega)
                .map(|(a, b)| (*a - *b).length())
                .fold(0.0, f64::max);
            let size = next.iter().map(|w| w.length()).fold(0.0, f64::max);
            omega = next;
            for i in 0..n {
                nonlinear[i] = jacobian_rate_term(rho[i], jac_inv[i] * omega[i + 1]);
            }
            if change <= 4.0 * f64::EPSILON * size {
                break;
            }
        }
        let coefficients: Vec<[DVec3; 3]> = (0..n)
            .map(|i| {
                let d = dt[i];
                let end_rate = jac_inv[i] * omega[i + 1];
                let a = rho[i] - omega[i] * d;
                let b = end_rate - omega[i];
                [
                    omega[i],
                    (a * (3.0 / d) - b) / d,
                    (b - a * (2.0 / d)) / (d * d),
                ]
            })
            .collect();
        if coefficients.iter().flatten().any(|c| !c.is_finite()) {
            return Err(Error::Overflow {
                argument: "spline coefficients (key times too close together)",
            });
        }
        Ok(RotationSpline {
            times,
            rotations,
            scale,
            coefficients,
        })
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Segment, scaled local time, θ, θ̇ and θ̈ at time `t`.
    fn local(&self, t: f64) -> Result<(usize, DVec3, DVec3, DVec3), Error> {
        let i = segment(&self.times, t)?;
        let tau = scaled_difference(t, self.times[i], self.scale);
        let [c1, c2, c3] = self.coefficients[i];
        let theta = ((c3 * tau + c2) * tau + c1) * tau;
        let rate = (c3 * (3.0 * tau) + c2 * 2.0) * tau + c1;
        let acceleration = c3 * (6.0 * tau) + c2 * 2.0;
        Ok((i, theta, rate, acceleration))
    }

    fn rotation_at(&self, i: usize, theta: DVec3) -> Result<Rotation, Error> {
        Ok(self.rotations[i].compose(&Rotation::from_rotation_vector(theta.to_array())?))
    }

    /// The rotation at time `t` (within the key times; outside is an error).
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        let (i, theta, _, _) = self.local(t)?;
        self.rotation_at(i, theta)
    }

    /// The angular velocity at time `t` in the world frame (`Ṙ Rᵀ = [ω]×`),
    /// in radians per unit of time.
    pub fn angular_velocity(&self, t: f64) -> Result<[f64; 3], Error> {
        let (i, theta, rate, _) = self.local(t)?;
        let body = jacobian(theta, rate) / self.scale;
        self.rotation_at(i, theta)?.apply(body.to_array())
    }

    /// The angular acceleration at time `t` in the world frame, in radians per
    /// unit of time squared.
    pub fn angular_acceleration(&self, t: f64) -> Result<[f64; 3], Error> {
        let (i, theta, rate, acceleration) = self.local(t)?;
        let body = (jacobian(theta, acceleration) + jacobian_rate_term(theta, rate))
            / (self.scale * self.scale);
        self.rotation_at(i, theta)?.apply(body.to_array())
    }
}

/// Solves the block-tridiagonal system of the module documentation for the
/// body angular velocities at the keys (block Thomas elimination; the
/// diagonal blocks dominate, so no pivoting is needed).
fn solve_rates(
    dt: &[f64],
    rho: &[DVec3],
    jac: &[DMat3],
    jac_inv: &[DMat3],
    nonlinear: &[DVec3],
) -> Vec<DVec3> {
    let n = dt.len();
    let identity = DMat3::IDENTITY;
    let lower = |k: usize| jac[k - 1] * (2.0 / dt[k - 1]);
    let upper = |k: usize| jac_inv[k] * (2.0 / dt[k]);
    let diagonal = |k: usize| {
        let left = if k > 0 { 4.0 / dt[k - 1] } else { 0.0 };
        let right = if k < n { 4.0 / dt[k] } else { 0.0 };
        identity * (left + right)
    };
    let rhs = |k: usize| {
        let mut r = DVec3::ZERO;
        if k > 0 {
            r += rho[k - 1] * (6.0 / (dt[k - 1] * dt[k - 1])) - nonlinear[k - 1];
        }
        if k < n {
            r += rho[k] * (6.0 / (dt[k] * dt[k]));
        }
        r
    };
    let mut d = Vec::with_capacity(n + 1);
    let mut r = Vec::with_capacity(n + 1);
    d.push(diagonal(0));
    r.push(rhs(0));
    for k in 1..=n {
        let m = lower(k) * d[k - 1].inverse();
        d.push(diagonal(k) - m * upper(k - 1));
        r.push(rhs(k) - m * r[k - 1]);
    }
    let mut omega = vec![DVec3::ZERO; n + 1];
    omega[n] = d[n].inverse() * r[n];
    for k in (0..n).rev() {
        omega[k] = d[k].inverse() * (r[k] - upper(k) * omega[k + 1]);
    }
    omega
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        for f in [a, b, c, a_prime_over_theta, b_prime_over_theta] {
            let below = f(0.25 - 1e-12);
            let above = f(0.25 + 1e-12);
            assert!(
                (below - above).abs() < 1e-13 * below.abs().max(1.0),
                "{below} vs {above}"
            );
        }
        assert!((a(1e-9) - 0.5).abs() < 1e-17);
        assert!((b(0.0) - 1.0 / 6.0).abs() < 1e-17);
        assert!((c(0.0) - 1.0 / 12.0).abs() < 1e-17);
        assert!(
            (c(std::f64::consts::PI) - 1.0 / (std::f64::consts::PI * std::f64::consts::PI)).abs()
                < 1e-16
        );
    }

    #[test]
    fn the_inverse_jacobian_inverts() {
        let theta = DVec3::new(0.7, -1.9, 0.4);
        let v = DVec3::new(0.3, 0.2, -0.5);
        assert!((jacobian(theta, jacobian_inverse(theta, v)) - v).length() < 1e-15);
    }
}

#[cfg(test)]
mod continuity_tests {
    use super::*;

    fn keys() -> (Vec<f64>, Vec<Rotation>) {
        let times = vec![0.0, 0.7, 1.5, 3.0, 3.2];
        let rotations = [
            [0.0, 0.0, 0.0],
            [0.3, 1.2, -0.4],
            [2.0, -0.5, 1.0],
            [-1.0, 2.5, 0.3],
            [-1.1, 2.4, 0.5],
        ]
        .iter()
        .map(|v| Rotation::from_rotation_vector(*v).unwrap())
        .collect();
        (times, rotations)
    }

    /// Body angular velocity and acceleration at the end of segment i (τ = Δ_i).
    fn end_of_segment(s: &RotationSpline, i: usize) -> (DVec3, DVec3) {
        let d = scaled_difference(s.times[i + 1], s.times[i], s.scale);
        let [c1, c2, c3] = s.coefficients[i];
        let theta = ((c3 * d + c2) * d + c1) * d;
        let rate = (c3 * (3.0 * d) + c2 * 2.0) * d + c1;
        let acc = c3 * (6.0 * d) + c2 * 2.0;
        (
            jacobian(theta, rate),
            jacobian(theta, acc) + jacobian_rate_term(theta, rate),
        )
    }

    #[test]
    fn velocity_and_acceleration_are_continuous_at_inner_keys_and_acceleration_is_zero_at_the_ends()
    {
        let (times, rotations) = keys();
        let s = RotationSpline::new(times, rotations).unwrap();
        for i in 0..s.coefficients.len() - 1 {
            let (w_end, a_end) = end_of_segment(&s, i);
            let [c1, c2, _] = s.coefficients[i + 1];
            assert!(
                (w_end - c1).length() < 1e-13,
                "ω jumps at key {}: {w_end} vs {c1}",
                i + 1
            );
            assert!(
                (a_end - c2 * 2.0).length() < 1e-12,
                "α jumps at key {}: {a_end} vs {}",
                i + 1,
                c2 * 2.0
            );
        }
        assert!(s.coefficients[0][1].length() < 1e-13);
        let (_, a_last) = end_of_segment(&s, s.coefficients.len() - 1);
        assert!(a_last.length() < 1e-12, "{a_last}");
    }
}
