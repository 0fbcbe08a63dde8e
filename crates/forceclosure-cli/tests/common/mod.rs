//! What the command-line tests share: running a subcommand and reading what it printed.

use assert_cmd::Command;

/// `forceclosure SUBCOMMAND ARGS...`: the exit status, stdout and stderr.
pub fn run(subcommand: &str, args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::cargo_bin("forceclosure")
        .unwrap()
        .arg(subcommand)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}
