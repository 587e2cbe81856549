//! Euclidean norms that neither overflow nor underflow.

/// Sums of squares inside this range are computed directly; outside it the
/// vector is scaled by its largest component first.
const SAFE_MIN: f64 = 1e-290;
const SAFE_MAX: f64 = 1e290;

fn sum_of_squares(values: &[f64]) -> f64 {
    values.iter().map(|v| v * v).sum()
}

/// A power of two that brings the sum of squares `s` of a finite, non-zero
/// vector into the safe range (scaling by it is exact).
fn safe_scale(s: f64) -> f64 {
    if s <= SAFE_MIN {
        2f64.powi(600)
    } else {
        2f64.powi(-600)
    }
}

/// `|values|`, exact to about one ulp for every finite input. Returns
/// infinity only when the true norm exceeds `f64::MAX`.
pub(crate) fn norm(values: &[f64]) -> f64 {
    let s = sum_of_squares(values);
    if s > SAFE_MIN && s < SAFE_MAX {
        return s.sqrt();
    }
    if values.iter().all(|v| *v == 0.0) {
        return 0.0;
    }
    let scale = safe_scale(s);
    let scaled: f64 = values.iter().map(|v| (v * scale) * (v * scale)).sum();
    scaled.sqrt() / scale
}

/// `values / |values|` when the sum of squares needs no rescaling (the
/// common case), else `None`; `None` also for NaN or infinite components, so
/// it doubles as the fast validity check of the batch kernels. One division
/// and a multiply per component: within an ulp of dividing each component.
#[inline]
pub(crate) fn normalize_plain<const N: usize>(values: [f64; N]) -> Option<[f64; N]> {
    let s = sum_of_squares(&values);
    if s > SAFE_MIN && s < SAFE_MAX {
        let inverse = 1.0 / s.sqrt();
        Some(values.map(|v| v * inverse))
    } else {
        None
    }
}

/// `values / |values|`, or `None` when every component is zero.
/// Inputs must be finite.
pub(crate) fn normalize<const N: usize>(values: [f64; N]) -> Option<[f64; N]> {
    if let Some(unit) = normalize_plain(values) {
        return Some(unit);
    }
    if values.iter().all(|v| *v == 0.0) {
        return None;
    }
    let scale = safe_scale(sum_of_squares(&values));
    let scaled = values.map(|v| v * scale);
    let n = sum_of_squares(&scaled).sqrt();
    Some(scaled.map(|v| v / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_survives_extreme_magnitudes() {
        let (big, small) = (2f64.powi(700), 2f64.powi(-700));
        assert_eq!(norm(&[3.0 * big, 4.0 * big, 0.0]), 5.0 * big);
        assert_eq!(norm(&[3.0 * small, 4.0 * small, 0.0]), 5.0 * small);
        assert_eq!(norm(&[f64::MAX, 0.0, 0.0]), f64::MAX);
        assert!(norm(&[f64::MAX, f64::MAX, 0.0]).is_infinite());
        assert_eq!(norm(&[0.0, 0.0, 0.0]), 0.0);
        let tiny = f64::from_bits(1); // the smallest subnormal
        assert_eq!(norm(&[tiny, 0.0, 0.0]), tiny);
    }

    #[test]
    fn normalize_extremes() {
        assert_eq!(
            normalize([0.0, 1e300, 0.0, 0.0]),
            Some([0.0, 1.0, 0.0, 0.0])
        );
        let tiny = f64::from_bits(3);
        assert_eq!(normalize([tiny, 0.0, 0.0, 0.0]), Some([1.0, 0.0, 0.0, 0.0]));
        assert_eq!(normalize([0.0; 4]), None);
    }
}
