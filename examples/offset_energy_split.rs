//! Where the kinetic energy has gone at the end of the crush (diagnostic for
//! docs/model.md 9.2): rails with the barrier-edge path, bumper part (hinge
//! work and its kinetic energy), tyres, lateral catches and dampers, as a
//! share of the initial kinetic energy, full frontal and offset, free rolling.
//! `cargo run --release --example offset_energy_split [name=value ...]`
//! (any plant parameter by its FMU name, e.g. `Izzb`, `lo`, `bumper_hinge_moment`,
//! `edge_force_max`, overrides the defaults: `VehicleParams::set`).
use vdcs_crash::physics::plant::Plant;
use vdcs_crash::physics::vehicle::{ix, Inputs};
use vdcs_crash::physics::{Scenario, VehicleParams};

/// Energy accounts reported, with their state index.
const ACCOUNTS: [(&str, usize); 5] = [
    ("rails+edge", ix::E_RAIL),
    ("bumper part", ix::E_BUMPER),
    ("tyres", ix::E_TYRE),
    ("lateral catch", ix::E_LAT),
    ("dampers", ix::E_DAMP),
];

fn override_params(p: &mut VehicleParams, args: &[String]) -> Result<(), String> {
    for a in args {
        let (n, v) = a
            .split_once('=')
            .ok_or(format!("{a}: expected name=value"))?;
        let x: f64 = v.parse().map_err(|e| format!("{a}: {e}"))?;
        p.set(n, x)?;
    }
    Ok(p.validate()?)
}

/// Energy accounts (J) and crush at the largest crush of the crash.
fn split_at_max_crush(p: VehicleParams) -> Result<(f64, [f64; 5]), String> {
    let mut pl = Plant::new(p, 0.0)?;
    let mut best = (0.0, [0.0; 5]);
    for _ in 0..300 {
        pl.step(Inputs::default(), 1e-3)
            .map_err(|e| format!("{e:?}"))?;
        let o = pl.outputs();
        if o.contact && o.front_crush > best.0 {
            best = (o.front_crush, ACCOUNTS.map(|(_, k)| pl.y[k]));
        }
    }
    Ok(best)
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // shares in % of the initial kinetic energy
    let names: Vec<String> = ACCOUNTS.iter().map(|a| format!("{} %", a.0)).collect();
    println!("| v km/h | scenario | crush m | {} |", names.join(" | "));
    println!("| --- | --- | --- |{}", " --- |".repeat(ACCOUNTS.len()));
    for v in [25.0, 40.0, 55.0, 70.0, 85.0] {
        for scenario in [Scenario::Full, Scenario::Offset] {
            let mut p = VehicleParams {
                v0: v / 3.6,
                d0: 0.01,
                scenario,
                ..Default::default()
            };
            override_params(&mut p, &args)?;
            let ke0 = 0.5 * p.m * p.v0 * p.v0;
            let (crush, e) = split_at_max_crush(p)?;
            let shares: Vec<String> = e
                .iter()
                .map(|x| format!("{:.1}", 100.0 * x / ke0))
                .collect();
            println!(
                "| {v} | {scenario:?} | {crush:.3} | {} |",
                shares.join(" | ")
            );
        }
    }
    Ok(())
}
