//! Hostile files for `check`, each with its exact expected output; interrupts and pipes.

use assert_cmd::Command;
use std::io::Write;

const HEADER: &str = "id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y";
/// The triangle of the examples: force closure.
const T: &str = "0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1";

fn check(input: impl Into<Vec<u8>>) -> (Option<i32>, String, String) {
    let out = Command::cargo_bin("forceclosure")
        .unwrap()
        .args(["check", "-"])
        .write_stdin(input.into())
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn ok(input: impl Into<Vec<u8>>, expected: &str) {
    let (code, out, err) = check(input);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(out, format!("id,force_closure,message\n{expected}"));
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn byte_order_mark() {
    ok(format!("\u{feff}{HEADER}\na,{T}\n"), "a,true,\n");
}

#[test]
fn crlf_line_ends_and_blank_lines() {
    ok(
        format!("{HEADER}\r\na,{T}\r\n\r\n\nb,{T}\r\n"),
        "a,true,\nb,true,\n",
    );
}

#[test]
fn quoted_fields() {
    ok(
        format!("{HEADER}\n\"a,1\",\"0.3\",\"10\",2,0,1,11,4,-1,-1,9,4,1,-1\n"),
        "\"a,1\",true,\n",
    );
}

#[test]
fn trailing_separator_on_a_row() {
    ok(
        format!("{HEADER}\na,{T},\nb,{T}\n"),
        "a,error,\"line 2: expected 14 fields as in the header, found 15\"\nb,true,\n",
    );
}

#[test]
fn trailing_separator_everywhere_is_an_extra_empty_column() {
    ok(format!("{HEADER},\na,{T},\n"), "a,true,\n");
}

#[test]
fn a_ten_megabyte_line() {
    let long = "7".repeat(10 << 20);
    ok(
        format!("{HEADER}\na,0.3,{long},2,0,1,11,4,-1,-1,9,4,1,-1\nb,{T}\n"),
        &format!(
            "a,error,\"line 2, field p1x: {} is out of the range of f64\"\nb,true,\n",
            format!("{:?}... ({} bytes)", "7".repeat(40), 10 << 20).replace('"', "\"\"")
        ),
    );
}

#[test]
fn non_utf8_bytes() {
    let mut input = format!("{HEADER}\n").into_bytes();
    input.extend_from_slice(b"a\xff,0.3,\xfe\xfd,2,0,1,11,4,-1,-1,9,4,1,-1\n");
    input.extend_from_slice(format!("b,{T}\n").as_bytes());
    ok(
        input,
        "a\u{fffd},error,\"line 2, field p1x: not a number: \"\"\u{fffd}\u{fffd}\"\"\"\nb,true,\n",
    );
}

#[test]
fn numbers_that_overflow_and_spelled_infinities() {
    ok(
        format!("{HEADER}\na,1e400,10,2,0,1,11,4,-1,-1,9,4,1,-1\nb,inf,10,2,0,1,11,4,-1,-1,9,4,1,-1\nc,0.3,10,2,0,-1e309,11,4,-1,-1,9,4,1,-1\n"),
        "a,error,\"line 2, field mu: \"\"1e400\"\" is out of the range of f64\"\n\
         b,error,line 3: friction coefficient mu (mu): is infinite (inf)\n\
         c,error,\"line 4, field n1y: \"\"-1e309\"\" is out of the range of f64\"\n",
    );
}

#[test]
fn hex_and_locale_numbers() {
    ok(
        format!("{HEADER}\na,0x1p3,10,2,0,1,11,4,-1,-1,9,4,1,-1\nb,\"0,3\",10,2,0,1,11,4,-1,-1,9,4,1,-1\nc,0.3,1_000,2,0,1,11,4,-1,-1,9,4,1,-1\n"),
        "a,error,\"line 2, field mu: not a number: \"\"0x1p3\"\"\"\n\
         b,error,\"line 3, field mu: not a number: \"\"0,3\"\"\"\n\
         c,error,\"line 4, field p1x: not a number: \"\"1_000\"\"\"\n",
    );
}

#[test]
fn duplicated_ids_are_all_kept() {
    ok(
        format!("{HEADER}\na,{T}\na,0,10,2,0,1,11,4,-1,-1,9,4,1,-1\n"),
        "a,true,\na,false,\n",
    );
}

#[test]
fn header_with_missing_or_extra_columns() {
    let (code, out, err) = check("id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x\nx,1,2,3,4,5,6,7,8\n");
    assert_eq!((code, out.as_str()), (Some(1), ""));
    assert!(
        err.contains("the header has columns for contact 2 but not n2y"),
        "{err}"
    );
    let (code, _, err) = check("id,p1x,p1y,n1x,n1y\nx,1,2,3,4\n");
    assert_eq!(code, Some(1));
    assert!(err.contains("no mu column"), "{err}");
    ok(format!("extra1,{HEADER},extra2\nq,a,{T},r\n"), "a,true,\n");
}

#[test]
fn truncated_last_line() {
    ok(
        format!("{HEADER}\na,{T}\nb,0.3,10,2,0"),
        "a,true,\nb,error,\"line 3: expected 14 fields as in the header, found 5\"\n",
    );
}

#[test]
fn empty_file() {
    let (code, out, err) = check("");
    assert_eq!((code, out.as_str()), (Some(1), ""));
    assert!(err.contains("no recognisable header"), "{err}");
}

#[test]
fn a_directory() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("forceclosure")
        .unwrap()
        .args(["check", dir.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is a directory, not a grasp file"));
}

fn big_file(rows: usize) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".csv").tempfile().unwrap();
    writeln!(f, "{HEADER}").unwrap();
    for i in 0..rows {
        writeln!(f, "g{i},{T}").unwrap();
    }
    f.flush().unwrap();
    f
}

#[test]
fn a_file_deleted_while_being_read() {
    let f = big_file(200_000);
    let path = f.path().to_owned();
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("forceclosure"))
        .args(["check", path.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(20));
    drop(f); // deletes the file
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    match out.status.code() {
        // Opened before the deletion: Unix keeps the data, every row is there.
        Some(0) => assert_eq!(
            String::from_utf8_lossy(&out.stdout).lines().count(),
            200_001
        ),
        // Deleted before it was opened.
        Some(1) => assert!(err.contains("cannot open"), "{err}"),
        other => panic!("exit {other:?}: {err}"),
    }
}

#[test]
fn sigint_stops_cleanly_with_a_message() {
    let f = big_file(3_000_000);
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("forceclosure"))
        .args(["check", f.path().to_str().unwrap(), "--threads", "1"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let status = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    let text = String::from_utf8_lossy(&out.stdout);
    let rows = text.lines().count().saturating_sub(1);
    if out.status.code() == Some(130) {
        assert!(
            err.contains(&format!("interrupted after {rows} grasps")),
            "{err}"
        );
        assert!(
            text.lines().skip(1).all(|l| l.ends_with(",true,")),
            "a partial row was written"
        );
    } else {
        // The run finished before the signal arrived.
        assert_eq!(out.status.code(), Some(0), "{err}");
        assert_eq!(rows, 3_000_000);
    }
}

#[test]
fn sigpipe_when_piped_into_head_exits_quietly() {
    let f = big_file(300_000);
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "{} check {} | head -n 3; echo \"status ${{PIPESTATUS:-0}}\"",
            assert_cmd::cargo::cargo_bin("forceclosure").display(),
            f.path().display()
        ))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("id,force_closure,message\ng0,true,\ng1,true,\n"),
        "{text}"
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked") && !err.contains("error"), "{err}");
}

#[test]
fn messages_name_physical_lines_past_blank_and_crlf_lines() {
    ok(
        format!("{HEADER}\n\na,1,2\n\n\nb,1,2\nc,1\r\nd,1\r\n\r\ne,1\n"),
        "a,error,\"line 3: expected 14 fields as in the header, found 3\"\n\
         b,error,\"line 6: expected 14 fields as in the header, found 3\"\n\
         c,error,\"line 7: expected 14 fields as in the header, found 2\"\n\
         d,error,\"line 8: expected 14 fields as in the header, found 2\"\n\
         e,error,\"line 10: expected 14 fields as in the header, found 2\"\n",
    );
    // The same after a quoted field, which the reader parses in one sequential pass.
    ok(
        format!("{HEADER}\n\"q\",{T}\n\na,1,2\r\n\r\nb,1\n"),
        "q,true,\n\
         a,error,\"line 4: expected 14 fields as in the header, found 3\"\n\
         b,error,\"line 6: expected 14 fields as in the header, found 2\"\n",
    );
}

#[test]
fn carriage_returns_alone_end_lines_too() {
    ok(
        format!("{HEADER}\ra,{T}\rb,0,1\r"),
        "a,true,\nb,error,\"line 1: expected 14 fields as in the header, found 3\"\n",
    );
}

/// Header names match in any letter case; the block reader and the sequential one (a
/// quoted field switches to it) agree.
#[test]
fn header_names_in_any_letter_case() {
    let upper = HEADER.to_ascii_uppercase();
    ok(format!("{upper}\na,{T}\n"), "a,true,\n");
    ok(format!("{upper}\n\"a\",{T}\n"), "a,true,\n");
    let mixed = HEADER.replace("p2x", "P2x").replace("mu", "Mu");
    ok(format!("{mixed}\na,{T}\n"), "a,true,\n");
}

/// A shared `mu` beside per-contact `mu1 ... mu3` used to be settled silently in favour of
/// the per-contact columns: now the header is refused, naming the columns.
#[test]
fn shared_and_per_contact_mu_together_are_refused() {
    let header = HEADER.replace("id,mu,", "id,mu,mu1,mu2,mu3,");
    let (code, out, err) = check(format!(
        "{header}\na,0.3,1,1,1,10,2,0,1,11,4,-1,-1,9,4,1,-1\n"
    ));
    assert_eq!(code, Some(1), "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains("both a shared mu column and per-contact mu1, mu2, mu3 columns"),
        "{err}"
    );
    // One per-contact column is enough to conflict.
    let header = HEADER.replace("id,mu,", "id,mu,mu2,");
    let (code, _, err) = check(format!("{header}\na,0.3,1,{T}\n"));
    assert_eq!(code, Some(1));
    assert!(err.contains("per-contact mu2 columns"), "{err}");
}

/// Two columns of one name (in any letter case) are refused, naming both fields.
#[test]
fn a_column_named_twice_is_refused() {
    let header = HEADER.replace("p1y", "P1X");
    let (code, _, err) = check(format!("{header}\na,{T}\n"));
    assert_eq!(code, Some(1));
    assert!(
        err.contains("the column p1x twice (fields 3 and 4"),
        "{err}"
    );
}
