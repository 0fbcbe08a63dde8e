//! Every number a front reads from text, one way: exactly as Rust's correctly rounded
//! parser reads it, with the same three errors (empty, not a number, out of the range of
//! `f64`) and the same words, whether it came from a grasp file, a flag, a finger's
//! `EDGE:S` or a field of the page. And every number the command writes into a row, one
//! way: as Rust's `{:?}` writes it ([`FloatText`]).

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

/// The finite number at the start of `text` and how many bytes it spans, when `text`
/// starts with one in [`parse_number`]'s grammar without white space; `None` otherwise
/// (a space, a sign alone, `inf`, `nan`, an overflow, invalid text: [`parse_number`] on
/// the field then says what it is).
///
/// For a reader that splits fields at what follows a number: whenever this answers
/// `Some((v, n))`, `parse_number(&text[..n])` is `Ok(v)` (the same parser on the same
/// bytes; a test holds the two to it), so a field that ends where the number does needs
/// no second look.
///
/// ```
/// use forceclosure_report::number::{parse_number, parse_number_prefix};
/// assert_eq!(parse_number_prefix(b"0.25,1e3"), Some((0.25, 4)));
/// assert_eq!(parse_number(b"0.25"), Ok(0.25));
/// assert_eq!(parse_number_prefix(b" 0.25,"), None);
/// assert_eq!(parse_number_prefix(b"inf,"), None);
/// ```
#[inline]
pub fn parse_number_prefix(text: &[u8]) -> Option<(f64, usize)> {
    match fast_float2::parse_partial::<f64, _>(text) {
        Ok((v, n)) if v.is_finite() => Some((v, n)),
        _ => None,
    }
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

/// `text` as an `f64` for a named value outside a file (a flag, a finger, a field of the
/// page): the parser of [`parse_number`], the error naming `what`.
///
/// ```
/// use forceclosure_report::number::parse_value;
/// assert_eq!(parse_value(" 0.1 ", "--mu"), Ok(0.1));
/// assert_eq!(parse_value("1e-400", "--mu"), Ok(0.0));
/// assert_eq!(parse_value("1e400", "--mu").unwrap_err(), "--mu: \"1e400\" is out of the range of f64");
/// assert_eq!(parse_value("inf", "--mu"), Ok(f64::INFINITY)); // the library then names it
/// assert_eq!(parse_value("0x10", "mu").unwrap_err(), "mu: not a number: \"0x10\"");
/// assert_eq!(parse_value(" ", "mu").unwrap_err(), "mu: empty");
/// ```
pub fn parse_value(text: &str, what: &str) -> Result<f64, String> {
    parse_number(text.as_bytes()).map_err(|e| value_message(what, text.as_bytes(), e))
}

/// The message for a named value that is not a number.
pub fn value_message(what: &str, text: &[u8], e: NumberError) -> String {
    format!("{what}: {}", describe(text, e))
}

/// What is wrong with a value that is not a number, without naming it: `empty`, `not a
/// number: "abc"`, `"1e400" is out of the range of f64`.
pub fn describe(text: &[u8], e: NumberError) -> String {
    match e {
        NumberError::Empty => "empty".to_string(),
        NumberError::Invalid => format!("not a number: {}", quote_field(text)),
        NumberError::OutOfRange => format!("{} is out of the range of f64", quote_field(text)),
    }
}

/// The message for a field of a file that is not a number.
pub fn number_message(line: u64, field: &str, text: &[u8], e: NumberError) -> String {
    value_message(&format!("line {line}, field {field}"), text, e)
}

/// An `f64` as Rust's `{:?}` writes it (the shortest text that reads back to the same
/// value; exponent notation below `1e-4` and from `1e16`), on the stack: the command's
/// rows write their numbers this way, byte for byte what `format!("{x:?}")` gives, at a
/// fraction of its cost (ryu's shortest digits, no allocation).
///
/// ryu and std choose the same shortest digits but for two differences, both handled
/// here: ryu writes `[1e-5, 1e-4)` as `0.0000...` where std uses an exponent, and when two
/// candidates of seventeen digits are equally near (the value is exactly halfway, its
/// exact decimal has eighteen digits ending in 5) ryu takes the even one and std the upper.
/// A value of `f64` with eighteen significant decimal digits is `m 2^-f` with `m 5^f <
/// 10^18`, so `f <= 25`, or an integer of at least `1e17`: such values (`x 2^25` an
/// integer) go to std itself, as do values from `2^53` on (a test holds the two to the
/// same bytes on random bit patterns and on those halfway values).
///
/// ```
/// use forceclosure_report::number::FloatText;
/// for x in [0.1, 1.0, 1.5e-5, 1e16, 1.0 + 2f64.powi(-17), f64::MIN_POSITIVE, -0.0, f64::NAN] {
///     assert_eq!(FloatText::new(x).as_str(), format!("{x:?}"));
/// }
/// assert_eq!(FloatText::default().as_str(), "");
/// ```
#[derive(Clone, Copy, Default)]
pub struct FloatText {
    bytes: [u8; 32],
    len: u8,
}

impl FloatText {
    /// The text of `x`.
    pub fn new(x: f64) -> FloatText {
        let mut text = FloatText::default();
        let a = x.abs();
        if (a * 33_554_432.0).fract() == 0.0 || a >= 9_007_199_254_740_992.0 {
            // Possibly halfway between two shortest candidates (or zero): std decides.
            use std::io::Write;
            let mut out = &mut text.bytes[..];
            // At most 24 bytes (`-2.2250738585072014e-308`): it fits.
            let _ = write!(out, "{x:?}");
            let left = out.len();
            text.len = (32 - left) as u8;
            return text;
        }
        let mut buffer = ryu::Buffer::new();
        let s = buffer.format(x).as_bytes();
        if (1e-5..1e-4).contains(&a) {
            // ryu's `[-]0.0000ddd` as std's `[-]d[.dd]e-5`.
            let negative = s[0] == b'-';
            let digits = &s[usize::from(negative) + 6..];
            if negative {
                text.push(b"-");
            }
            text.push(&digits[..1]);
            if digits.len() > 1 {
                text.push(b".");
                text.push(&digits[1..]);
            }
            text.push(b"e-5");
        } else {
            text.push(s);
        }
        text
    }

    fn push(&mut self, part: &[u8]) {
        let at = usize::from(self.len);
        self.bytes[at..at + part.len()].copy_from_slice(part);
        self.len += part.len() as u8;
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        // Only ASCII is ever written.
        std::str::from_utf8(&self.bytes[..usize::from(self.len)]).unwrap_or_default()
    }
}

impl std::fmt::Debug for FloatText {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
