//! `resonance list`: the registry of built-in systems, in the course's order.

use crate::cli::ListArgs;
use crate::failure::Outcome;
use crate::output;

/// Prints one line per built-in system: its name, two spaces and its description (or the
/// name alone with `--names`).
pub fn run(args: &ListArgs) -> Outcome {
    let lines: Vec<String> = resonance::systems::list()
        .iter()
        .map(|e| {
            if args.names {
                e.name.to_string()
            } else {
                format!("{}  {}", e.name, e.description)
            }
        })
        .collect();
    output::print(&lines.join("\n"))
}
