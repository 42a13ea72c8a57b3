//! `run N [upto] [pre yes|no] [post yes|no]` (run.html) and the output of a run: thermo
//! lines, dump frames and LIGGGHTS's end-of-run summary.

use crate::commands::restart::write_snapshot;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::numfmt::format_g;
use crate::deck::source::SourceMap;
use crate::deck::variables::Variables;
use crate::engine::fix::Message;
use crate::engine::run::{RunOptions, RunOutput, RunSummary};
use crate::engine::Simulation;
use crate::output::console::Console;
use crate::output::dump::Dumps;
use crate::output::restart::{Restored, Schedule};
use crate::output::thermo::Thermo;
use crate::session::{Mode, Session};

/// Writes what a run reports: thermo lines, dump frames, and warnings as they happen (so that
/// in the log they stand before the thermo line of their step, as in LIGGGHTS's).
struct Printer<'a> {
    console: &'a mut Console,
    thermo: &'a Thermo,
    dumps: &'a mut Dumps,
    vars: &'a Variables,
    sources: &'a SourceMap,
    /// `restart N FILE...`.
    restart: &'a mut Schedule,
    /// Fix states still waiting after read_restart (kept in snapshots written meanwhile).
    restored: Option<&'a Restored>,
    /// Warnings printed.
    warned: usize,
}

impl Printer<'_> {
    /// Thermo prints every N steps and at the last step of a run.
    fn thermo_due(&self, sim: &Simulation, last: bool) -> bool {
        last || (self.thermo.every > 0 && sim.step % self.thermo.every as i64 == 0)
    }
}

impl RunOutput for Printer<'_> {
    fn due(&self, sim: &Simulation, last: bool) -> bool {
        self.thermo_due(sim, last) || self.dumps.due(sim.step) || self.restart.due(sim.step)
    }

    fn write(&mut self, sim: &Simulation, first: bool, last: bool) -> Result<(), Diagnostic> {
        if first {
            self.console.line(&self.thermo.header());
        }
        if first || self.thermo_due(sim, last) {
            let line = self
                .thermo
                .line(sim, self.vars)
                .map_err(Diagnostic::error)?;
            self.console.line(&line);
        }
        if first {
            self.dumps.setup(sim, self.vars)
        } else {
            self.dumps.write_due(sim, self.vars)?;
            // A run a signal stops (crate::stop) ends with a snapshot of its last step too,
            // when the deck writes snapshots, so that it continues from where it stopped.
            let stopped = last && crate::stop::requested().is_some();
            if self.restart.due(sim.step) || (stopped && self.restart.on()) {
                let path = self.restart.take_file(sim.step);
                write_snapshot(sim, self.sources, self.restored, &path)
                    .map_err(Diagnostic::error)?;
                if stopped {
                    let stop = format!("Wrote restart file {path} at step {}", sim.step);
                    self.console.line(&stop);
                }
            }
            Ok(())
        }
    }

    fn warn(&mut self, warning: Diagnostic) {
        self.console.diagnostic(&warning.render(self.sources));
        self.warned += 1;
    }

    fn message(&mut self, message: &Message) {
        if let Some(line) = &message.screen {
            self.console.screen_line(line);
        }
        if let Some(line) = &message.log {
            self.console.log_line(line);
        }
    }
}

/// `run N [upto] [pre yes|no] [post yes|no]`.
pub fn run(s: &mut Session, a: Args) -> DeckResult<()> {
    let n = a.count(0, "number of steps")?;
    let mut upto = false;
    let (mut pre, mut post) = (true, true);
    let mut i = 1;
    while i < a.len() {
        match a.choice(
            i,
            "run keyword",
            &["upto", "pre", "post", "start", "stop", "every"],
        )? {
            "upto" => {
                upto = true;
                i += 1;
                continue;
            }
            "pre" => pre = a.yes_no(i + 1, "pre")?,
            "post" => post = a.yes_no(i + 1, "post")?,
            other => return Err(a.words[i].error(format!("not supported yet: run {other}"))),
        }
        i += 2;
    }
    let steps = if upto {
        let target = n as i64;
        if target < s.sim.step {
            return Err(a.words[0].error(format!(
                "run upto {target}: the simulation is already at step {}",
                s.sim.step
            )));
        }
        (target - s.sim.step) as u64
    } else {
        n
    };
    let explicit_pre = pre && (1..a.len()).any(|k| a.words[k].text == "pre");
    let adopted = match s.restored.as_mut() {
        Some(r) => Some(
            r.adopt(&mut s.sim, explicit_pre)
                .map_err(Diagnostic::while_running)?,
        ),
        None => None,
    };
    if steps > 0 {
        if let Some(r) = s.restored.take() {
            for w in r.leftovers() {
                s.warn(w);
            }
        }
    }
    if let Some(domain) = &s.sim.domain {
        s.thermo.fit_box(domain.can_change());
    }
    (s.thermo.check(&s.sim, &s.vars)).map_err(Diagnostic::while_running)?;
    let mut printer = Printer {
        console: &mut s.console,
        thermo: &s.thermo,
        dumps: &mut s.dumps,
        vars: &s.vars,
        sources: &s.sources,
        restart: &mut s.restart,
        restored: s.restored.as_ref(),
        warned: 0,
    };
    let mut resume = false;
    if let Some(adopted) = adopted {
        for m in &adopted.messages {
            printer.message(m);
        }
        for w in adopted.warnings {
            printer.warn(w);
        }
        resume = adopted.resume;
    }
    if s.mode == Mode::Check {
        let checked = s
            .sim
            .check_run(&mut printer, &s.vars)
            .map_err(Diagnostic::while_running)
            .and_then(|()| {
                (printer.dumps.check(&s.sim, printer.vars)).map_err(Diagnostic::while_running)
            });
        s.warning_count += printer.warned;
        return checked;
    }
    let options = RunOptions { steps, pre, resume };
    let result = s.sim.run(options, &mut printer, &s.vars);
    s.warning_count += printer.warned;
    let summary = result.map_err(Diagnostic::while_running)?;
    if post {
        print_summary(s, &summary);
    }
    Ok(())
}

/// LIGGGHTS's end-of-run lines (loop time, time breakdown, neighbour statistics).
fn print_summary(s: &mut Session, r: &RunSummary) {
    let t = r.timings;
    let total = t.total.as_secs_f64();
    let natoms = s.sim.particles.len();
    let pct = |d: std::time::Duration| {
        if total > 0.0 {
            100.0 * d.as_secs_f64() / total
        } else {
            0.0
        }
    };
    let other = t.total.saturating_sub(t.pair + t.neigh + t.output);
    let lines = [
        format!(
            "Loop time of {} on 1 procs for {} steps with {natoms} atoms",
            format_g(total, 6),
            r.steps
        ),
        String::new(),
        format!(
            "Pair  time (%) = {} ({})",
            format_g(t.pair.as_secs_f64(), 6),
            format_g(pct(t.pair), 6)
        ),
        format!(
            "Neigh time (%) = {} ({})",
            format_g(t.neigh.as_secs_f64(), 6),
            format_g(pct(t.neigh), 6)
        ),
        format!(
            "Outpt time (%) = {} ({})",
            format_g(t.output.as_secs_f64(), 6),
            format_g(pct(t.output), 6)
        ),
        format!(
            "Other time (%) = {} ({})",
            format_g(other.as_secs_f64(), 6),
            format_g(pct(other), 6)
        ),
        String::new(),
        format!("Total # of neighbors = {}", r.neighbors),
        format!(
            "Ave neighs/atom = {}",
            format_g(
                if natoms > 0 {
                    r.neighbors as f64 / natoms as f64
                } else {
                    0.0
                },
                6
            )
        ),
        format!("Neighbor list builds = {}", r.builds),
        format!("Dangerous builds = {}", r.dangerous),
    ];
    for line in lines {
        s.console.line(&line);
    }
}
