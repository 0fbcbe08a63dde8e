use forceclosure::sampling::spatial_families::spatial_family_grasp;
use forceclosure::spatial::quality::{quality_wrenches, SpatialQualityFrame};
use forceclosure_reference::spatial_quality as reference;
fn main() {
    let g = spatial_family_grasp(2, 44);
    for c in &g { println!("{c:?}"); }
    println!("fc {}", forceclosure::spatial::is_force_closure(&g));
    let (w, s) = quality_wrenches(&g, &SpatialQualityFrame::default());
    let r = reference::quality_wrenches(&g, None, None);
    for (a, b) in w.iter().zip(&r) {
        let a: Vec<f64> = a.iter().map(|x| x * 2f64.powi(-s)).collect();
        println!("{a:?}\n{b:?}\n");
    }
    println!("brute on ours {}", reference::epsilon_l1(&w) * 2f64.powi(-s));
    println!("brute on theirs {}", reference::epsilon_l1(&r));
    let ex = forceclosure_reference::spatial::contact_wrenches(&g);
    println!("reference spans exact {:?}", matches!(forceclosure_reference::spatial::positively_span(&ex), forceclosure_reference::spatial::Spanning::Spans));
}
