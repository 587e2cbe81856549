//! wasm-bindgen tests (headless Node) of names as codes
//! (`rotations::ffi::codes`): every sequence, format, quaternion order and
//! matrix layout name parses to a code whose meaning round-trips, and
//! `format_stride` agrees with the format.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch::Format;
use rotations::ffi::codes::{
    self, format_stride, parse_format, parse_layout, parse_order, parse_sequence,
};
use rotations::ffi::status::error_code;
use rotations::{AngleUnit, EulerSequence, MatrixLayout, QuaternionOrder};
use std::collections::BTreeSet;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn every_sequence_name_is_a_code_that_means_it() {
    let mut seen = BTreeSet::new();
    for sequence in EulerSequence::ALL {
        let name = sequence.to_string();
        let code = parse_sequence(&name);
        assert!((0..24).contains(&code), "{name}: {code}");
        assert_eq!(codes::sequence(code as u32), sequence, "{name}");
        assert_eq!(codes::sequence(code as u32).to_string(), name);
        assert_eq!(EulerSequence::parse(&name).unwrap(), sequence);
        assert!(seen.insert(code), "{name}: code {code} twice");
    }
    assert_eq!(seen.len(), 24);
    // A stray code is read modulo the table, never trapping.
    assert_eq!(codes::sequence(24), codes::sequence(0));
    assert_eq!(
        codes::sequence(u32::MAX),
        EulerSequence::ALL[u32::MAX as usize % 24]
    );
}

#[wasm_bindgen_test]
fn every_format_name_is_a_code_that_means_it_with_its_stride() {
    let mut seen = BTreeSet::new();
    let names = format_names();
    assert_eq!(names.len(), 30);
    for name in &names {
        let code = parse_format(name);
        assert!(code >= 0, "{name}: {:?}", kept());
        let format = Format::parse(name).unwrap();
        assert_eq!(codes::format(code as u32), format, "{name}");
        assert_eq!(format_stride(code as u32), format.stride(), "{name}");
        assert!(seen.insert(code), "{name}: code {code} twice");
    }
    let stride = |name: &str| format_stride(format_code(name));
    assert_eq!(
        [
            stride("quaternion"),
            stride("quaternion-wxyz"),
            stride("matrix"),
            stride("matrix-column-major"),
            stride("rotation-vector"),
            stride("axis-angle"),
            stride("euler-ZYX"),
            stride("euler-zyz"),
        ],
        [4, 4, 9, 9, 3, 4, 3, 3]
    );
    // The Euler format of a sequence and the sequence agree on its code.
    for sequence in EulerSequence::ALL {
        let format = codes::format(format_code(&format!("euler-{sequence}")));
        assert_eq!(format, Format::Euler(sequence));
    }
    // Stray codes stay in the table.
    for stray in [30, 1000, u32::MAX] {
        assert!([3, 4, 9].contains(&format_stride(stray)));
    }
}

#[wasm_bindgen_test]
fn orders_and_layouts() {
    assert_eq!(parse_order("xyzw"), 0);
    assert_eq!(parse_order("wxyz"), 1);
    assert_eq!(codes::order(0), QuaternionOrder::Xyzw);
    assert_eq!(codes::order(1), QuaternionOrder::Wxyz);
    assert_eq!(parse_layout("row-major"), 0);
    assert_eq!(parse_layout("column-major"), 1);
    assert_eq!(codes::layout(0), MatrixLayout::RowMajor);
    assert_eq!(codes::layout(1), MatrixLayout::ColumnMajor);
    assert_eq!(codes::unit(0), AngleUnit::Radians);
    assert_eq!(codes::unit(1), AngleUnit::Degrees);
    for (parse, bad) in [
        (parse_order as fn(&str) -> i32, "zyxw"),
        (parse_order, "XYZW"),
        (parse_order, ""),
        (parse_layout, "columns"),
        (parse_layout, "Row-Major"),
    ] {
        assert_eq!(parse(bad), -1, "{bad:?}");
        assert_eq!(error_code(), "unknown-option-value");
        assert!(!kept().range);
    }
    for bad in ["", "zyx ", "XYZW", "ZYY", "euler-ZYX"] {
        assert_eq!(parse_sequence(bad), -1, "{bad:?}");
        assert_eq!(error_code(), "unknown-sequence");
    }
    for bad in ["", "quat", "Quaternion", "euler-", "euler-zyy"] {
        assert_eq!(parse_format(bad), -1, "{bad:?}");
        assert!(["unknown-format", "unknown-sequence"].contains(&error_code().as_str()));
    }
}
