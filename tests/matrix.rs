//! Matrices: layouts, validation, tolerance, the nearest rotation.

use rotations::matrix::{check_matrix, nearest_rotation_matrix};
use rotations::{MatrixLayout, MatrixOptions, Rotation};

const CLEAN: MatrixOptions = MatrixOptions {
    orthonormalize: true,
    tolerance: 0.0,
};

fn rz(angle: f64) -> [[f64; 3]; 3] {
    let (s, c) = angle.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

#[test]
fn layouts_are_transposes_of_each_other() {
    let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3]).unwrap();
    let rows = r.to_matrix_array(MatrixLayout::RowMajor);
    let columns = r.to_matrix_array(MatrixLayout::ColumnMajor);
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(rows[3 * i + j], columns[3 * j + i]);
        }
    }
    // three.js / gl-matrix store column-major: element 1 is m[1][0].
    assert_eq!(columns[1], r.to_matrix()[1][0]);
}

#[test]
fn a_matrix_acts_on_column_vectors() {
    let r = Rotation::from_matrix(&rz(std::f64::consts::FRAC_PI_2)).unwrap();
    let v = r.apply([1.0, 0.0, 0.0]).unwrap();
    assert!(
        v[0].abs() < 2.3e-16 && (v[1] - 1.0).abs() < 2.3e-16,
        "{v:?}"
    );
}

#[test]
fn tolerance_decides_what_is_accepted() {
    let mut m = rz(0.5);
    m[0][0] += 1e-9;
    assert!(Rotation::from_matrix(&m).is_ok()); // within the default 1e-6
    assert!(Rotation::from_matrix_with(
        &m,
        MatrixOptions {
            tolerance: 1e-12,
            orthonormalize: false
        }
    )
    .is_err());
    let r = Rotation::from_matrix_with(
        &m,
        MatrixOptions {
            tolerance: 1e-12,
            orthonormalize: true,
        },
    )
    .unwrap();
    assert!((r.to_axis_angle().angle - 0.5).abs() < 1e-9);
}

#[test]
fn drifted_matrices_within_tolerance_give_the_nearest_rotation() {
    // Both routes (Newton polar steps for small drift, the eigenvector for
    // large) agree with each other and with the exact projection.
    let exact = Rotation::from_rotation_vector([0.3, -0.2, 0.9]).unwrap();
    let mut m = exact.to_matrix();
    m[1][2] += 1e-7;
    m[2][0] -= 3e-8;
    let newton = Rotation::from_matrix(&m).unwrap();
    let mut far = m;
    far[0][1] += 0.5;
    let eigen = Rotation::from_matrix_with(&far, CLEAN).unwrap();
    let near_again = Rotation::from_matrix_with(&m, CLEAN).unwrap();
    assert_eq!(newton.to_quaternion(), near_again.to_quaternion());
    assert!(newton.angle_to(&exact) < 2e-7);
    assert!(eigen.angle_to(&exact) > 0.1);
    // The nearest rotation R maximises tr(Rᵀ M): RᵀM is symmetric.
    for (r, m) in [(newton, m), (eigen, far)] {
        let rm = r.to_matrix();
        let mut p = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                p[i][j] = (0..3).map(|k| rm[k][i] * m[k][j]).sum();
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (p[i][j] - p[j][i]).abs() < 1e-14,
                    "RᵀM not symmetric: {p:?}"
                );
            }
        }
    }
}

#[test]
fn nearest_rotation_matrix_cleans_a_drifted_matrix() {
    let mut m = rz(1.0);
    for row in m.iter_mut() {
        for v in row.iter_mut() {
            *v *= 1.001;
        }
    }
    let clean = nearest_rotation_matrix(&m).unwrap();
    assert!(check_matrix(&clean).unwrap().orthogonality_error < 1e-15);
    let r = Rotation::from_matrix(&clean).unwrap();
    assert!((r.to_axis_angle().angle - 1.0).abs() < 1e-15);
}

#[test]
fn half_turns_are_exact() {
    // 180° about (1, 1, 0)/√2: R = 2nnᵀ − I.
    let m = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];
    let a = Rotation::from_matrix(&m).unwrap().to_axis_angle();
    assert_eq!(a.angle, std::f64::consts::PI);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((a.axis[0] - h).abs() < 1e-16 && (a.axis[1] - h).abs() < 1e-16 && a.axis[2] == 0.0);
}

#[test]
fn check_matrix_measures() {
    let c = check_matrix(&[[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    assert_eq!((c.orthogonality_error, c.determinant), (3.0, 2.0));
}
