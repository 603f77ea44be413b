//! `cargo run --release -p flightgen-mpc-example [-- DIR]`: the 747's
//! closed-loop pitch-attitude step under NMPC (docs/mpc.md); writes
//! `DIR/mpc-closed-loop.png` and `.csv` (DIR defaults to `target/`).

use std::path::PathBuf;

use flightgen_mpc_example::closed_loop::{b747, run, Scenario};
use flightgen_mpc_example::plot;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target".to_owned()),
    );
    std::fs::create_dir_all(&dir)?;
    let aircraft = b747()?;
    let scenario = Scenario::pitch_step(&aircraft);
    let started = std::time::Instant::now();
    let samples = run(&aircraft, &scenario)?;
    let elapsed = started.elapsed();
    let iterations: usize = samples.iter().map(|s| s.iterations).sum();
    let unconverged = samples.iter().filter(|s| !s.converged).count();
    println!(
        "{} MPC steps in {:.3} s ({:.0} µs per step, {:.1} PANOC iterations per step, {unconverged} not converged)",
        samples.len(),
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e6 / samples.len() as f64,
        iterations as f64 / samples.len() as f64
    );
    if let Some(last) = samples.last() {
        println!(
            "at t = {:.1} s: θ = {:.3}° (command {:.3}°), V = {:.2} m/s, h = {:.1} m, δe = {:.3}°, δT = {:.4}",
            last.t_s,
            last.theta_rad.to_degrees(),
            last.theta_ref_rad.to_degrees(),
            last.speed_m_s,
            last.altitude_m,
            last.elevator_rad.to_degrees(),
            last.throttle
        );
    }
    let (png, csv) = (
        dir.join("mpc-closed-loop.png"),
        dir.join("mpc-closed-loop.csv"),
    );
    std::fs::write(&csv, plot::csv(&samples))?;
    plot::png(&samples, &png)?;
    println!("wrote {} and {}", png.display(), csv.display());
    Ok(())
}
