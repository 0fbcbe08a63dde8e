//! The d-finger test (hulls and rotating calipers, 2 to 8 contacts, per-contact friction)
//! on grids that make dual points coincide and line up, on those grids nudged by a few
//! ulps, and on arbitrary bit patterns: the reference's verdict and an exact witness.
#![no_main]

use forceclosure::{analyze_cones, is_force_closure_cones, Contact, Friction, FrictionCone};
use forceclosure_reference as reference;
use libfuzzer_sys::fuzz_target;

fn value(mode: u8, bytes: &[u8]) -> f64 {
    let b = |i: usize| bytes.get(i).copied().unwrap_or(0);
    match mode % 3 {
        // A small grid of quarters: many exact coincidences and collinearities.
        0 => f64::from(b(0) as i8) / 32.0,
        // The grid nudged by up to seven ulps either way.
        1 => {
            let x = f64::from(b(0) as i8) / 32.0;
            let steps = i32::from(b(1) % 15) - 7;
            let mut y = x;
            for _ in 0..steps.abs() {
                y = if steps > 0 {
                    y.next_up()
                } else {
                    y.next_down()
                };
            }
            y
        }
        // Any bit pattern.
        _ => f64::from_le_bytes(std::array::from_fn(|i| b(i))),
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&head, rest)) = data.split_first() else {
        return;
    };
    let d = 2 + usize::from(head % 7);
    let mode = head / 7;
    let width = if mode % 3 == 2 { 8 } else { 2 };
    let v: Vec<f64> = (0..5 * d)
        .map(|i| value(mode, rest.get(i * width..).unwrap_or(&[])))
        .collect();
    let mut cones = Vec::with_capacity(d);
    for c in v.chunks(5) {
        let Ok(contact) = Contact::new([c[0], c[1]], [c[2], c[3]]) else {
            return;
        };
        let Ok(friction) = Friction::new(c[4].abs()) else {
            return;
        };
        cones.push(FrictionCone::new(contact, friction));
    }
    let fast = is_force_closure_cones(&cones);
    assert_eq!(fast, reference::salisbury_roth(&cones), "{cones:?}");
    let a = analyze_cones(&cones);
    assert_eq!(a.force_closure, fast);
    reference::check_witness(&cones, &a).unwrap();
});
