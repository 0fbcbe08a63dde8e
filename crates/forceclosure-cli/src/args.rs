//! The command line: every subcommand's arguments, as clap parses them. What each
//! subcommand does is in [`crate::commands`].

use crate::input::Format;
use crate::plan::PlanFormat;
use clap::{Args, Parser, Subcommand};

/// The whole command line.
#[derive(Parser)]
#[command(
    name = "forceclosure",
    version,
    about = "Exact planar force-closure tests for frictional grasps"
)]
pub struct Cli {
    /// The subcommand and its arguments.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand)]
pub enum Command {
    /// Decide force closure for every grasp of a file, or for one grasp given as flags.
    Check(CheckArgs),
    /// Explain one verdict: origin, dual segments and signs, the deciding condition, witness.
    Explain(ExplainArgs),
    /// Draw one grasp's primal and dual planes (the paper's Figure 6) as SVG.
    Plot(PlotArgs),
    /// Time the exact test, the exact reference and the floating-point floor on random grasps.
    Bench(BenchArgs),
    /// Write seeded random grasps (the public data set's `random` distribution) as CSV.
    Sample(SampleArgs),
    /// For tuples of a polygon's edges: whether a force-closure grasp exists there
    /// (exact), and the widest independent contact region on the grid.
    Plan(PlanArgs),
    /// A finger gait on a polygon: from one force-closure grasp to another without letting
    /// go, placing, lifting and sliding fingers over certified boxes (fewest steps).
    Gait(GaitArgs),
}

/// `forceclosure gait`.
#[derive(Args)]
pub struct GaitArgs {
    /// The polygon: JSON {"vertices": [[x, y], ...]}, a GeoJSON Polygon (or a Feature
    /// holding one), WKT POLYGON or an SVG drawing of one straight-sided shape (polygon,
    /// closed polyline, path of M/L/H/V/Z, rect; transforms applied, in user units), by
    /// extension (.json, .geojson, .wkt, .svg) or --polygon-format; either orientation,
    /// simple. A closing vertex, repeated vertices
    /// and straight runs are removed, and said so on stderr.
    pub polygon: String,
    /// The polygon file's format, instead of its extension.
    #[arg(long, value_enum)]
    pub polygon_format: Option<crate::input::PolygonFormat>,
    /// Simplify the outline first (Douglas-Peucker: no removed vertex farther than TOL
    /// from the result, in the file's units); the vertices kept are said on stderr.
    #[arg(long, value_name = "TOL", allow_hyphen_values = true, value_parser = mu_value)]
    pub simplify: Option<f64>,
    /// Flatten an SVG path's curves (C, S, Q, T, A) into straight segments no farther
    /// than TOL from them, in the drawing's units (without it a curve is refused).
    #[arg(long, value_name = "TOL", allow_hyphen_values = true, value_parser = mu_value)]
    pub flatten: Option<f64>,
    /// Friction coefficient of every finger.
    #[arg(long, allow_hyphen_values = true, value_parser = mu_value)]
    pub mu: f64,
    /// Fingers holding the object between steps.
    #[arg(long, default_value_t = 3)]
    pub hold: usize,
    /// The start grasp, EDGE:S per finger (`0:0.5,1:0.25,2:0.75`), S on the grid m / 2^BITS.
    #[arg(long, value_name = "EDGE:S,..")]
    pub from: String,
    /// The goal grasp, the same way (reached whichever finger sits where).
    #[arg(long, value_name = "EDGE:S,..")]
    pub to: String,
    /// Contacts on the grid of parameters m / 2^BITS.
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..=20))]
    pub bits: u32,
    /// Each contact must hold anywhere within this many grid steps either side (the
    /// placement error a plan tolerates).
    #[arg(long, default_value_t = 0)]
    pub tolerance: u32,
    /// No spare finger: fingers only slide.
    #[arg(long)]
    pub no_spare: bool,
    /// Give up after exploring this many grasps.
    #[arg(long, default_value_t = 2_000_000)]
    pub max_explored: usize,
    /// Write the JSON here instead of stdout.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<String>,
    /// Draw the storyboard (one panel a grasp) as SVG.
    #[arg(long, value_name = "FIG.svg")]
    pub svg: Option<String>,
}

/// `forceclosure plan`.
#[derive(Args)]
pub struct PlanArgs {
    /// The polygon: JSON {"vertices": [[x, y], ...]}, a GeoJSON Polygon (or a Feature
    /// holding one), WKT POLYGON or an SVG drawing of one straight-sided shape (polygon,
    /// closed polyline, path of M/L/H/V/Z, rect; transforms applied, in user units), by
    /// extension (.json, .geojson, .wkt, .svg) or --polygon-format; either orientation,
    /// simple. A closing vertex, repeated vertices
    /// and straight runs are removed, and said so on stderr.
    pub polygon: String,
    /// The polygon file's format, instead of its extension.
    #[arg(long, value_enum)]
    pub polygon_format: Option<crate::input::PolygonFormat>,
    /// Simplify the outline first (Douglas-Peucker: no removed vertex farther than TOL
    /// from the result, in the file's units); the vertices kept are said on stderr.
    #[arg(long, value_name = "TOL", allow_hyphen_values = true, value_parser = mu_value)]
    pub simplify: Option<f64>,
    /// Flatten an SVG path's curves (C, S, Q, T, A) into straight segments no farther
    /// than TOL from them, in the drawing's units (without it a curve is refused).
    #[arg(long, value_name = "TOL", allow_hyphen_values = true, value_parser = mu_value)]
    pub flatten: Option<f64>,
    /// Friction coefficient of every finger, or one per finger, comma-separated.
    #[arg(long, value_name = "MU[,MU..]", allow_hyphen_values = true)]
    pub mu: String,
    /// Fingers per grasp (every tuple of this many edges, repetition allowed).
    #[arg(long, default_value_t = 3)]
    pub fingers: usize,
    /// Regions on the grid of parameters m / 2^BITS, strictly inside the edges.
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=30))]
    pub bits: u32,
    /// Only this tuple of edges, 0-based, comma-separated (edge i runs from vertex i to
    /// vertex i + 1).
    #[arg(long, value_name = "I,J,..")]
    pub edges: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PlanFormat::Jsonl)]
    pub format: PlanFormat,
    /// Write here instead of stdout.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<String>,
    /// Draw the regions of the tuple (with --edges) or of the widest one as SVG.
    #[arg(long, value_name = "FIG.svg")]
    pub svg: Option<String>,
    /// Draw the exact paving of two fingers' parameters (needs --edges I,J) as SVG.
    #[arg(long, value_name = "FIG.svg", requires = "edges")]
    pub heatmap: Option<String>,
    /// Levels of halving for --heatmap: cells down to 2^-DEPTH a side.
    #[arg(long, default_value_t = 7, value_parser = clap::value_parser!(u32).range(1..=10))]
    pub depth: u32,
    /// Write the rows widest region first (after every tuple is decided) instead of in
    /// tuple order as they are decided.
    #[arg(long)]
    pub rank: bool,
    /// Only the K widest regions: the first K rows of --rank, found without planning
    /// every tuple (a bound on each tuple's width, largest first).
    #[arg(long, value_name = "K", conflicts_with_all = ["edges", "rank"])]
    pub top: Option<usize>,
}

/// `forceclosure sample`.
#[derive(Args)]
pub struct SampleArgs {
    /// How many grasps.
    #[arg(long, default_value_t = 1000)]
    pub grasps: usize,
    /// Seed of the generator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Spatial grasps (4 contacts, pyramids of 8 sides: `bench`'s spatial line) as
    /// spatial CSV, instead of the planar data set's three fingers.
    #[arg(long)]
    pub spatial: bool,
    /// Write here instead of stdout.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<String>,
}

/// `forceclosure bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// How many random grasps (the public data set's `random` distribution).
    #[arg(long, default_value_t = 1_000_000)]
    pub grasps: usize,
    /// Seed of the generator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Also time, one call at a time, the grasps of FILE (CSV or JSON Lines, as `check`
    /// reads them) whose signs the f64 filter cannot decide.
    #[arg(long, value_name = "FILE", conflicts_with = "json")]
    pub data: Option<String>,
    /// Time the planner instead: edge tuples per second on regular 16-, 64- and 100-gons
    /// (3 and 4 fingers, one thread), and every triple of the 100-gon.
    #[arg(long)]
    pub plan: bool,
}

/// One grasp: from flags, or by id from a file.
#[derive(Args)]
pub struct GraspArgs {
    /// Friction coefficient shared by the contacts given with --contact.
    #[arg(long, allow_hyphen_values = true, value_parser = mu_value)]
    pub mu: Option<f64>,
    /// A contact as x,y,nx,ny (point and inward normal); repeat for each finger.
    #[arg(long = "contact", value_name = "X,Y,NX,NY", allow_hyphen_values = true)]
    pub contacts: Vec<String>,
    /// The grasp with this id in FILE.
    #[arg(long, requires = "file")]
    pub id: Option<String>,
}

/// `forceclosure check`.
#[derive(Args)]
pub struct CheckArgs {
    /// Grasp file (CSV with the data-set header, or JSON Lines); `-` or nothing reads stdin.
    pub file: Option<String>,
    /// Write the verdicts here instead of stdout.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<String>,
    /// Output format (and input format when the file name does not tell).
    #[arg(long, value_enum)]
    pub format: Option<Format>,
    /// Input format, overriding the file name.
    #[arg(long, value_enum)]
    pub input_format: Option<Format>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Add the minimal friction coefficient as columns mu_star_lower,mu_star_upper: the
    /// adjacent f64 values between which force closure starts (both exact-checked). With
    /// --circular: an interval of width at most 2^-K (--mu-bits) on circular cones, not
    /// force closure at the lower end and force closure at the upper, both certified.
    #[arg(long)]
    pub min_mu: bool,
    /// The width 2^-K of the minimal friction's interval on circular cones
    /// (--circular --min-mu), K from 1 to 40.
    #[arg(long, value_name = "K", default_value_t = crate::check::DEFAULT_MU_BITS,
          value_parser = clap::value_parser!(u32).range(1..=40))]
    pub mu_bits: u32,
    /// Add the Ferrari-Canny measures as columns epsilon_l1,epsilon_linf (centroid of the
    /// contacts as reference point, farthest contact distance as length), and the volume
    /// of the L1 wrench hull as l1_volume. Spatial rows: the L1 epsilon and volume in
    /// wrench space R^6 (epsilon_linf that of the Minkowski sum of the contacts' sets).
    /// --quality=epsilon-l1: the column epsilon_l1 alone, a data set's quality label,
    /// about 20 times cheaper on spatial rows (the other two need larger hulls).
    #[arg(long, value_enum, value_name = "MEASURES", num_args = 0..=1,
          require_equals = true, default_missing_value = "all")]
    pub quality: Option<crate::check::QualityMeasures>,
    /// Decide spatial rows with true circular friction cones |f_t| <= mu f_n at each
    /// contact (its tangents or sides are not used), by exactly checked certificates; a
    /// row the search cannot certify either way (a grasp at its critical friction) is
    /// written `undecided` with how close it is.
    #[arg(long, conflicts_with = "quality")]
    pub circular: bool,
    /// The grasp, from flags or by id.
    #[command(flatten)]
    pub grasp: GraspArgs,
}

/// `forceclosure explain`.
#[derive(Args)]
pub struct ExplainArgs {
    /// Grasp file to take --id from.
    pub file: Option<String>,
    /// The grasp, from flags or by id.
    #[command(flatten)]
    pub grasp: GraspArgs,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Input format, overriding the file name.
    #[arg(long, value_enum)]
    pub input_format: Option<Format>,
}

/// `forceclosure plot`.
#[derive(Args)]
pub struct PlotArgs {
    /// Grasp file to take --id from.
    pub file: Option<String>,
    /// The grasp, from flags or by id.
    #[command(flatten)]
    pub grasp: GraspArgs,
    /// The SVG file to write.
    #[arg(short, long, value_name = "FIG.svg")]
    pub output: String,
    /// Input format, overriding the file name.
    #[arg(long, value_enum)]
    pub input_format: Option<Format>,
}

/// `--mu` through the parser every front shares (clap's own `f64` would read `1e400` as
/// infinity, where a file says it is out of range).
pub fn mu_value(text: &str) -> Result<f64, String> {
    forceclosure_report::number::parse_number(text.as_bytes())
        .map_err(|e| forceclosure_report::number::describe(text.as_bytes(), e))
}
