//! How forceclosure reports what it decides, in one place for every front: the
//! explanation of a verdict (text and JSON, [`explain`]), the SVG figures of the primal
//! and dual planes and of plans ([`plot`]), the JSON of a planned edge tuple and the
//! polygon file it reads ([`plan`]), a finger gait's JSON and the storyboard ([`gait`],
//! [`plot::gait_figure`]), how a minimal-friction answer is written ([`friction`]), and
//! how every front reads a number from text ([`number`]).
//!
//! The command (`forceclosure-cli`), the Python package (`forceclosure-py`) and the
//! WebAssembly page (`forceclosure-wasm`) all print these, so a grasp reads the same in
//! a terminal, a notebook and a browser. Every verdict in them is the library's; this crate
//! only words and draws it.
//!
//! ```
//! use forceclosure::{analysis::analyze_cones, Contact, Friction, FrictionCone, Point};
//!
//! let contact = |x: f64, y: f64| Contact::new(Point::new(x, y), Point::new(-x, -y)).unwrap();
//! let mu = Friction::new(0.3).unwrap();
//! let cones: Vec<FrictionCone> = [(1.0, 0.0), (-0.5, 0.9), (-0.5, -0.9)]
//!     .iter()
//!     .map(|&(x, y)| FrictionCone::new(contact(x, y), mu))
//!     .collect();
//! let analysis = analyze_cones(&cones);
//! let json = forceclosure_report::explain::json(None, &cones, &analysis);
//! assert_eq!(json["force_closure"], true);
//! assert!(forceclosure_report::explain::text(&cones, &analysis).contains("FORCE CLOSURE"));
//! ```

pub mod explain;
pub mod friction;
pub mod gait;
pub mod number;
pub mod outline;
pub mod plan;
pub mod plot;
pub mod spatial;
