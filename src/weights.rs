//! Weights of averaging and fitting: finite, non-negative, not all zero.

use crate::error::{finite, Error};

/// Checks optional weights for `count` items and returns them (all 1.0
/// when absent) with their sum.
pub(crate) fn check_weights(
    weights: Option<&[f64]>,
    count: usize,
    items: &'static str,
) -> Result<(Vec<f64>, f64), Error> {
    let weights = match weights {
        None => vec![1.0; count],
        Some(w) => {
            if w.len() != count {
                return Err(Error::UnequalCounts {
                    first: "weights",
                    first_count: w.len(),
                    second: items,
                    second_count: count,
                });
            }
            for (i, value) in w.iter().enumerate() {
                finite(|| format!("weights[{i}]"), *value)?;
                if *value < 0.0 {
                    return Err(Error::OutOfRange {
                        argument: format!("weights[{i}]"),
                        value: *value,
                        min: 0.0,
                        max: f64::INFINITY,
                    });
                }
            }
            w.to_vec()
        }
    };
    // Sum scaled by the largest weight, so huge weights cannot overflow.
    let largest = weights.iter().fold(0.0_f64, |m, w| m.max(*w));
    if largest == 0.0 {
        return Err(Error::Undefined {
            what: "the weights are all zero; give at least one positive weight",
        });
    }
    let normalized: Vec<f64> = weights.iter().map(|w| w / largest).collect();
    let sum = normalized.iter().sum();
    Ok((normalized, sum))
}
