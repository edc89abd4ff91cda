//! Issue 7's one-operation target: `drillstring td COPY --model stiff
//! --json --no-plots` on one-operation copies of the embedded example
//! (the extended-reach well, bit at 22,840 ft, 1 m mesh), each a whole run
//! of the command — reading the case, building the model, the solve, the
//! JSON — as a user times it. The solve of one operation runs on one
//! thread; `RAYON_NUM_THREADS=1` keeps the rest there too.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::process::Command;

/// The embedded example's case text.
const EXAMPLE: &str = include_str!("../../../examples/er-well.toml");

/// The example's `[[operations]]` blocks, each with its name.
fn operations() -> Vec<(String, String)> {
    let start = EXAMPLE.find("[[operations]]").expect("the example has operations");
    let end = EXAMPLE[start..].find("\n[broomstick]").map_or(EXAMPLE.len(), |e| start + e);
    EXAMPLE[start..end]
        .split("[[operations]]")
        .filter(|block| !block.trim().is_empty())
        .map(|block| {
            let name = block.lines().find_map(|l| l.trim().strip_prefix("name = ")).expect("each operation is named").trim_matches('"').to_string();
            // Comments between blocks belong to the next one: dropped.
            let body: String = block.lines().filter(|l| !l.trim_start().starts_with('#')).map(|l| format!("{l}\n")).collect();
            (name, format!("[[operations]]{body}"))
        })
        .collect()
}

/// A copy of the example with `operation` its only one (and without its
/// broomstick table, which names the others).
fn one_operation_case(operation: &str) -> String {
    let start = EXAMPLE.find("[[operations]]").expect("the example has operations");
    let end = EXAMPLE[start..].find("\n[broomstick]").map_or(EXAMPLE.len(), |e| start + e);
    // After the broomstick table: the next table, if any.
    let rest = EXAMPLE[end + 1..].find("\n[").map_or("", |e| &EXAMPLE[end + 1 + e..]);
    format!("{}{operation}{rest}", &EXAMPLE[..start])
}

fn run(case: &Path, out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_drillstring"))
        .args(["td", case.to_str().expect("a UTF-8 path"), "--model", "stiff", "--json", "--no-plots", "--out", out.to_str().expect("a UTF-8 path")])
        .env("RAYON_NUM_THREADS", "1")
        .stdout(std::process::Stdio::null())
        .status()
        .expect("the binary runs");
    assert!(status.success(), "td failed on {}", case.display());
}

fn benches(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("drillstring-one-operation-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let mut g = c.benchmark_group("td_stiff_example_22840ft");
    g.sample_size(10);
    for (name, block) in operations() {
        let slug: String = name.to_lowercase().chars().map(|ch| if ch.is_ascii_alphanumeric() { ch } else { '_' }).collect();
        let case = dir.join(format!("{slug}.toml"));
        std::fs::write(&case, one_operation_case(&block)).expect("the copy is written");
        g.bench_function(slug, |bench| bench.iter(|| run(&case, &dir)));
    }
    g.finish();
    std::fs::remove_dir_all(&dir).ok();
}

criterion_group!(one_operation, benches);
criterion_main!(one_operation);
