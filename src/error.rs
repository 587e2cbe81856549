//! The one error type of the crate.
//!
//! Every fallible function returns [`Result<T, Error>`](Result). The message
//! ([`Display`](std::fmt::Display)) says which argument was wrong, what was
//! wrong with it and what to do instead. It does not name the function: the
//! JavaScript layer prefixes its own function name (`fromMatrix: …`), a Rust
//! caller knows which function it called.

use std::fmt;

/// Which JavaScript error class an [`Error`] becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorClass {
    /// Wrong type, wrong length, unknown name (sequence, format, option).
    Type,
    /// A value of the right type but outside what is allowed (non-finite,
    /// zero length, a matrix that is not a rotation, a bad tolerance).
    Range,
}

/// Everything that can go wrong in `rotations`.
///
/// ```
/// use rotations::{Error, Quaternion, Rotation};
/// let err = Rotation::from_quaternion(Quaternion { w: 0.0, x: 0.0, y: 0.0, z: 0.0 }).unwrap_err();
/// assert_eq!(err, Error::ZeroLength { argument: "quaternion" });
/// assert!(err.to_string().contains("zero length"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A number that must be finite is NaN or ±infinity.
    NonFinite {
        /// The argument and component, e.g. `"quaternion.w"` or `"angles[1]"`.
        argument: String,
        /// The offending value.
        value: f64,
    },
    /// A quaternion or an axis of length zero, which has no direction.
    ZeroLength {
        /// `"quaternion"`, `"axis"`, …
        argument: &'static str,
    },
    /// A finite input whose result does not fit in an `f64`.
    Overflow {
        /// What overflowed, e.g. `"rotation vector length"`.
        argument: &'static str,
    },
    /// A result beyond the range of `f32` (from `f32` input).
    Float32Overflow {
        /// What overflowed, e.g. `"result"`.
        argument: &'static str,
    },
    /// A matrix whose determinant is not positive: a reflection or singular.
    BadDeterminant {
        /// The determinant of the given matrix.
        determinant: f64,
    },
    /// A matrix that is further from orthogonal than the tolerance allows.
    NotOrthogonal {
        /// `max |R Rᵀ − I|` over the nine entries.
        error: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
    },
    /// A tolerance that is negative or not finite.
    InvalidTolerance {
        /// The tolerance given.
        value: f64,
    },
    /// A string that is not one of the 24 Euler sequences.
    UnknownSequence {
        /// What was given.
        sequence: String,
        /// Why it is not a sequence.
        reason: &'static str,
    },
    /// A batch format name that is not known.
    UnknownFormat {
        /// What was given.
        format: String,
    },
    /// An option whose value is not one of the allowed names.
    UnknownOption {
        /// The option, e.g. `"order"`.
        option: &'static str,
        /// What was given.
        value: String,
        /// The allowed values, written out for the message.
        allowed: &'static str,
    },
    /// An options object with a key that is not an option.
    UnknownOptionName {
        /// The key given.
        name: String,
        /// The known option names, written out for the message.
        known: &'static str,
    },
    /// An option that does not apply to the form of the argument given.
    InapplicableOption {
        /// The option, e.g. `"order"`.
        name: &'static str,
        /// Why, and what to do instead.
        reason: &'static str,
    },
    /// A fixed-size argument with the wrong number of elements.
    WrongLength {
        /// The argument, e.g. `"quaternion"`.
        argument: &'static str,
        /// How many numbers it needs.
        expected: usize,
        /// How many it had.
        actual: usize,
    },
    /// A flat array whose length is not a whole number of elements.
    NotMultiple {
        /// The argument, e.g. `"input"`.
        argument: &'static str,
        /// Numbers per element.
        stride: usize,
        /// The array's length.
        actual: usize,
        /// What one element is, e.g. `"format \"quaternion\""`.
        what: String,
    },
    /// Two batch arguments with different element counts, neither of them 1,
    /// for an operation that uses a single element for every element of the
    /// other side (`composeQuaternions`, `rotateVectors`, `slerpQuaternions`).
    LengthMismatch {
        /// First argument name.
        first: &'static str,
        /// Its element count.
        first_count: usize,
        /// Second argument name.
        second: &'static str,
        /// Its element count.
        second_count: usize,
    },
    /// Two arguments that need the same number of elements, for an operation
    /// that does not use one element for all (keyframe times and rotations,
    /// weights and what they weigh, the two sets of vectors to align).
    UnequalCounts {
        /// First argument name.
        first: &'static str,
        /// Its element count.
        first_count: usize,
        /// Second argument name.
        second: &'static str,
        /// Its element count.
        second_count: usize,
    },
    /// A JavaScript value of the wrong type (raised by the JS layer).
    WrongType {
        /// The argument, e.g. `"quaternion"`.
        argument: String,
        /// What it must be, e.g. `"an object {w, x, y, z} or an array of 4 numbers"`.
        expected: &'static str,
        /// What it was, e.g. `"a string"`.
        actual: String,
    },
    /// Keyframe interpolation with fewer than two keys.
    TooFewKeys {
        /// How many keys were given.
        count: usize,
    },
    /// Key times that are not strictly increasing.
    NotIncreasing {
        /// The argument, e.g. `"times"`.
        argument: &'static str,
        /// The index of the first time not above its predecessor.
        index: usize,
        /// That time.
        value: f64,
        /// The time before it.
        previous: f64,
    },
    /// A value outside the range it must lie in, e.g. a time outside the keys.
    OutOfRange {
        /// The argument, e.g. `"t"` or `"weights[2]"`.
        argument: String,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A list that must not be empty.
    Empty {
        /// The argument, e.g. `"rotations"`.
        argument: &'static str,
        /// What it must hold.
        needs: &'static str,
    },
    /// An operation whose result is not defined for these (valid) inputs.
    Undefined {
        /// What is undefined and what to do instead.
        what: &'static str,
    },
    /// A JavaScript value whose reading threw (a getter, a Proxy trap).
    Unreadable {
        /// What was being read, e.g. `"vector[0]"`.
        argument: String,
        /// The exception's message.
        message: String,
    },
    /// A value that must be a whole number.
    NotWholeNumber {
        /// The argument, e.g. `"count"`.
        argument: &'static str,
        /// The value given.
        value: f64,
    },
    /// More memory than can be had (wasm32 has at most 4 GiB).
    OutOfMemory {
        /// The bytes that could not be allocated (a `u64`: a request beyond
        /// wasm32's address space is still reported with its size).
        bytes: u64,
    },
    // Swing-twist, look-at, rotation groups and reduce (issue 13).
    /// `look_at` with `forward` and `up` along one line (parallel or opposite).
    ParallelDirections {
        /// The angle between them, in radians (0 or π, to within underflow).
        angle: f64,
    },
    /// `look_at` with `forwardAxis` and `upAxis` along the same coordinate axis.
    SameAxis {
        /// The forward axis given, e.g. `"+z"`.
        forward_axis: &'static str,
        /// The up axis given, e.g. `"-z"`.
        up_axis: &'static str,
    },
    /// A rotation group name that is not `"I"`, `"O"`, `"T"`, `"D<n>"` or `"C<n>"`.
    UnknownGroup {
        /// What was given.
        group: String,
    },
    /// A `"D<n>"` or `"C<n>"` group name whose n is not a whole number in `[1, max]`.
    GroupOrder {
        /// What was given.
        group: String,
        /// The largest n allowed.
        max: u32,
    },
    /// An error in one element of a batch.
    AtIndex {
        /// The element (rotation) index, from 0.
        index: usize,
        /// What was wrong with it.
        error: Box<Error>,
    },
}

impl Error {
    /// The JavaScript error class this error maps to (`TypeError` or `RangeError`).
    ///
    /// ```
    /// use rotations::{Error, ErrorClass};
    /// assert_eq!(Error::InvalidTolerance { value: -1.0 }.class(), ErrorClass::Range);
    /// ```
    pub fn class(&self) -> ErrorClass {
        match self {
            Error::NonFinite { .. }
            | Error::ZeroLength { .. }
            | Error::Overflow { .. }
            | Error::Float32Overflow { .. }
            | Error::BadDeterminant { .. }
            | Error::NotOrthogonal { .. }
            | Error::InvalidTolerance { .. }
            | Error::NotIncreasing { .. }
            | Error::OutOfRange { .. }
            | Error::Undefined { .. }
            | Error::NotWholeNumber { .. }
            | Error::OutOfMemory { .. }
            | Error::ParallelDirections { .. }
            | Error::GroupOrder { .. } => ErrorClass::Range,
            Error::UnknownSequence { .. }
            | Error::UnknownFormat { .. }
            | Error::UnknownOption { .. }
            | Error::UnknownOptionName { .. }
            | Error::InapplicableOption { .. }
            | Error::WrongLength { .. }
            | Error::NotMultiple { .. }
            | Error::LengthMismatch { .. }
            | Error::UnequalCounts { .. }
            | Error::WrongType { .. }
            | Error::TooFewKeys { .. }
            | Error::Empty { .. }
            | Error::Unreadable { .. }
            | Error::SameAxis { .. }
            | Error::UnknownGroup { .. } => ErrorClass::Type,
            Error::AtIndex { error, .. } => error.class(),
        }
    }

    /// A stable machine-readable name of the kind of error, e.g.
    /// `"not-orthogonal"` (JavaScript errors carry it as `error.code`). For an
    /// error in one batch element, the code of the inner error.
    ///
    /// ```
    /// use rotations::Error;
    /// assert_eq!(Error::NotOrthogonal { error: 0.1, tolerance: 1e-6 }.code(), "not-orthogonal");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            Error::NonFinite { .. } => "non-finite",
            Error::ZeroLength { .. } => "zero-length",
            Error::Overflow { .. } | Error::Float32Overflow { .. } => "overflow",
            Error::BadDeterminant { .. } => "not-a-rotation",
            Error::NotOrthogonal { .. } => "not-orthogonal",
            Error::InvalidTolerance { .. } => "invalid-tolerance",
            Error::UnknownSequence { .. } => "unknown-sequence",
            Error::UnknownFormat { .. } => "unknown-format",
            Error::UnknownOption { .. } => "unknown-option-value",
            Error::UnknownOptionName { .. } => "unknown-option",
            Error::InapplicableOption { .. } => "inapplicable-option",
            Error::WrongLength { .. } => "wrong-length",
            Error::NotMultiple { .. } => "wrong-length",
            Error::LengthMismatch { .. } | Error::UnequalCounts { .. } => "length-mismatch",
            Error::WrongType { .. } => "wrong-type",
            Error::TooFewKeys { .. } => "too-few-keys",
            Error::NotIncreasing { .. } => "not-increasing",
            Error::OutOfRange { .. } => "out-of-range",
            Error::Empty { .. } => "empty",
            Error::Undefined { .. } => "undefined",
            Error::Unreadable { .. } => "unreadable",
            Error::NotWholeNumber { .. } => "not-whole-number",
            Error::OutOfMemory { .. } => "out-of-memory",
            Error::ParallelDirections { .. } => "parallel",
            Error::SameAxis { .. } => "same-axis",
            Error::UnknownGroup { .. } => "unknown-group",
            Error::GroupOrder { .. } => "out-of-range",
            Error::AtIndex { error, .. } => error.code(),
        }
    }

    /// The batch element an error is about, if any.
    pub fn index(&self) -> Option<usize> {
        match self {
            Error::AtIndex { index, .. } => Some(*index),
            _ => None,
        }
    }

    /// Wraps this error as the error of batch element `index`.
    pub fn at_index(self, index: usize) -> Error {
        Error::AtIndex {
            index,
            error: Box::new(self),
        }
    }
}

/// Writes a number the way JavaScript prints it (`NaN`, `Infinity`).
pub(crate) fn js_number(value: f64) -> String {
    crate::number_text::shortest(value)
}

/// A count and its noun, the noun singular for exactly 1: "1 element",
/// "0 elements", "2 elements". Every count in a message is written with it.
pub(crate) struct Count(pub usize, pub &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Count(n, noun) = *self;
        write!(f, "{n} {noun}{}", if n == 1 { "" } else { "s" })
    }
}

/// Writes a string in double quotes (what `{:?}` does, without its escaping
/// tables), cut to 60 characters so that a huge argument cannot make a huge message.
struct Quoted<'a>(&'a str);

impl Quoted<'_> {
    /// The text without quotes (for messages that are not names).
    fn clipped(&self) -> String {
        let mut text: String = self.0.chars().take(60).collect();
        if self.0.chars().nth(60).is_some() {
            text.push('…');
        }
        text
    }
}

impl fmt::Display for Quoted<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\"{}\"", self.clipped())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { argument, value } => write!(
                f,
                "{argument} is {}; every number must be finite",
                js_number(*value)
            ),
            Error::ZeroLength { argument } => write!(
                f,
                "{argument} has zero length; give a non-zero {argument} (it is normalised)"
            ),
            Error::Overflow { argument } => write!(
                f,
                "{argument} overflows a 64-bit float (above 1.8e308); give smaller numbers"
            ),
            Error::Float32Overflow { argument } => write!(
                f,
                "{argument} is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array"
            ),
            Error::BadDeterminant { determinant } => {
                let kind = if *determinant < 0.0 { "a reflection" } else { "singular" };
                write!(
                    f,
                    "not a rotation: det = {} ({kind}); rotations have det = +1",
                    crate::number_text::fixed(*determinant, 3)
                )
            }
            Error::NotOrthogonal { error, tolerance } => write!(
                f,
                "not orthogonal (max |RRᵀ - I| = {} > tolerance {}); \
                 pass {{ orthonormalize: true }} for the nearest rotation",
                crate::number_text::exponential(*error, Some(1)),
                crate::number_text::exponential(*tolerance, None)
            ),
            Error::InvalidTolerance { value } => write!(
                f,
                "tolerance is {}; give a finite number >= 0",
                js_number(*value)
            ),
            Error::UnknownSequence { sequence, reason } => write!(
                f,
                "unknown sequence {} ({reason}); use three axes like \"ZYX\" (intrinsic) \
                 or \"zyx\" (extrinsic), no axis twice in a row",
                Quoted(sequence)
            ),
            Error::UnknownFormat { format } => write!(
                f,
                "unknown format {}; use \"quaternion\" (x,y,z,w), \"quaternion-wxyz\", \
                 \"matrix\" (row-major), \"matrix-column-major\", \"rotation-vector\", \
                 \"axis-angle\" or \"euler-<SEQ>\" such as \"euler-ZYX\"",
                Quoted(format)
            ),
            Error::UnknownOption { option, value, allowed } => {
                write!(f, "{option} {} is not known; use {allowed}", Quoted(value))
            }
            Error::UnknownOptionName { name, known } => {
                write!(f, "unknown option {}; the options here are {known}", Quoted(name))
            }
            Error::InapplicableOption { name, reason } => {
                write!(f, "option {} does not apply here: {reason}", Quoted(name))
            }
            Error::WrongLength { argument, expected, actual } => write!(
                f,
                "{argument} needs {}, got {actual}",
                Count(*expected, "number")
            ),
            Error::NotMultiple { argument, stride, actual, what } => write!(
                f,
                "{argument} has {}, not a multiple of {stride} ({what} uses {stride} per element)",
                Count(*actual, "number")
            ),
            Error::LengthMismatch { first, first_count, second, second_count } => write!(
                f,
                "{first} has {} but {second} has {second_count}; \
                 give the same number, or exactly one to use for all",
                Count(*first_count, "element")
            ),
            Error::UnequalCounts { first, first_count, second, second_count } => write!(
                f,
                "{first} has {} but {second} has {second_count}; \
                 give both the same number of elements",
                Count(*first_count, "element")
            ),
            Error::WrongType { argument, expected, actual } => {
                write!(f, "{argument} must be {expected}, got {actual}")
            }
            Error::TooFewKeys { count } => write!(
                f,
                "{} {} given; interpolation needs at least 2 keys",
                Count(*count, "key"),
                if *count == 1 { "is" } else { "are" }
            ),
            Error::NotIncreasing { argument, index, value, previous } => write!(
                f,
                "{argument}[{index}] = {} is not after {argument}[{}] = {}; times must be strictly increasing",
                js_number(*value),
                index - 1,
                js_number(*previous)
            ),
            Error::OutOfRange { argument, value, min, max } => write!(
                f,
                "{argument} = {} is outside [{}, {}]; give a value in that range",
                js_number(*value),
                js_number(*min),
                js_number(*max)
            ),
            Error::Empty { argument, needs } => write!(f, "{argument} is empty; give {needs}"),
            Error::Undefined { what } => write!(f, "{what}"),
            Error::Unreadable { argument, message } => {
                write!(f, "{argument} could not be read (it threw: {}); pass plain numbers", Quoted(message).clipped())
            }
            Error::NotWholeNumber { argument, value } => {
                write!(f, "{argument} is {}; give a whole number", js_number(*value))
            }
            Error::OutOfMemory { bytes } => write!(
                f,
                "{} MB could not be allocated; convert fewer rotations at a time",
                crate::number_text::fixed(*bytes as f64 / 1e6, 1)
            ),
            Error::ParallelDirections { angle } => write!(
                f,
                "forward and up are {} (the angle between them is {} rad); \
                 give an up direction that is not along forward",
                if *angle > std::f64::consts::FRAC_PI_2 { "opposite" } else { "parallel" },
                js_number(*angle)
            ),
            Error::SameAxis { forward_axis, up_axis } => write!(
                f,
                "forwardAxis {} and upAxis {} lie along the same axis; \
                 give two different axes, such as \"-z\" and \"+y\"",
                Quoted(forward_axis),
                Quoted(up_axis)
            ),
            Error::UnknownGroup { group } => write!(
                f,
                "unknown group {}; use \"I\", \"O\", \"T\", \"D<n>\" or \"C<n>\" \
                 with a whole n >= 1, such as \"D6\"",
                Quoted(group)
            ),
            Error::GroupOrder { group, max } => write!(
                f,
                "group {}: n must be a whole number from 1 to {max}, such as \"D6\"",
                Quoted(group)
            ),
            Error::AtIndex { index, error } => write!(f, "element {index}: {error}"),
        }
    }
}

impl std::error::Error for Error {}

/// Checks that `value` is finite, naming it `argument` in the error.
pub(crate) fn finite(argument: impl FnOnce() -> String, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite {
            argument: argument(),
            value,
        })
    }
}

/// Checks a tolerance: finite and `>= 0`.
pub(crate) fn check_tolerance(value: f64) -> Result<f64, Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidTolerance { value })
    }
}
