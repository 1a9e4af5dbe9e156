//! Writes the model file of an n-link pendulum: `cargo run --example n_link_pendulum -- 4
//! four-link.toml` (N defaults to 3, the file to stdout), ready for `ModelFile::read` or
//! `resonance derive`.

use std::io::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: usize = match args.next() {
        Some(n) => n
            .parse()
            .map_err(|_| format!("N must be a whole number of links, not '{n}'"))?,
        None => 3,
    };
    let text = resonance::model_file::n_link_pendulum(n)?;
    match args.next() {
        Some(path) => std::fs::write(&path, text)?,
        None => std::io::stdout().write_all(text.as_bytes())?,
    }
    Ok(())
}
