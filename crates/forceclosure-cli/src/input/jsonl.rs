//! JSON Lines: one grasp object a line, and [`JsonlBlocks`], which reads a stream in
//! blocks parsed on all threads.

use super::blocks::{fill, parse_in_pieces, take_block, RecordBlocks, BLOCK};
use super::{number_message, parse_number};
use super::{validate, Id, Record};
use anyhow::Result;
use forceclosure::spatial::SpatialContact;
use std::io::Read;

/// JSON Lines read in blocks of whole lines, each block's lines parsed on all threads:
/// lines are independent (a JSON string cannot hold a raw line break), so the records,
/// messages and line numbers are those of the sequential reader.
pub struct JsonlBlocks<R: Read> {
    raw: Option<R>,
    carry: Vec<u8>,
    line: u64,
    consumed: u64,
}

impl<R: Read> JsonlBlocks<R> {
    /// A reader of `input`.
    pub fn new(input: R) -> Self {
        JsonlBlocks {
            raw: Some(input),
            carry: Vec::new(),
            line: 1,
            consumed: 0,
        }
    }
}

impl<R: Read> RecordBlocks for JsonlBlocks<R> {
    fn position(&self) -> u64 {
        self.consumed
    }

    fn next_parts<T: Send>(
        &mut self,
        work: impl Fn(Vec<Record>) -> T + Sync,
    ) -> Result<Option<Vec<T>>> {
        loop {
            if self.carry.len() < BLOCK {
                let want = BLOCK - self.carry.len();
                fill(&mut self.raw, &mut self.carry, want)?;
            }
            if self.carry.is_empty() {
                return Ok(None);
            }
            // A block ends after its last line end; a line longer than a block is read
            // whole, as the sequential reader would.
            let cut = match (&self.raw, memchr::memrchr(b'\n', &self.carry)) {
                (None, _) => self.carry.len(),
                (Some(_), Some(i)) => i + 1,
                (Some(_), None) => {
                    fill(&mut self.raw, &mut self.carry, BLOCK)?;
                    continue;
                }
            };
            let block = take_block(&mut self.carry, cut);
            self.consumed += cut as u64;
            let (parts, next_line) = parse_in_pieces(&block, self.line, |piece, first| {
                let records = parse_jsonl_piece(piece, first);
                (records.len(), work(records))
            });
            self.line = next_line;
            if parts.iter().any(|&(n, _)| n > 0) {
                return Ok(Some(parts.into_iter().map(|(_, part)| part).collect()));
            }
        }
    }
}

/// The records of the JSON Lines in `piece`, whose first line is number `first`.
fn parse_jsonl_piece(piece: &[u8], first: u64) -> Vec<Record> {
    let mut out = Vec::new();
    let ends = memchr::memchr_iter(b'\n', piece).chain(std::iter::once(piece.len()));
    let mut start = 0;
    for (line, end) in (first..).zip(ends) {
        let bytes = &piece[start..end];
        start = end + 1;
        // The typed reader first, on the bytes (serde_json checks UTF-8 inside strings,
        // the only place valid JSON can hold anything but ASCII): a whole-line check and
        // trim only for the lines it leaves to the general reader.
        if let Some(record) = typed_spatial_record(bytes, line) {
            out.push(record);
            continue;
        }
        match std::str::from_utf8(bytes) {
            Err(_) => out.push(Record::planar(
                smol_str::format_smolstr!("line-{line}"),
                Err(format!("line {line}: not valid UTF-8")),
            )),
            Ok(text) if !text.trim().is_empty() => out.push(general_record(text.trim(), line)),
            Ok(_) => {}
        }
    }
    out
}

fn json_number(v: &serde_json::Value, what: &str, line: u64) -> Result<f64, String> {
    match v {
        serde_json::Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| format!("line {line}, field {what}: number out of range")),
        serde_json::Value::String(s) => {
            parse_number(s.as_bytes()).map_err(|e| number_message(line, what, s.as_bytes(), e))
        }
        serde_json::Value::Null => Err(format!("line {line}, field {what}: missing")),
        other => Err(format!("line {line}, field {what}: not a number: {other}")),
    }
}

pub(super) fn json_record(text: &str, line: u64) -> Record {
    typed_spatial_record(text.as_bytes(), line).unwrap_or_else(|| general_record(text, line))
}

/// Any grasp object, through a `serde_json::Value`: every spelling the format allows, and
/// the message for whatever is wrong.
fn general_record(text: &str, line: u64) -> Record {
    let value: Result<serde_json::Value, _> = serde_json::from_str(text);
    let fallback_id = || smol_str::format_smolstr!("line-{line}");
    let value = match value {
        Ok(v) => v,
        Err(e) => {
            return Record::planar(
                fallback_id(),
                Err(format!("line {line}: not valid JSON: {e}")),
            )
        }
    };
    let id = match value.get("id") {
        Some(serde_json::Value::String(s)) => Id::new(s),
        Some(serde_json::Value::Number(n)) => smol_str::format_smolstr!("{n}"),
        _ => fallback_id(),
    };
    if is_spatial(&value) {
        return Record::spatial(id, spatial_contacts(&value, line));
    }
    let cones = (|| {
        let contacts = value
            .get("contacts")
            .and_then(|c| c.as_array())
            .ok_or_else(|| format!("line {line}: missing \"contacts\" array"))?;
        let shared = value.get("mu");
        let mut raw = Vec::with_capacity(contacts.len());
        let mut mus = Vec::with_capacity(contacts.len());
        for (i, c) in contacts.iter().enumerate() {
            let k = i + 1;
            let pair = |key: &str| -> Result<[f64; 2], String> {
                let a = c
                    .get(key)
                    .and_then(|v| v.as_array())
                    .filter(|a| a.len() == 2)
                    .ok_or_else(|| format!("line {line}, contact {k}: \"{key}\" must be [x, y]"))?;
                Ok([
                    json_number(&a[0], &format!("contacts[{i}].{key}[0]"), line)?,
                    json_number(&a[1], &format!("contacts[{i}].{key}[1]"), line)?,
                ])
            };
            let [x, y] = pair("p")?;
            let [nx, ny] = pair("n")?;
            raw.push([x, y, nx, ny]);
            let mu = match (c.get("mu"), shared) {
                (Some(m), _) => json_number(m, &format!("contacts[{i}].mu"), line)?,
                (None, Some(m)) => json_number(m, "mu", line)?,
                (None, None) => {
                    return Err(format!(
                        "line {line}, contact {k}: no mu and no shared \"mu\""
                    ))
                }
            };
            mus.push(mu);
        }
        validate(&raw, &mus).map_err(|e| format!("line {line}: {e}"))
    })();
    Record::planar(id, cones)
}

/// Whether a grasp object is spatial: a contact with a three-coordinate point, or with a
/// key only spatial contacts have.
fn is_spatial(value: &serde_json::Value) -> bool {
    let contacts = value.get("contacts").and_then(|c| c.as_array());
    contacts.is_some_and(|cs| {
        cs.iter().any(|c| {
            let three = c
                .get("p")
                .and_then(|p| p.as_array())
                .is_some_and(|a| a.len() == 3);
            three
                || ["tangents", "sides", "edges", "torsion"]
                    .iter()
                    .any(|k| c.get(k).is_some())
        })
    })
}

/// The contacts of a spatial grasp object in the schema of "Grasps in space": `p`, then
/// `n` with `tangents` or `sides` (8 by default) and `mu` (the contact's, else the
/// grasp's), or `edges` instead; `torsion` for a soft finger. Errors name the line, the
/// contact and the field.
fn spatial_contacts(value: &serde_json::Value, line: u64) -> Result<Vec<SpatialContact>, String> {
    let contacts = value
        .get("contacts")
        .and_then(|c| c.as_array())
        .ok_or_else(|| format!("line {line}: missing \"contacts\" array"))?;
    let shared = value.get("mu");
    let mut out = Vec::with_capacity(contacts.len());
    for (i, c) in contacts.iter().enumerate() {
        let k = i + 1;
        let vector = |v: &serde_json::Value, what: &str| -> Result<[f64; 3], String> {
            let a = v
                .as_array()
                .filter(|a| a.len() == 3)
                .ok_or_else(|| format!("line {line}, contact {k}: \"{what}\" must be [x, y, z]"))?;
            let mut xyz = [0.0; 3];
            for (j, x) in xyz.iter_mut().enumerate() {
                *x = json_number(&a[j], &format!("contacts[{i}].{what}[{j}]"), line)?;
            }
            Ok(xyz)
        };
        let list = |key: &str| -> Result<Option<Vec<[f64; 3]>>, String> {
            let Some(v) = c.get(key) else { return Ok(None) };
            let a = v.as_array().ok_or_else(|| {
                format!("line {line}, contact {k}: \"{key}\" must be a list of [x, y, z]")
            })?;
            let items: Result<Vec<[f64; 3]>, String> = a
                .iter()
                .enumerate()
                .map(|(j, item)| vector(item, &format!("{key}[{j}]")))
                .collect();
            items.map(Some)
        };
        let p = vector(
            c.get("p")
                .ok_or_else(|| format!("line {line}, contact {k}: missing \"p\""))?,
            "p",
        )?;
        let library = |e: forceclosure::spatial::SpatialInputError| {
            format!("line {line}: {}", e.for_contact(k))
        };
        let (edges, tangents, sides) = (list("edges")?, list("tangents")?, c.get("sides"));
        let contact = match (edges, tangents, sides) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                return Err(format!(
                    "line {line}, contact {k}: give \"edges\" or \"n\" with \"tangents\" or \"sides\", not both"
                ))
            }
            (_, Some(_), Some(_)) => {
                return Err(format!("line {line}, contact {k}: give \"tangents\" or \"sides\", not both"))
            }
            (Some(edges), None, None) => SpatialContact::with_forces(p, edges).map_err(library)?,
            (None, tangents, sides) => {
                let n = vector(
                    c.get("n").ok_or_else(|| format!("line {line}, contact {k}: missing \"n\" (or \"edges\")"))?,
                    "n",
                )?;
                let mu = match (c.get("mu"), shared) {
                    (Some(m), _) => json_number(m, &format!("contacts[{i}].mu"), line)?,
                    (None, Some(m)) => json_number(m, "mu", line)?,
                    (None, None) => {
                        return Err(format!("line {line}, contact {k}: no mu and no shared \"mu\""))
                    }
                };
                match (tangents, sides) {
                    (Some(t), _) => SpatialContact::pyramid(p, n, mu, t).map_err(library)?,
                    (None, Some(s)) => {
                        let sides = s
                            .as_u64()
                            .and_then(|s| usize::try_from(s).ok())
                            .filter(|&s| s <= 1 << 16)
                            .ok_or_else(|| {
                                format!("line {line}, contact {k}, field contacts[{i}].sides: expected a whole number of sides, found {s}")
                            })?;
                        SpatialContact::with_sides(p, n, mu, sides).map_err(library)?
                    }
                    (None, None) => SpatialContact::with_sides(p, n, mu, 8).map_err(library)?,
                }
            }
        };
        let contact = match c.get("torsion") {
            Some(g) => {
                let g = json_number(g, &format!("contacts[{i}].torsion"), line)?;
                contact.with_torsion(g).map_err(library)?
            }
            None => contact,
        };
        out.push(contact);
    }
    Ok(out)
}

/// A field that may be absent but, when present, is a `T` (not `null`: the general reader
/// calls a `null` number missing, and says so).
fn present<'de, D: serde::Deserializer<'de>, T: serde::Deserialize<'de>>(
    d: D,
) -> Result<Option<T>, D::Error> {
    T::deserialize(d).map(Some)
}

/// A spatial grasp object as typed fields: numbers as JSON numbers, the id a string.
#[derive(serde::Deserialize)]
struct TypedGrasp {
    #[serde(default, deserialize_with = "present")]
    id: Option<Id>,
    #[serde(default, deserialize_with = "present")]
    mu: Option<f64>,
    contacts: Vec<TypedContact>,
}

#[derive(serde::Deserialize)]
struct TypedContact {
    p: [f64; 3],
    #[serde(default, deserialize_with = "present")]
    n: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "present")]
    tangents: Option<Vec<[f64; 3]>>,
    #[serde(default, deserialize_with = "present")]
    sides: Option<u64>,
    #[serde(default, deserialize_with = "present")]
    edges: Option<Vec<[f64; 3]>>,
    #[serde(default, deserialize_with = "present")]
    torsion: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    mu: Option<f64>,
}

/// The common case of a spatial row, read straight into typed fields instead of a
/// `serde_json::Value` tree (about a thousand small allocations for 32 tangents): only a
/// row the general reader accepts the same way, with the same contacts. Anything else
/// (a number written as a string, `null`, a numeric id, a bad value, a duplicate key)
/// returns `None`, and the general reader reads the line and names what is wrong.
fn typed_spatial_record(text: &[u8], line: u64) -> Option<Record> {
    // Only lines whose first point has three coordinates (a glance, not a parse: a
    // planar line costs one search).
    let after = &text[memchr::memmem::find(text, b"\"p\"")? + 3..];
    let open = memchr::memchr(b'[', after)?;
    let close = memchr::memchr(b']', &after[open..])?;
    if memchr::memchr_iter(b',', &after[open..open + close]).count() != 2 {
        return None;
    }
    let g: TypedGrasp = serde_json::from_slice(text).ok()?;
    if g.contacts.is_empty() {
        return None;
    }
    let id =
        g.id.unwrap_or_else(|| smol_str::format_smolstr!("line-{line}"));
    let mut contacts = Vec::with_capacity(g.contacts.len());
    for c in g.contacts {
        let contact = match (c.edges, c.tangents, c.sides) {
            (Some(edges), None, None) => SpatialContact::with_forces(c.p, edges).ok()?,
            (None, tangents, sides) => {
                let mu = c.mu.or(g.mu)?;
                match (tangents, sides) {
                    (Some(t), None) => SpatialContact::pyramid(c.p, c.n?, mu, t).ok()?,
                    (None, Some(k)) if k <= 1 << 16 => {
                        SpatialContact::with_sides(c.p, c.n?, mu, usize::try_from(k).ok()?).ok()?
                    }
                    (None, None) => SpatialContact::with_sides(c.p, c.n?, mu, 8).ok()?,
                    _ => return None,
                }
            }
            _ => return None,
        };
        let contact = match c.torsion {
            Some(g) => contact.with_torsion(g).ok()?,
            None => contact,
        };
        contacts.push(contact);
    }
    Some(Record::spatial(id, Ok(contacts)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The typed reader accepts a line only as the general reader reads it: the same id
    /// and the same contacts; every other line it leaves to the general reader.
    #[test]
    fn the_typed_reader_agrees_with_the_general_one() {
        let t = "[[1,0,0],[-1,0,0],[0,1,0],[0,-1,0]]";
        let lines = [
            format!(r#"{{"id":"a","mu":0.5,"contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t}}},{{"p":[0,0,1],"n":[0,0,-1],"sides":6,"torsion":0.5}}]}}"#),
            format!(r#"{{"mu":0.5,"contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t},"mu":0.25}},{{"p":[1,2,3],"edges":[[0,0,1],[1,0,1]],"n":[1,1,1]}}]}}"#),
            format!(r#"{{"id":"s","mu":"0.5","contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t}}}]}}"#),
            format!(r#"{{"id":7,"mu":0.5,"contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t}}}]}}"#),
            format!(r#"{{"id":"nul","mu":null,"contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t}}}]}}"#),
            format!(r#"{{"id":"dup","mu":0.5,"mu":0.7,"contacts":[{{"p":[0,0,0],"n":[0,0,1],"tangents":{t}}}]}}"#),
            r#"{"id":"empty","mu":0.5,"contacts":[],"tangents":1}"#.to_string(),
            r#"{"id":"float-sides","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4.0}]}"#.to_string(),
            r#"{"id":"both","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4,"tangents":[[1,0,0]]}]}"#.to_string(),
            r#"{"id":"zero","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,0],"sides":4}]}"#.to_string(),
            r#"{"id":"nomu","contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4}]}"#.to_string(),
            r#"{"id":"big","mu":0.5,"contacts":[{"p":[1e308,-0.0,123456789012345678901234567890],"n":[0,0,1],"sides":3}]}"#.to_string(),
            r#"{"id":"planar","mu":0.5,"contacts":[{"p":[0,0],"n":[0,1]}],"sides":3}"#.to_string(),
        ];
        let mut typed = 0;
        for (k, text) in lines.iter().enumerate() {
            let general = general_record(text, k as u64 + 1);
            if let Some(fast) = typed_spatial_record(text.as_bytes(), k as u64 + 1) {
                typed += 1;
                assert_eq!(fast.id, general.id, "{text}");
                assert_eq!(fast.spatial, general.spatial, "{text}");
                assert!(general.cones.is_ok(), "{text}");
            }
        }
        // The three well-formed rows with numbers as numbers, and the big one.
        assert_eq!(typed, 3);
    }
}
