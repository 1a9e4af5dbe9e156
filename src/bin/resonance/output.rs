//! Where results go: CSV to a file or stdout, JSON and text to stdout, and a spinner on
//! stderr while a long computation runs (only on a terminal, never in pipes or CI logs).

use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::mpsc;
use std::thread;
use std::time::Duration;

use resonance::Table;

use crate::failure::Outcome;

/// Writes `table` as CSV to `path`, or to stdout for `-`.
pub fn csv(table: &dyn Table, path: &Path) -> Outcome {
    if path == Path::new("-") {
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        table.write_csv_to(&mut out)?;
        out.flush()?;
        return Ok(());
    }
    let file = std::fs::File::create(path).map_err(|source| resonance::Error::Io {
        path: path.display().to_string(),
        source,
    })?;
    table.write_csv_to(&mut std::io::BufWriter::new(file))?;
    Ok(())
}

/// Prints `text` to stdout.
pub fn print(text: &str) -> Outcome {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    if !text.ends_with('\n') {
        out.write_all(b"\n")?;
    }
    out.flush()?;
    Ok(())
}

/// Whether stderr is a person's terminal (not a pipe, a file or a CI log).
pub fn interactive() -> bool {
    std::io::stderr().is_terminal() && std::env::var_os("CI").is_none()
}

/// Runs `work`, showing a spinner with `message` on a terminal if it takes longer than
/// about a second.
pub fn busy<T>(message: &str, work: impl FnOnce() -> T) -> T {
    if !interactive() {
        return work();
    }
    let (done, wait) = mpsc::channel::<()>();
    let message = message.to_string();
    let spinner = thread::spawn(move || {
        if wait.recv_timeout(Duration::from_secs(1)).is_ok() {
            return;
        }
        let bar = indicatif::ProgressBar::new_spinner().with_message(message);
        bar.enable_steady_tick(Duration::from_millis(100));
        let _ = wait.recv();
        bar.finish_and_clear();
    });
    let result = work();
    let _ = done.send(());
    let _ = spinner.join();
    result
}
