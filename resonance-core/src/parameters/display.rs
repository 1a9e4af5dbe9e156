//! The lines a printed system shows for its named values.

use super::{Group, Parameters};

impl Parameters {
    /// Lines `name = value [unit]` of one group, as the printed system shows them.
    pub(crate) fn display_lines(&self, group: Group) -> Vec<String> {
        let unit = |u: Option<String>| u.map(|u| format!(" [{u}]")).unwrap_or_default();
        match group {
            Group::Measurement => {
                let values = self.measure_now();
                self.measurements
                    .iter()
                    .zip(values)
                    .map(|(m, v)| format!("{} = {v:.5}{}", m.name, unit(m.unit.clone())))
                    .collect()
            }
            Group::Speed => self
                .speeds
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let coordinate = self.coordinates.get(i).map_or("?", |c| c.name.as_str());
                    format!(
                        "{} = d({coordinate})/dt = {:.5}{}",
                        s.name,
                        s.value,
                        unit(self.speed_unit(i))
                    )
                })
                .collect(),
            g => self
                .list(g)
                .iter()
                .map(|n| format!("{} = {:.5}{}", n.name, n.value, unit(n.unit.clone())))
                .collect(),
        }
    }
}
