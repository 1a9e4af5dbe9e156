//! `resonance tour`: the library's tour (every built-in system drawn at an instructive
//! moment of an instructive run, with its time history) and an `index.html` page that
//! shows them all, to open in a browser.

use std::path::Path;

use resonance::tour::TourReport;

use crate::cli::TourArgs;
use crate::failure::{Failure, Outcome};
use crate::{animate, output};

/// Frames per second and size of the tour's animations: enough to follow the course's
/// motions, small enough to write fourteen of them quickly (and keep the page light).
const TOUR_FPS: u32 = 8;
const TOUR_SIZE: (u32, u32) = (400, 300);

/// Writes the tour into `--out` and lists what it wrote.
pub fn run(args: &TourArgs) -> Outcome {
    let dir = &args.out;
    let writable = |e: resonance::Error| match e {
        resonance::Error::Io { .. } => Failure::from(e).todo(format!(
            "check that {} can be created and written to, or give another folder with --out",
            dir.display()
        )),
        e => Failure::from(e),
    };
    // Each stop's run is animated as it comes: the tour runs every system once.
    let mut failure = None;
    let report = output::busy("drawing the tour", || {
        resonance::tour::write_with(dir, |sys, trajectory, stop| {
            let path = dir.join(format!("{}.gif", stop.system));
            if let Err(f) =
                animate::configuration(sys, trajectory, &path, TOUR_FPS, Some(TOUR_SIZE))
            {
                failure.get_or_insert(f);
            }
            Ok(())
        })
    })
    .map_err(writable)?;
    if let Some(f) = failure {
        return Err(f);
    }
    let index = dir.join("index.html");
    std::fs::write(&index, page(&report, dir)).map_err(|source| {
        writable(resonance::Error::Io {
            path: index.display().to_string(),
            source,
        })
    })?;
    let mut lines: Vec<String> = report
        .stops
        .iter()
        .map(|s| format!("{}  {}", s.system, s.run))
        .collect();
    lines.push(format!(
        "wrote {} pictures, {} animations and {} into {}",
        report.files().count(),
        report.stops.len(),
        index.display(),
        dir.display()
    ));
    output::print(&lines.join("\n"))
}

/// The index page: one section per system with its run, drawing and time history, the
/// pictures referred to by their names in the same folder.
fn page(report: &TourReport, dir: &Path) -> String {
    let file = |p: &Path| {
        let name = p.strip_prefix(dir).unwrap_or(p);
        escape(&name.display().to_string())
    };
    let mut sections = String::new();
    for stop in &report.stops {
        let name = escape(stop.system);
        sections.push_str(&format!(
            "<section id=\"{name}\">\n<h2>{name}</h2>\n<p>{}</p>\n<div class=\"pictures\">\n<img class=\"small\" src=\"{name}.gif\" alt=\"{name}: animation of the run\">\n<img class=\"small\" src=\"{}\" alt=\"{name}: configuration drawing\">\n<img src=\"{}\" alt=\"{name}: time history\">\n</div>\n</section>\n",
            escape(stop.run),
            file(&stop.drawing),
            file(&stop.time_history),
        ));
    }
    let contents: Vec<String> = report
        .stops
        .iter()
        .map(|s| format!("<a href=\"#{0}\">{0}</a>", escape(s.system)))
        .collect();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>resonance: a tour of the built-in systems</title>\n<style>\nbody {{ font-family: sans-serif; max-width: 1400px; margin: 0 auto; padding: 1em; color: #222; }}\nnav a {{ margin-right: 1em; }}\n.pictures {{ display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }}\n.pictures img {{ max-width: 100%; height: auto; border: 1px solid #ddd; }}\n.pictures img.small {{ max-width: 420px; }}\n</style>\n</head>\n<body>\n<h1>A tour of the built-in systems</h1>\n<p>Each system of <code>resonance list</code>, animated over an instructive run, drawn at an instructive moment of it, with the run's time history. Written by <code>resonance tour</code>.</p>\n<nav>{}</nav>\n{sections}</body>\n</html>\n",
        contents.join("\n")
    )
}

/// `text` with the characters HTML gives a meaning escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
