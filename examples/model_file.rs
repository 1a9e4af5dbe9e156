//! A model file read, derived and simulated: the pictures of the guide's model-file chapter
//! and the README (`cargo run --example model_file`).

use resonance::model_file::{DeriveOptions, ModelFile};
use resonance::prelude::*;
use resonance::sym::Textbook;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = ModelFile::read("models/sprung-pendulum.toml")?;
    let options = DeriveOptions {
        about: vec![("theta".into(), 0.0)],
        allow_non_equilibrium: false,
    };
    let derived = model.derive(&options)?;
    println!("{}", derived.to_text());
    println!("{}", derived.to_latex(Textbook::default()));
    // The nonlinear derived system, driven by its generalized force T0 cos(w t).
    let mut sys = model.system()?;
    let t = sys.free_response(20.0)?;
    std::fs::create_dir_all("docs/images/model-files")?;
    t.time_history(&["theta", "bob_x"])?
        .title("sprung-pendulum: response")
        .save("docs/images/model-files/sprung-pendulum.png")?;
    Ok(())
}
