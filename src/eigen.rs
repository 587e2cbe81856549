//! The dominant eigenvector of a symmetric 4×4 matrix (cyclic Jacobi).
//!
//! Shared by the nearest-rotation projection, the rotation mean and vector
//! alignment, which are all Davenport q-method problems.

/// The eigenvector of the largest eigenvalue of the symmetric matrix `a`,
/// unit length. Jacobi rotations converge quadratically and keep full
/// accuracy; a fixed sweep limit keeps the loop bounded for any input.
pub(crate) fn dominant_eigenvector(a: &[[f64; 4]; 4]) -> [f64; 4] {
    let mut a = *a;
    let mut v = [[0.0; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..32 {
        let off: f64 = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum();
        let diagonal: f64 = (0..4).map(|i| a[i][i] * a[i][i]).sum();
        if off == 0.0 || off <= diagonal * 1e-40 || !off.is_finite() {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                let apq = a[p][q];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (rp, rq) = (row[p], row[q]);
                    row[p] = c * rp - s * rq;
                    row[q] = s * rp + c * rq;
                }
                let (row_p, row_q) = (a[p], a[q]);
                for r in 0..4 {
                    a[p][r] = c * row_p[r] - s * row_q[r];
                    a[q][r] = s * row_p[r] + c * row_q[r];
                }
                for row in v.iter_mut() {
                    let (rp, rq) = (row[p], row[q]);
                    row[p] = c * rp - s * rq;
                    row[q] = s * rp + c * rq;
                }
            }
        }
    }
    let best = (0..4).fold(0, |best, i| if a[i][i] > a[best][best] { i } else { best });
    [v[0][best], v[1][best], v[2][best], v[3][best]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_largest_eigenvalue_of_a_diagonal_matrix() {
        let a = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 5.0, 0.0, 0.0],
            [0.0, 0.0, -7.0, 0.0],
            [0.0, 0.0, 0.0, 2.0],
        ];
        assert_eq!(dominant_eigenvector(&a).map(f64::abs), [0.0, 1.0, 0.0, 0.0]);
    }

    #[test]
    fn finds_a_rank_one_direction() {
        // a = u uᵀ with u = (1, 2, 3, 4)/|u|.
        let u = [1.0, 2.0, 3.0, 4.0].map(|x: f64| x / 30f64.sqrt());
        let mut a = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] = u[i] * u[j];
            }
        }
        let v = dominant_eigenvector(&a);
        let dot: f64 = (0..4).map(|i| u[i] * v[i]).sum();
        assert!((dot.abs() - 1.0).abs() < 1e-15, "dot {dot}");
    }
}
