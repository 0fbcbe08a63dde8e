//! Reading what the command is given: grasps as CSV in the data-set layout, JSON Lines or
//! flags; polygons as JSON; fingers as `EDGE:S`.
//!
//! Every record read becomes either validated friction cones or an error message naming
//! the line and the field; nothing is dropped. Validation is the library's
//! ([`forceclosure::cones_from_values`]); this module knows the file formats:
//!
//! * numbers: one field as an `f64`, and the message when it is not one, with the parser
//!   every front shares (`forceclosure_report::number`);
//! * `csv`: the header's layout, records split by hand or by the `csv` crate, and
//!   [`CsvBlocks`], CSV in blocks parsed on all threads;
//! * `jsonl`: one JSON object a line, and [`JsonlBlocks`];
//! * `blocks`: what both block readers share (reading whole lines, pieces on threads);
//! * `sequential`: [`Records`], one record at a time from either format;
//! * `flags`: a contact given as `x,y,nx,ny`, a finger as `EDGE:S`, on the command line;
//! * `polygon`: the polygon file of `plan` and `gait` (JSON, GeoJSON, WKT).

mod blocks;
mod csv;
mod flags;
mod jsonl;
mod polygon;
mod sequential;

pub use self::csv::CsvBlocks;
pub(crate) use self::csv::CONTACT_FIELDS;
pub use blocks::RecordBlocks;
pub use flags::{parse_contact_flag, parse_grasp};
pub use forceclosure_report::number::{
    number_message, parse_number, parse_number_prefix, quote_field, NumberError,
};
pub use jsonl::JsonlBlocks;
pub use polygon::{outline_for_planning, read_outline, OutlineOptions, PolygonFormat};
pub use sequential::Records;

use forceclosure::spatial::SpatialContact;
use forceclosure::{Contact, FrictionCone, InputError};

/// Input formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values with a header (the public data set's layout).
    Csv,
    /// One JSON object per line.
    Jsonl,
}

impl Format {
    /// The format a file name implies, if any.
    pub fn from_path(path: &str) -> Option<Format> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".csv") {
            Some(Format::Csv)
        } else if lower.ends_with(".jsonl") || lower.ends_with(".ndjson") {
            Some(Format::Jsonl)
        } else {
            None
        }
    }
}

/// A grasp's cones: three (the common case) without a heap allocation.
pub type Cones = smallvec::SmallVec<[FrictionCone; 3]>;

/// A grasp's id: short ids (up to 23 bytes) without a heap allocation.
pub type Id = smol_str::SmolStr;

/// One grasp as read: its id, and the cones or what is wrong (naming the line).
#[derive(Debug)]
pub struct Record {
    /// The `id` column or field, or `line-N` when there is none.
    pub id: Id,
    /// The validated cones, or what is wrong, naming the line and the field. For a
    /// spatial grasp, `Ok` and empty (its contacts are in `spatial`).
    pub cones: Result<Cones, String>,
    /// A valid spatial grasp (JSON Lines whose points have three coordinates).
    pub spatial: Option<Vec<SpatialContact>>,
}

impl Record {
    /// A planar record (or one that is not valid).
    pub fn planar(id: Id, cones: Result<Cones, String>) -> Record {
        Record {
            id,
            cones,
            spatial: None,
        }
    }

    /// A spatial record: valid contacts, or what is wrong.
    pub fn spatial(id: Id, contacts: Result<Vec<SpatialContact>, String>) -> Record {
        match contacts {
            Ok(contacts) => Record {
                id,
                cones: Ok(Cones::new()),
                spatial: Some(contacts),
            },
            Err(e) => Record::planar(id, Err(e)),
        }
    }
}

/// Validates contacts given as `[x, y, nx, ny]` with their friction coefficients; `mus`
/// holds one shared value or one per contact ([`forceclosure::cones_from_values`]).
pub fn validate(contacts: &[[f64; 4]], mus: &[f64]) -> Result<Cones, InputError> {
    forceclosure::cones_from_values(contacts, mus)
}

/// The contacts of validated cones, without their friction (for `min_friction`).
pub fn contacts_of(cones: &[FrictionCone]) -> Vec<Contact> {
    cones.iter().map(|k| *k.contact()).collect()
}
