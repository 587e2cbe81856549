//! The name parsers (`EulerSequence::parse`, `batch::Format::parse`,
//! `QuaternionOrder::parse`, `MatrixLayout::parse`) against an oracle of the
//! accepted names, and the numbers error messages print.

use rotations::batch::Format;
use rotations::{Error, EulerSequence, MatrixLayout, QuaternionOrder};

use crate::Input;

/// Every accepted format name (the last entry, "euler-", takes a sequence after it).
const NAMES: [&str; 19] = [
    "quaternion",
    "quaternion-xyzw",
    "quaternion-wxyz",
    "matrix",
    "matrix-row-major",
    "matrix-column-major",
    "rotation-vector",
    "axis-angle",
    "modified-rodrigues",
    "rodrigues",
    "matrix4",
    "matrix4-row-major",
    "matrix4-column-major",
    "dual-quaternion",
    "dual-quaternion-xyzw",
    "dual-quaternion-wxyz",
    "exp-coords",
    "translation-quaternion",
    "euler-",
];

/// The oracle of Euler sequence names: three of x, y, z, one case, no axis twice in a row.
fn is_sequence(text: &str) -> bool {
    let chars: Vec<char> = text.chars().collect();
    if chars.len() != 3 || !chars.iter().all(|c| "xyzXYZ".contains(*c)) {
        return false;
    }
    let upper = chars.iter().all(|c| c.is_ascii_uppercase());
    let lower = chars.iter().all(|c| c.is_ascii_lowercase());
    let l: Vec<char> = chars.iter().map(|c| c.to_ascii_lowercase()).collect();
    (upper || lower) && l[0] != l[1] && l[1] != l[2]
}

fn is_format(text: &str) -> bool {
    NAMES[..NAMES.len() - 1].contains(&text) || text.strip_prefix("euler-").is_some_and(is_sequence)
}

/// Builds a string from the input: raw, after a known prefix, or a known name edited.
fn text(input: &mut Input) -> String {
    let mode = input.byte();
    let raw = String::from_utf8_lossy(input.rest()).into_owned();
    let name = NAMES[mode as usize / 8 % NAMES.len()];
    let sequence = EulerSequence::ALL[mode as usize % 24].to_string();
    match mode % 6 {
        0 => raw,
        1 => format!("euler-{raw}"),
        2 => format!("{name}{raw}"),
        3 => format!("euler-{sequence}{raw}"),
        4 => {
            // A known name with one character replaced.
            let mut chars: Vec<char> = format!("{name}{sequence}").chars().collect();
            let at = raw.len() % chars.len();
            chars[at] = raw.chars().next().unwrap_or('\0');
            chars.into_iter().collect()
        }
        _ => raw.to_ascii_uppercase(),
    }
}

fn check_message(e: &Error, text: &str) {
    crate::check::check_error(e);
    let message = e.to_string();
    // Names are quoted whole up to 60 characters, then cut with "…".
    let quoted = if text.chars().count() > 60 {
        format!("\"{}…\"", text.chars().take(60).collect::<String>())
    } else {
        format!("\"{text}\"")
    };
    assert!(
        message.contains(&quoted),
        "the message does not quote the input as {quoted:?}: {message}"
    );
}

/// The number `prefix` … `suffix` in a message reads back as `value`.
fn check_number_text(message: &str, prefix: &str, suffix: &str, value: f64) {
    let start = message.find(prefix).expect("prefix") + prefix.len();
    let end = start + message[start..].find(suffix).expect("suffix");
    let printed = &message[start..end];
    let back: f64 = printed.parse().unwrap_or_else(|_| {
        panic!("the message prints {value:e} as {printed:?}, which is not a number")
    });
    if value.is_nan() {
        assert!(
            back.is_nan() && printed == "NaN",
            "NaN printed as {printed:?}"
        );
    } else {
        assert_eq!(
            back, value,
            "{value:e} printed as {printed:?}, which reads back as {back:e}"
        );
        if value == 0.0 {
            assert_eq!(
                printed, "0",
                "zero printed as {printed:?} (JavaScript prints 0 for -0)"
            );
        }
    }
    assert!(
        !printed.contains("inf") && !printed.contains("e+-"),
        "not JavaScript's spelling: {printed:?}"
    );
}

pub fn run(data: &[u8]) {
    let mut input = Input::new(data);
    let value = f64::from_bits(input.u64());
    let text = text(&mut input);

    match EulerSequence::parse(&text) {
        Ok(s) => {
            assert!(is_sequence(&text), "EulerSequence::parse accepted {text:?}");
            assert_eq!(s.to_string(), text, "display of a parsed sequence");
            assert!(EulerSequence::ALL.contains(&s));
            assert_eq!(text.parse::<EulerSequence>().ok(), Some(s));
        }
        Err(e) => {
            assert!(
                !is_sequence(&text),
                "EulerSequence::parse refused {text:?}: {e}"
            );
            check_message(&e, &text);
        }
    }
    match Format::parse(&text) {
        Ok(f) => {
            assert!(is_format(&text), "Format::parse accepted {text:?}");
            assert_eq!(
                Format::parse(&f.name()).ok(),
                Some(f),
                "parse(name()) of {text:?}"
            );
            assert!([3, 4, 6, 7, 8, 9, 16].contains(&f.stride()));
        }
        Err(e) => {
            assert!(!is_format(&text), "Format::parse refused {text:?}: {e}");
            crate::check::check_error(&e);
            if !text.starts_with("euler-") {
                check_message(&e, &text);
            }
        }
    }
    match QuaternionOrder::parse(&text) {
        Ok(o) => assert_eq!(o.name(), text, "QuaternionOrder::parse accepted {text:?}"),
        Err(e) => {
            assert!(text != "xyzw" && text != "wxyz");
            check_message(&e, &text);
        }
    }
    match MatrixLayout::parse(&text) {
        Ok(l) => assert_eq!(l.name(), text, "MatrixLayout::parse accepted {text:?}"),
        Err(e) => {
            assert!(text != "row-major" && text != "column-major");
            check_message(&e, &text);
        }
    }

    // Group, group axis and body axis names (issue 13).
    crate::geometry::names(&text, check_message);

    // Numbers in messages read back exactly (JavaScript's shortest form).
    let e = Error::InvalidTolerance { value };
    check_number_text(&e.to_string(), "tolerance is ", ";", value);
    let e = Error::OutOfRange {
        argument: text.clone(),
        value,
        min: -value,
        max: value,
    };
    check_error_only(&e);
    let e = Error::NonFinite {
        argument: "x".into(),
        value,
    };
    check_number_text(&e.to_string(), "x is ", ";", value);
    for e in [
        Error::BadDeterminant { determinant: value },
        Error::NotOrthogonal {
            error: value,
            tolerance: value.abs(),
        },
        Error::NotIncreasing {
            argument: "times",
            index: 1 + (value.to_bits() % 1000) as usize,
            value,
            previous: value,
        },
        Error::AtIndex {
            index: usize::MAX,
            error: Box::new(Error::NonFinite {
                argument: text.clone(),
                value,
            }),
        },
        Error::UnknownOptionName {
            name: text.clone(),
            known: "a",
        },
        Error::WrongType {
            argument: text.clone(),
            expected: "a number",
            actual: text.clone(),
        },
    ] {
        check_error_only(&e);
    }
}

fn check_error_only(e: &Error) {
    crate::check::check_error(e);
}
