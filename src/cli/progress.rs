//! Progress of the long commands (`run`, `sweep`, `demo`) on stderr. On a terminal, indicatif
//! bars with an ETA: a spinner while the packing is prepared (a phase with no measure of its
//! own), then a bar over the shear strain of the run, and in a sweep a bar over its runs
//! above the current run's. When stderr is not a terminal (a log file, a pipe, a test that
//! captures it) no bar: plain lines, a strain line every `LOG_EVERY_S`. `--quiet`: nothing
//! but warnings and errors.
//!
//! The bars are fed at samples (every `run.sample_strain`), never from the step.

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Seconds between two strain lines when stderr is not a terminal (a log stays short).
pub const LOG_EVERY_S: f64 = 30.0;
/// Bar positions per unit of strain (indicatif counts in integers).
const TICKS_PER_STRAIN: f64 = 1000.0;
/// Redraws of a spinner per second while the packing is prepared.
const SPINNER_TICK: Duration = Duration::from_millis(200);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Quiet,
    /// stderr is a terminal: indicatif bars.
    Bars,
    /// stderr is a file or a pipe: plain lines.
    Lines,
}

/// Where the progress of a command goes (see the module doc).
pub struct Progress {
    mode: Mode,
    multi: MultiProgress,
}

fn style(template: &str) -> ProgressStyle {
    ProgressStyle::with_template(template)
        .expect("the bar templates are valid")
        .progress_chars("=> ")
}

impl Progress {
    /// Bars if stderr is a terminal and not `quiet`, plain lines if it is not a terminal.
    pub fn new(quiet: bool) -> Progress {
        let mode = if quiet {
            Mode::Quiet
        } else if std::io::stderr().is_terminal() {
            Mode::Bars
        } else {
            Mode::Lines
        };
        let target = match mode {
            Mode::Bars => ProgressDrawTarget::stderr(),
            _ => ProgressDrawTarget::hidden(),
        };
        Progress {
            mode,
            multi: MultiProgress::with_draw_target(target),
        }
    }

    /// A progress line (not with `--quiet`), above the bars on a terminal.
    pub fn line(&self, msg: &str) {
        if self.mode != Mode::Quiet {
            self.warn(msg);
        }
    }

    /// A line that is printed even with `--quiet` (warnings), above the bars on a terminal.
    pub fn warn(&self, msg: &str) {
        self.multi.suspend(|| eprintln!("{msg}"));
    }

    fn add(&self, bar: ProgressBar) -> ProgressBar {
        match self.mode {
            Mode::Bars => self.multi.add(bar),
            _ => {
                bar.set_draw_target(ProgressDrawTarget::hidden());
                bar
            }
        }
    }

    /// A phase without a measure (the preparation): a spinner with the elapsed time on a
    /// terminal until `finish`, nothing otherwise.
    pub fn phase(&self, what: &str) -> Phase {
        let bar = self.add(
            ProgressBar::new_spinner()
                .with_style(style("{prefix:>8.bold} {spinner} {msg} ({elapsed})"))
                .with_prefix("prepare")
                .with_message(what.to_string()),
        );
        if self.mode == Mode::Bars {
            bar.enable_steady_tick(SPINNER_TICK);
        }
        Phase {
            bar,
            multi: self.multi.clone(),
        }
    }

    /// A bar over the shear strain of a run, from `done` (a resumed run) to `total`.
    pub fn strain(&self, done: f64, total: f64) -> StrainBar {
        let ticks = |s: f64| (s.max(0.0) * TICKS_PER_STRAIN).round() as u64;
        let strain_key = |st: &ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(
                w,
                "{:.2}/{:.2}",
                st.pos() as f64 / TICKS_PER_STRAIN,
                st.len().unwrap_or(0) as f64 / TICKS_PER_STRAIN
            );
        };
        let bar = self.add(
            ProgressBar::new(ticks(total))
                .with_style(
                    style("{prefix:>8.bold} [{bar:30.cyan/blue}] strain {strain} ({percent} %), {elapsed} elapsed, ETA {eta}")
                        .with_key("strain", strain_key),
                )
                .with_prefix("shear")
                .with_position(ticks(done)),
        );
        // The ETA from the rate of this process's shear only (not the resumed start).
        bar.reset_eta();
        StrainBar {
            bar,
            multi: self.multi.clone(),
            lines: self.mode == Mode::Lines,
            total,
            start: Instant::now(),
            last_line: 0.0,
        }
    }

    /// Take a finished bar's line off the terminal.
    pub fn remove(&self, bar: &ProgressBar) {
        self.multi.remove(bar);
    }

    /// A bar over the `total` runs of a sweep.
    pub fn runs(&self, total: u64) -> ProgressBar {
        self.add(
            ProgressBar::new(total)
                .with_style(style(
                    "{prefix:>8.bold} [{bar:30.green/white}] run {pos}/{len} {msg}, {elapsed} elapsed, ETA {eta}",
                ))
                .with_prefix("sweep"),
        )
    }
}

/// The spinner of a phase (see `Progress::phase`); cleared on drop.
pub struct Phase {
    bar: ProgressBar,
    multi: MultiProgress,
}

/// Clear `bar` and take its line off the terminal (the bars below move up).
fn close(bar: &ProgressBar, multi: &MultiProgress) {
    if !bar.is_finished() {
        bar.finish_and_clear();
        multi.remove(bar);
    }
}

impl Drop for Phase {
    fn drop(&mut self) {
        close(&self.bar, &self.multi);
    }
}

/// The strain bar of a run (see `Progress::strain`); cleared on drop.
pub struct StrainBar {
    bar: ProgressBar,
    multi: MultiProgress,
    /// Plain lines instead of a bar.
    lines: bool,
    total: f64,
    start: Instant,
    last_line: f64,
}

impl StrainBar {
    /// The run has reached `strain`.
    pub fn tick(&mut self, strain: f64) {
        self.bar
            .set_position((strain.max(0.0) * TICKS_PER_STRAIN).round() as u64);
        if !self.lines {
            return;
        }
        let t = self.start.elapsed().as_secs_f64();
        if t - self.last_line < LOG_EVERY_S {
            return;
        }
        self.last_line = t;
        let frac = (strain / self.total).clamp(0.0, 1.0);
        // ETA from total elapsed over progress made (steadier than the last interval).
        let eta = if frac > 0.0 {
            t * (1.0 - frac) / frac
        } else {
            f64::NAN
        };
        eprintln!(
            "shear strain {strain:.2}/{} ({:.0} %), {t:.0} s elapsed, ETA {eta:.0} s",
            self.total,
            100.0 * frac
        );
    }
}

impl StrainBar {
    /// Clear the bar (the run's shear is over).
    pub fn finish(&self) {
        close(&self.bar, &self.multi);
    }
}

impl Drop for StrainBar {
    fn drop(&mut self) {
        close(&self.bar, &self.multi);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quiet_draws_no_bar_and_the_bar_counts_strain_in_thousandths() {
        let p = Progress::new(true);
        assert_eq!(p.mode, Mode::Quiet);
        let mut b = p.strain(0.5, 2.0);
        assert!(b.bar.is_hidden());
        assert_eq!(b.bar.length(), Some(2000));
        assert_eq!(b.bar.position(), 500);
        b.tick(1.2345);
        assert_eq!(b.bar.position(), 1235);
    }
}
