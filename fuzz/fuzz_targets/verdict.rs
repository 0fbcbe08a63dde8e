//! The force-closure test on arbitrary f64 bit patterns: invalid input is rejected with
//! the right error; every valid grasp gets the reference's verdict and an exact witness,
//! alone and from the batch API (which decides grasps in pairs).
#![no_main]

use forceclosure::{analyze, batch, is_force_closure, Grasp, InputError};
use forceclosure_reference as reference;
use libfuzzer_sys::fuzz_target;

fn values(data: &[u8]) -> [f64; 13] {
    let mut v = [0.0; 13];
    for (i, x) in v.iter_mut().enumerate() {
        let mut b = [0u8; 8];
        for (j, byte) in b.iter_mut().enumerate() {
            *byte = data.get(i * 8 + j).copied().unwrap_or(0);
        }
        *x = f64::from_le_bytes(b);
    }
    v
}

fuzz_target!(|data: &[u8]| {
    let v = values(data);
    let contacts = [
        [v[1], v[2], v[3], v[4]],
        [v[5], v[6], v[7], v[8]],
        [v[9], v[10], v[11], v[12]],
    ];
    match Grasp::from_values(v[0], contacts) {
        Err(e) => {
            let bad_number = v.iter().any(|x| !x.is_finite());
            match e {
                InputError::NotANumber { .. } | InputError::Infinite { .. } => assert!(bad_number),
                InputError::ZeroNormal {
                    contact: Some(i), ..
                } => {
                    assert!(contacts[i - 1][2] == 0.0 && contacts[i - 1][3] == 0.0)
                }
                InputError::NegativeFriction { value, .. } => assert!(value < 0.0 && value == v[0]),
                other => panic!("unexpected error {other:?}"),
            }
        }
        Ok(g) => {
            let fast = is_force_closure(&g);
            assert_eq!(fast, reference::salisbury_roth(g.cones()), "{g:?}");
            // Paired with an ordinary force-closure grasp, on either side.
            let partner = Grasp::from_values(
                0.3,
                [
                    [10.0, 2.0, 0.0, 1.0],
                    [11.0, 4.0, -1.0, -1.0],
                    [9.0, 4.0, 1.0, -1.0],
                ],
            )
            .unwrap();
            assert_eq!(
                batch::is_force_closure_all(&[g, partner]),
                [fast, true],
                "{g:?}"
            );
            assert_eq!(
                batch::is_force_closure_all(&[partner, g]),
                [true, fast],
                "{g:?}"
            );
            let a = analyze(&g);
            assert_eq!(a.force_closure, fast);
            reference::check_witness(g.cones(), &a).unwrap();
        }
    }
});
