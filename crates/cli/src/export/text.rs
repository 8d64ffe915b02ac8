//! Numbers as the exports print them, appended to byte buffers without allocating.
//!
//! Every float is printed in its shortest round-trip form: the fewest significant digits
//! that parse back to the same `f64`, the nearest such where there are several (the Żmij
//! algorithm of the `zmij` crate, the one serde_json prints with). The CSV files lay the
//! digits out as Rust's `{}` does (`1`, `-0`, `0.0000001`, never an exponent); the JSON as
//! serde_json does (`1.0`, `-0.0`, `1e-7`). Both are the text the exports printed with
//! `{}` and serde_json before, byte for byte: where two shortest forms are equally near
//! (an exact tie, possible only for the numbers [`may_tie`] picks out), Żmij rounds the
//! last digit to even and Rust's `{}` up, so those few are printed by `{}` itself.

/// A reusable formatter: one buffer for the digits of the number being printed.
#[derive(Default)]
pub(crate) struct Numbers {
    digits: zmij::Buffer,
}

impl Numbers {
    /// Appends finite `x` in its JSON form (serde_json's) to `out`.
    #[inline]
    pub(crate) fn json(&mut self, x: f64, out: &mut Vec<u8>) {
        out.extend_from_slice(self.digits.format_finite(x).as_bytes());
    }

    /// Appends finite `x` in its CSV form (Rust's `{}`) to `out`.
    #[inline]
    pub(crate) fn plain(&mut self, x: f64, out: &mut Vec<u8>) {
        if may_tie(x) {
            push_display(x, out);
        } else {
            push_plain(self.digits.format_finite(x).as_bytes(), out);
        }
    }
}

/// Whether two shortest round-trip forms of `x` can be equally near it. That needs the
/// exact decimal value of `x` to have at most 18 significant digits, the last a 5 (the
/// middle between two 17-digit forms, or shorter), and a unit of the last place no
/// smaller than a unit of the form's last digit. For an integer that means |x| ≥ 2⁵²; for
/// any other `x` = m·2⁻ᵏ (m odd), whose exact value has the digits of m·5ᵏ, that
/// m·5ᵏ < 10¹⁸, so k ≤ 25: `x`·2²⁵ is an integer. (So 0.5 and 1 + 2⁻¹⁷ are picked out;
/// a trajectory's computed numbers almost never are.)
#[inline]
fn may_tie(x: f64) -> bool {
    let bits = x.to_bits();
    // 11 bits: the cast is exact.
    let exponent = ((bits >> 52) & 0x7FF) as i64;
    if exponent == 0 {
        // Zero (an integer) or subnormal (k > 1000).
        return false;
    }
    // |x| = significand · 2^(exponent − 1075), the significand's 53rd bit its leading one:
    // x has (1075 − exponent − its trailing zeros) binary places after the point.
    let significand = (bits & ((1 << 52) - 1)) | (1 << 52);
    let places = 1075 - exponent - i64::from(significand.trailing_zeros());
    // |x| ≥ 2⁵² at exponent ≥ 1075.
    exponent >= 1075 || (1..=25).contains(&places)
}

/// Appends `x` as Rust's `{}` prints it.
#[cold]
fn push_display(x: f64, out: &mut Vec<u8>) {
    use std::io::Write as _;
    // Writing to a Vec cannot fail.
    let _ = write!(out, "{x}");
}

/// Appends finite `x` in its CSV form to `out`, given its JSON form `json` (what
/// [`Numbers::json`] printed for it): the same digits laid out again.
#[inline]
pub(crate) fn plain_from_json(x: f64, json: &[u8], out: &mut Vec<u8>) {
    if may_tie(x) {
        push_display(x, out);
    } else {
        push_plain(json, out);
    }
}

/// Appends an integer in decimal.
#[inline]
pub(crate) fn push_integer(n: impl itoa::Integer, out: &mut Vec<u8>) {
    out.extend_from_slice(itoa::Buffer::new().format(n).as_bytes());
}

/// Appends `shortest` (a number as Żmij prints it: `-1.5`, `2.0`, `1e-7`, `1.25e+20`) laid
/// out as Rust's `{}` prints the same digits: no `.0` after an integer, no exponent.
#[inline]
fn push_plain(shortest: &[u8], out: &mut Vec<u8>) {
    // Żmij's exponent has a sign and one to three digits: its `e` is 3 to 5 from the end.
    let n = shortest.len();
    let Some(e) = (3..=5)
        .filter_map(|back| n.checked_sub(back))
        .find(|&i| shortest[i] == b'e')
    else {
        out.extend_from_slice(shortest.strip_suffix(b".0").unwrap_or(shortest));
        return;
    };
    push_positional(&shortest[..e], &shortest[e + 1..], out);
}

/// Appends `mantissa` × 10^`exponent` positionally; `mantissa` is `[-]d[.ddd]` and
/// `exponent` `[+|-]ddd`, as Żmij prints them.
#[cold]
fn push_positional(mantissa: &[u8], exponent: &[u8], out: &mut Vec<u8>) {
    let (negative, mantissa) = match mantissa.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, mantissa),
    };
    let (sign, magnitude) = match exponent.split_first() {
        Some((b'-', rest)) => (-1, rest),
        Some((b'+', rest)) => (1, rest),
        _ => (1, exponent),
    };
    let power = sign
        * magnitude
            .iter()
            .fold(0_i32, |n, &d| n * 10 + i32::from(d.wrapping_sub(b'0')));
    if negative {
        out.push(b'-');
    }
    // The significant digits d₀d₁…, the point after d_power.
    let digits = mantissa.iter().copied().filter(|&b| b != b'.');
    let count = i32::try_from(digits.clone().count()).unwrap_or(i32::MAX);
    if power < 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', power.unsigned_abs() as usize - 1));
        out.extend(digits);
    } else if power + 1 >= count {
        out.extend(digits);
        out.extend(std::iter::repeat_n(b'0', (power + 1 - count) as usize));
    } else {
        let whole = power as usize + 1;
        out.extend(digits.clone().take(whole));
        out.push(b'.');
        out.extend(digits.skip(whole));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn both(x: f64) -> (String, String) {
        let (mut csv, mut json) = (Vec::new(), Vec::new());
        Numbers::default().json(x, &mut json);
        plain_from_json(x, &json, &mut csv);
        (
            String::from_utf8(csv).unwrap(),
            String::from_utf8(json).unwrap(),
        )
    }

    /// The CSV form is Rust's `{}` and the JSON form serde_json's, and both parse back to
    /// the number: for the edge cases and for 400,000 numbers of random bits (`KNOTPATH_NUMBER_CASES` asks for more).
    #[test]
    fn numbers_print_as_rust_and_serde_json_do() {
        let mut cases = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            1.5,
            1e-7,
            -1e-7,
            1.25e-5,
            123_456.0,
            1e15,
            1e16,
            1e17,
            1.234_567_890_123_4e21,
            1e22,
            1e23,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            std::f64::consts::PI,
            2f64.powi(53),
            2f64.powi(53) + 2.0,
            0.3,
            9.999_999_999_999_999e-5,
            100.0,
            0.01,
            0.5,
            // Exact ties: Żmij prints …536.2 and 1.0000076293945312, Rust's `{}` …536.3
            // and 1.0000076293945313.
            1_394_865_425_023_536.2,
            1.0 + 2f64.powi(-17),
            -(1.0 + 2f64.powi(-17)),
            0.75 + 2f64.powi(-25),
            0.75 + 2f64.powi(-26),
        ];
        let count = std::env::var("KNOTPATH_NUMBER_CASES")
            .ok()
            .and_then(|n| n.parse().ok())
            .unwrap_or(400_000);
        // xorshift64*: reproducible bits, every exponent alike.
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        while cases.len() < count {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let bits = state.wrapping_mul(0x2545_F491_4F6C_DD1D);
            let x = f64::from_bits(bits);
            if x.is_finite() {
                cases.push(x);
            }
            // And numbers of a trajectory's sizes (2⁻³⁰ to 2²⁰), some with their low bits
            // cleared (the short binary fractions among which the ties are).
            let exponent = (1023 - 30 + (bits >> 58) % 51) << 52;
            let mantissa = (bits & ((1 << 52) - 1)) >> ((bits >> 52) % 64) << ((bits >> 52) % 64);
            cases.push(f64::from_bits(
                (bits & (1 << 63)) | exponent | (mantissa & ((1 << 52) - 1)),
            ));
        }
        for x in cases {
            let (csv, json) = both(x);
            assert_eq!(csv, format!("{x}"), "{x:e}");
            assert_eq!(json, serde_json::to_string(&x).unwrap(), "{x:e}");
            assert_eq!(csv.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x:e}");
            assert_eq!(json.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x:e}");
            let mut plain = Vec::new();
            Numbers::default().plain(x, &mut plain);
            assert_eq!(plain, csv.as_bytes());
        }
    }

    #[test]
    fn integers_print_in_decimal() {
        let mut out = Vec::new();
        push_integer(0_u32, &mut out);
        out.push(b' ');
        push_integer(999_999_999_u32, &mut out);
        out.push(b' ');
        push_integer(-12_i32, &mut out);
        assert_eq!(out, b"0 999999999 -12");
    }
}
