//! One field as an `f64`, exactly as Rust's correctly rounded parser reads it, and the
//! message naming the line and the field when it is not a number.

/// Why a field is not a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Nothing but white space.
    Empty,
    /// Not a decimal floating-point number (hex, locale commas, words, invalid UTF-8).
    Invalid,
    /// A finite decimal whose value overflows `f64` (such as `1e400`).
    OutOfRange,
}

/// Parses one number exactly as Rust's correctly rounded `f64` parser does, accepting the
/// data set's spellings `nan`, `inf` and `-inf` (which validation then rejects by name).
/// A finite spelling that overflows to infinity is an error of its own, so that `1e400`
/// is not reported as if the file said `inf`.
pub fn parse_number(text: &[u8]) -> Result<f64, NumberError> {
    // The common case: a plain number in ASCII, parsed with the same algorithm as std's
    // and the same answer (a differential test holds them to it); an infinity from it
    // needs the spelling check below.
    if let Ok(v) = fast_float2::parse::<f64, _>(text.trim_ascii()) {
        if v.is_finite() {
            return Ok(v);
        }
    }
    let t = std::str::from_utf8(text)
        .map_err(|_| NumberError::Invalid)?
        .trim();
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let v: f64 = t.parse().map_err(|_| NumberError::Invalid)?;
    if v.is_infinite() && !t.to_ascii_lowercase().contains("inf") {
        return Err(NumberError::OutOfRange);
    }
    Ok(v)
}

/// A field's text for a message: lossy UTF-8, cut to a readable length.
pub fn quote_field(text: &[u8]) -> String {
    const MAX: usize = 40;
    let s = String::from_utf8_lossy(text);
    if s.chars().count() <= MAX {
        format!("{s:?}")
    } else {
        let head: String = s.chars().take(MAX).collect();
        format!("{head:?}... ({} bytes)", text.len())
    }
}

/// The message for a field that is not a number.
pub fn number_message(line: u64, field: &str, text: &[u8], e: NumberError) -> String {
    match e {
        NumberError::Empty => format!("line {line}, field {field}: empty"),
        NumberError::Invalid => format!(
            "line {line}, field {field}: not a number: {}",
            quote_field(text)
        ),
        NumberError::OutOfRange => format!(
            "line {line}, field {field}: {} is out of the range of f64",
            quote_field(text)
        ),
    }
}
