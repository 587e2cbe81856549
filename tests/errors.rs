//! Bad input: every error variant is triggered through the public API and
//! its message checked.

use rotations::batch::{
    compose_quaternions, convert, rotate_vectors, slerp_quaternions, ConvertOptions, Format,
};
use rotations::{
    Error, ErrorClass, EulerSequence, MatrixLayout, MatrixOptions, Quaternion, QuaternionOrder,
    Rotation,
};

fn q(w: f64, x: f64, y: f64, z: f64) -> Quaternion {
    Quaternion { w, x, y, z }
}

#[test]
fn non_finite_numbers_are_named() {
    let e = Rotation::from_quaternion(q(f64::NAN, 0.0, 0.0, 1.0)).unwrap_err();
    assert!(matches!(e, Error::NonFinite { .. }));
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "quaternion.w is NaN; every number must be finite"
    );

    let e = Rotation::from_euler(
        EulerSequence::parse("ZYX").unwrap(),
        [0.0, f64::INFINITY, 0.0],
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "angles[1] is Infinity; every number must be finite"
    );

    let e = Rotation::from_matrix(&[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, f64::NEG_INFINITY],
    ])
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "matrix[2][2] is -Infinity; every number must be finite"
    );

    let e = Rotation::from_axis_angle([1.0, 0.0, 0.0], f64::NAN).unwrap_err();
    assert_eq!(e.to_string(), "angle is NaN; every number must be finite");

    let e = Rotation::identity()
        .apply([0.0, f64::NAN, 0.0])
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "vector[1] is NaN; every number must be finite"
    );

    let e = Rotation::identity()
        .slerp(&Rotation::identity(), f64::NAN)
        .unwrap_err();
    assert_eq!(e.to_string(), "t is NaN; every number must be finite");
}

#[test]
fn zero_length_quaternions_and_axes_are_refused() {
    let e = Rotation::from_quaternion(q(0.0, 0.0, 0.0, 0.0)).unwrap_err();
    assert_eq!(
        e,
        Error::ZeroLength {
            argument: "quaternion"
        }
    );
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "quaternion has zero length; give a non-zero quaternion (it is normalised)"
    );
    let e = Rotation::from_axis_angle([0.0, 0.0, 0.0], 1.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "axis has zero length; give a non-zero axis (it is normalised)"
    );
}

#[test]
fn overflowing_results_are_refused() {
    let e = Rotation::from_rotation_vector([f64::MAX, f64::MAX, 0.0]).unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            argument: "rotation vector length"
        }
    );
    assert_eq!(e.class(), ErrorClass::Range);
    assert!(e
        .to_string()
        .starts_with("rotation vector length overflows a 64-bit float"));
    // 45° about z turns (M, M, 0) into (0, √2·M, 0), which is not representable.
    let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    let e = r.apply([f64::MAX, f64::MAX, 0.0]).unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            argument: "rotated vector"
        }
    );
}

#[test]
fn reflections_and_singular_matrices_are_not_rotations() {
    let reflection = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    let e = Rotation::from_matrix(&reflection).unwrap_err();
    assert_eq!(e, Error::BadDeterminant { determinant: -1.0 });
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "not a rotation: det = -1.000 (a reflection); rotations have det = +1"
    );
    // orthonormalize does not turn a reflection into a rotation
    let clean = MatrixOptions {
        orthonormalize: true,
        ..MatrixOptions::default()
    };
    assert!(matches!(
        Rotation::from_matrix_with(&reflection, clean),
        Err(Error::BadDeterminant { .. })
    ));
    let e = Rotation::from_matrix(&[[0.0; 3]; 3]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "not a rotation: det = 0.000 (singular); rotations have det = +1"
    );
}

#[test]
fn non_orthogonal_matrices_name_the_error_and_the_fix() {
    let m = [[1.0, 0.031, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let e = Rotation::from_matrix(&m).unwrap_err();
    assert!(matches!(e, Error::NotOrthogonal { tolerance, .. } if tolerance == 1e-6));
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation"
    );
}

#[test]
fn bad_tolerances_are_refused() {
    let m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for tolerance in [-1.0, f64::NAN, f64::INFINITY] {
        let e = Rotation::from_matrix_with(
            &m,
            MatrixOptions {
                tolerance,
                orthonormalize: false,
            },
        )
        .unwrap_err();
        assert!(matches!(e, Error::InvalidTolerance { .. }));
        assert_eq!(e.class(), ErrorClass::Range);
    }
    let e = Rotation::identity()
        .equals(&Rotation::identity(), -1.0)
        .unwrap_err();
    assert_eq!(e.to_string(), "tolerance is -1; give a finite number >= 0");
}

#[test]
fn unknown_sequences_say_why_and_what_to_use() {
    let cases = [
        ("ZYY", "an axis repeats in a row"),
        ("ZY", "it needs exactly three letters"),
        ("ZYXZ", "it needs exactly three letters"),
        (
            "ZyX",
            "it mixes upper case (intrinsic) and lower case (extrinsic)",
        ),
        ("ABC", "only x, y and z are axes"),
        ("", "it needs exactly three letters"),
    ];
    for (text, reason) in cases {
        let e = EulerSequence::parse(text).unwrap_err();
        assert_eq!(e.class(), ErrorClass::Type);
        assert_eq!(
            e.to_string(),
            format!(
                "unknown sequence {text:?} ({reason}); use three axes like \"ZYX\" (intrinsic) or \"zyx\" (extrinsic), no axis twice in a row"
            )
        );
    }
    assert!(matches!(
        Format::parse("euler-XXY"),
        Err(Error::UnknownSequence { .. })
    ));
}

#[test]
fn unknown_formats_list_the_known_ones() {
    let e = Format::parse("quat").unwrap_err();
    assert_eq!(
        e,
        Error::UnknownFormat {
            format: "quat".to_owned()
        }
    );
    assert_eq!(e.class(), ErrorClass::Type);
    assert!(e
        .to_string()
        .starts_with("unknown format \"quat\"; use \"quaternion\" (x,y,z,w), \"quaternion-wxyz\""));
    assert!(e
        .to_string()
        .contains("\"euler-<SEQ>\" such as \"euler-ZYX\""));
}

#[test]
fn unknown_options_list_the_allowed_values() {
    let e = QuaternionOrder::parse("zyxw").unwrap_err();
    assert_eq!(e.class(), ErrorClass::Type);
    assert_eq!(
        e.to_string(),
        "order \"zyxw\" is not known; use \"xyzw\" (the default) or \"wxyz\""
    );
    let e = MatrixLayout::parse("rows").unwrap_err();
    assert_eq!(
        e.to_string(),
        "layout \"rows\" is not known; use \"row-major\" (the default) or \"column-major\""
    );
}

#[test]
fn batch_lengths_are_checked() {
    let quaternion = Format::parse("quaternion").unwrap();
    let matrix = Format::parse("matrix").unwrap();
    let e = convert(
        &[0.0f64; 10],
        quaternion,
        matrix,
        &ConvertOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(
        e,
        Error::NotMultiple {
            stride: 4,
            actual: 10,
            ..
        }
    ));
    assert_eq!(e.class(), ErrorClass::Type);
    assert_eq!(
        e.to_string(),
        "input has 10 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)"
    );

    let e =
        compose_quaternions(&[0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], &[0.0; 12]).unwrap_err();
    assert!(matches!(
        e,
        Error::LengthMismatch {
            first_count: 2,
            second_count: 3,
            ..
        }
    ));
    assert_eq!(e.class(), ErrorClass::Type);
    assert_eq!(
        e.to_string(),
        "a has 2 elements but b has 3; give the same number, or exactly one to use for all"
    );

    let e = rotate_vectors(&[0.0f64, 0.0, 0.0, 1.0], &[0.0; 4]).unwrap_err();
    assert!(e
        .to_string()
        .starts_with("vectors has 4 numbers, not a multiple of 3"));

    let e = rotations::batch::convert_into(
        &[0.0f64, 0.0, 0.0, 1.0],
        quaternion,
        matrix,
        &ConvertOptions::default(),
        &mut [0.0; 4],
    )
    .unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            argument: "output",
            expected: 9,
            actual: 4
        }
    );
    assert_eq!(e.to_string(), "output needs 9 numbers, got 4");
    assert_eq!(e.class(), ErrorClass::Type);
    let e = Format::RotationVector
        .read(&[0.0; 2], &ConvertOptions::default())
        .unwrap_err();
    assert_eq!(e.to_string(), "rotation needs 3 numbers, got 2");
}

#[test]
fn batch_errors_name_the_element() {
    let quaternion = Format::parse("quaternion").unwrap();
    let input = [0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    let e = convert(
        &input,
        quaternion,
        Format::parse("matrix").unwrap(),
        &ConvertOptions::default(),
    )
    .unwrap_err();
    assert_eq!(
        e,
        Error::ZeroLength {
            argument: "quaternion"
        }
        .at_index(1)
    );
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)"
    );
    let e =
        slerp_quaternions(&[0.0f32, 0.0, 0.0, 1.0], &[f32::NAN, 0.0, 0.0, 1.0], 0.5).unwrap_err();
    assert_eq!(
        e.to_string(),
        "element 0: quaternion.x is NaN; every number must be finite"
    );
    let e = slerp_quaternions(
        &[0.0f32, 0.0, 0.0, 1.0],
        &[0.0, 0.0, 0.0, 1.0],
        f64::INFINITY,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "t is Infinity; every number must be finite");
}

#[test]
fn wrong_types_read_well() {
    // Raised by the JavaScript layer; the message is the core's.
    let e = Error::WrongType {
        argument: "quaternion".to_owned(),
        expected: "an object {w, x, y, z} or an array of 4 numbers",
        actual: "a string".to_owned(),
    };
    assert_eq!(e.class(), ErrorClass::Type);
    assert_eq!(
        e.to_string(),
        "quaternion must be an object {w, x, y, z} or an array of 4 numbers, got a string"
    );
}

#[test]
fn every_error_has_a_stable_code() {
    let cases: Vec<(Error, &str)> = vec![
        (
            Error::NonFinite {
                argument: "x".to_owned(),
                value: f64::NAN,
            },
            "non-finite",
        ),
        (Error::ZeroLength { argument: "axis" }, "zero-length"),
        (Error::Overflow { argument: "x" }, "overflow"),
        (
            Error::BadDeterminant { determinant: -1.0 },
            "not-a-rotation",
        ),
        (
            Error::NotOrthogonal {
                error: 1.0,
                tolerance: 1e-6,
            },
            "not-orthogonal",
        ),
        (Error::InvalidTolerance { value: -1.0 }, "invalid-tolerance"),
        (
            Error::UnknownSequence {
                sequence: "ZZY".to_owned(),
                reason: "r",
            },
            "unknown-sequence",
        ),
        (
            Error::UnknownFormat {
                format: "f".to_owned(),
            },
            "unknown-format",
        ),
        (
            Error::UnknownOption {
                option: "order",
                value: "v".to_owned(),
                allowed: "a",
            },
            "unknown-option-value",
        ),
        (
            Error::UnknownOptionName {
                name: "degree".to_owned(),
                known: "degrees",
            },
            "unknown-option",
        ),
        (
            Error::InapplicableOption {
                name: "order",
                reason: "r",
            },
            "inapplicable-option",
        ),
        (
            Error::WrongLength {
                argument: "q",
                expected: 4,
                actual: 3,
            },
            "wrong-length",
        ),
        (
            Error::NotMultiple {
                argument: "a",
                stride: 4,
                actual: 5,
                what: "w".to_owned(),
            },
            "wrong-length",
        ),
        (
            Error::LengthMismatch {
                first: "a",
                first_count: 1,
                second: "b",
                second_count: 2,
            },
            "length-mismatch",
        ),
        (
            Error::UnequalCounts {
                first: "times",
                first_count: 3,
                second: "rotations",
                second_count: 2,
            },
            "length-mismatch",
        ),
        (
            Error::WrongType {
                argument: "a".to_owned(),
                expected: "e",
                actual: "x".to_owned(),
            },
            "wrong-type",
        ),
        (Error::TooFewKeys { count: 1 }, "too-few-keys"),
        (
            Error::NotIncreasing {
                argument: "times",
                index: 1,
                value: 0.0,
                previous: 0.0,
            },
            "not-increasing",
        ),
        (
            Error::OutOfRange {
                argument: "t".to_owned(),
                value: 2.0,
                min: 0.0,
                max: 1.0,
            },
            "out-of-range",
        ),
        (
            Error::Empty {
                argument: "rotations",
                needs: "n",
            },
            "empty",
        ),
        (Error::Undefined { what: "w" }, "undefined"),
        (Error::Float32Overflow { argument: "result" }, "overflow"),
        (
            Error::Unreadable {
                argument: "vector[0]".to_owned(),
                message: "boom".to_owned(),
            },
            "unreadable",
        ),
        (
            Error::NotWholeNumber {
                argument: "count",
                value: 1.5,
            },
            "not-whole-number",
        ),
        (Error::OutOfMemory { bytes: 1 << 33 }, "out-of-memory"),
        // Issue 13 (samples).
        (Error::FarFromRotation { largest: 1e308 }, "not-orthogonal"),
        (
            Error::TooManyInfiniteWeights {
                first: 0,
                second: 2,
            },
            "too-many-infinite-weights",
        ),
        (Error::TooFewSamples { count: 1 }, "too-few-samples"),
    ];
    for (error, code) in cases {
        assert_eq!(error.code(), code, "{error}");
        assert_eq!(error.index(), None);
        let wrapped = error.clone().at_index(3);
        assert_eq!((wrapped.code(), wrapped.index()), (code, Some(3)));
        assert_eq!(wrapped.class(), error.class());
    }
}

#[test]
fn errors_of_the_js_layer_say_what_to_do() {
    use rotations::ErrorClass;
    let cases = [
        (
            Error::Float32Overflow { argument: "result" },
            "result is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array",
            ErrorClass::Range,
        ),
        (
            Error::Unreadable {
                argument: "vector[0]".to_owned(),
                message: "boom".to_owned(),
            },
            "vector[0] could not be read (it threw: boom); pass plain numbers",
            ErrorClass::Type,
        ),
        (
            Error::NotWholeNumber {
                argument: "count",
                value: 1.5,
            },
            "count is 1.5; give a whole number",
            ErrorClass::Range,
        ),
        (
            Error::OutOfMemory {
                bytes: 8_589_934_592,
            },
            "8589.9 MB could not be allocated; convert fewer rotations at a time",
            ErrorClass::Range,
        ),
    ];
    for (error, message, class) in cases {
        assert_eq!(error.to_string(), message);
        assert_eq!(error.class(), class, "{error}");
    }
}

#[test]
fn a_thrown_message_is_clipped_in_the_error() {
    let long = "x".repeat(10_000);
    let text = Error::Unreadable {
        argument: "q".to_owned(),
        message: long,
    }
    .to_string();
    assert!(text.len() < 200, "{} bytes: {text}", text.len());
    assert!(
        text.starts_with("q could not be read (it threw: xxx")
            && text.ends_with("x…); pass plain numbers"),
        "{text}"
    );
}

#[test]
fn operations_that_do_not_broadcast_do_not_offer_it() {
    use rotations::{KeyframeSlerp, RotationSpline};
    let r = Rotation::identity();
    let pairs = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let cases: Vec<(Error, &str)> = vec![
        (
            KeyframeSlerp::new(vec![0.0, 1.0, 2.0], vec![r, r]).unwrap_err(),
            "times has 3 elements but rotations has 2; give both the same number of elements",
        ),
        (
            KeyframeSlerp::new(vec![0.0, 1.0], vec![r]).unwrap_err(),
            "times has 2 elements but rotations has 1; give both the same number of elements",
        ),
        (
            RotationSpline::new(vec![0.0], vec![r, r]).unwrap_err(),
            "times has 1 element but rotations has 2; give both the same number of elements",
        ),
        (
            Rotation::mean(&[r, r], Some(&[1.0])).unwrap_err(),
            "weights has 1 element but rotations has 2; give both the same number of elements",
        ),
        (
            Rotation::mean(&[r], Some(&[1.0, 1.0])).unwrap_err(),
            "weights has 2 elements but rotations has 1; give both the same number of elements",
        ),
        (
            Rotation::align_vectors(&pairs[..1], &pairs, None).unwrap_err(),
            "a has 1 element but b has 2; give both the same number of elements",
        ),
        (
            Rotation::align_vectors(&pairs, &pairs, Some(&[1.0])).unwrap_err(),
            "weights has 1 element but a has 2; give both the same number of elements",
        ),
    ];
    for (e, message) in cases {
        assert!(matches!(e, Error::UnequalCounts { .. }), "{e:?}");
        assert_eq!(e.to_string(), message);
        assert_eq!(e.code(), "length-mismatch");
        assert_eq!(e.class(), ErrorClass::Type);
        assert!(!e.to_string().contains("exactly one"), "{e}");
    }
    // Where the message does offer one element for all, one element is taken.
    let two = [0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0];
    let one = [0.0f64, 0.0, 0.0, 1.0];
    assert_eq!(compose_quaternions(&two, &one).unwrap().len(), 8);
    assert_eq!(compose_quaternions(&one, &two).unwrap().len(), 8);
    assert_eq!(rotate_vectors(&one, &[0.0; 6]).unwrap().len(), 6);
    assert_eq!(rotate_vectors(&two, &[1.0, 0.0, 0.0]).unwrap().len(), 6);
    assert_eq!(slerp_quaternions(&one, &two, 0.5).unwrap().len(), 8);
    let e = rotate_vectors(&two, &[0.0; 9]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "quaternions has 2 elements but vectors has 3; give the same number, or exactly one to use for all"
    );
}

#[test]
fn counts_agree_with_their_nouns() {
    let quaternion = Format::parse("quaternion").unwrap();
    let matrix = Format::parse("matrix").unwrap();
    let e = convert(&[0.0f64], quaternion, matrix, &ConvertOptions::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "input has 1 number, not a multiple of 4 (format \"quaternion\" uses 4 per element)"
    );
    let e = convert(&[0.0f64; 2], quaternion, matrix, &ConvertOptions::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "input has 2 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)"
    );
    let e = compose_quaternions::<f64>(&[], &[0.0; 8]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "a has 0 elements but b has 2; give the same number, or exactly one to use for all"
    );
    let cases = [
        (
            Error::WrongLength {
                argument: "weight",
                expected: 1,
                actual: 0,
            },
            "weight needs 1 number, got 0",
        ),
        (
            Error::WrongLength {
                argument: "vector",
                expected: 3,
                actual: 1,
            },
            "vector needs 3 numbers, got 1",
        ),
        (
            Error::NotMultiple {
                argument: "vectors",
                stride: 3,
                actual: 1,
                what: "a vector (x,y,z)".to_owned(),
            },
            "vectors has 1 number, not a multiple of 3 (a vector (x,y,z) uses 3 per element)",
        ),
        (
            Error::LengthMismatch {
                first: "a",
                first_count: 1,
                second: "b",
                second_count: 2,
            },
            "a has 1 element but b has 2; give the same number, or exactly one to use for all",
        ),
        (
            Error::UnequalCounts {
                first: "times",
                first_count: 0,
                second: "rotations",
                second_count: 1,
            },
            "times has 0 elements but rotations has 1; give both the same number of elements",
        ),
        (
            Error::TooFewKeys { count: 0 },
            "0 keys are given; interpolation needs at least 2 keys",
        ),
        (
            Error::TooFewKeys { count: 1 },
            "1 key is given; interpolation needs at least 2 keys",
        ),
    ];
    for (error, message) in cases {
        assert_eq!(error.to_string(), message);
    }
}
