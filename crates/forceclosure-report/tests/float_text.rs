//! `FloatText` writes exactly what `format!("{x:?}")` writes.

use forceclosure_report::number::FloatText;
use proptest::prelude::*;

fn same(x: f64) {
    assert_eq!(FloatText::new(x).as_str(), format!("{x:?}"), "{x:e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200_000))]

    #[test]
    fn any_bit_pattern(bits in any::<u64>()) {
        same(f64::from_bits(bits));
    }

    #[test]
    fn coefficients_of_friction(m in 0u64..1 << 52, e in 1000u64..1090) {
        // Magnitudes from 2^-23 to 2^66: where the exponent notation starts and ends.
        same(f64::from_bits(m | e << 52));
    }
}

#[test]
fn halfway_values_and_boundaries() {
    // Values with few significant bits: among them the ones exactly halfway between two
    // seventeen-digit candidates (1 + 2^-17 = 1.00000762939453125), where ryu and std
    // round differently.
    for k in 1..80 {
        for j in 0..400u64 {
            let x = 1.0 + (j as f64) * 2f64.powi(-k);
            for shift in -30..30 {
                same(x * 2f64.powi(shift));
            }
        }
    }
    for x in [
        1e-5,
        1e-4,
        1e16,
        1e17,
        2f64.powi(53),
        2f64.powi(25),
        5e-324,
        f64::MAX,
    ] {
        for y in [x, x.next_down(), x.next_up(), -x] {
            same(y);
        }
    }
    for x in [0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        same(x);
    }
}
