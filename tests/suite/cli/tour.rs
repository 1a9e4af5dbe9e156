//! `resonance tour`: the library's tour and an index page that shows every picture.

use super::{png_size, run_ok, temp};

#[test]
fn the_tour_writes_every_stop_and_an_index_showing_them() {
    let dir = temp("tour");
    let (out, _) = run_ok(&["tour", "--out", dir.to_str().unwrap()]);
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let report_lines: Vec<&str> = out.lines().collect();
    assert!(report_lines.last().unwrap().contains("index.html"), "{out}");
    for entry in resonance::systems::list() {
        let drawing = dir.join(format!("{}.png", entry.name));
        assert!(drawing.exists(), "{}", drawing.display());
        let gif = std::fs::read(dir.join(format!("{}.gif", entry.name))).unwrap();
        assert!(gif.starts_with(b"GIF89a"), "{}.gif", entry.name);
        assert_eq!((gif[6], gif[8]), (144, 44), "400x300 frames"); // little-endian 400, 300
        assert!(
            index.contains(&format!("src=\"{}.gif\"", entry.name)),
            "{}",
            entry.name
        );
        let history = format!("{}-time-history.png", entry.name);
        assert!(
            index.contains(&format!("src=\"{}.png\"", entry.name)),
            "{}",
            entry.name
        );
        assert!(index.contains(&format!("src=\"{history}\"")), "{history}");
        let (w, h) = png_size(&dir.join(&history));
        assert!(w >= 400 && h >= 300, "{history}: {w}x{h}");
        assert!(out
            .lines()
            .any(|l| l.starts_with(&format!("{}  ", entry.name))));
    }
    assert!(index.starts_with("<!DOCTYPE html>") && index.trim_end().ends_with("</html>"));
}
