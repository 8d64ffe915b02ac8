//! A progress display on standard error that appears only when a stage takes longer than a
//! moment, and never when standard error is not a terminal.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How long a stage runs before its progress shows.
pub const SHOW_AFTER: Duration = Duration::from_millis(300);

/// Steps counted before the bar is told and the clock read (a step is one sample).
pub const TICKS_PER_UPDATE: u64 = 256;

/// Whether progress may be drawn at all: standard error is a terminal.
#[must_use]
pub fn enabled() -> bool {
    std::io::stderr().is_terminal()
}

/// The progress of one stage: a spinner while it has no count, a bar when it has one.
pub struct Stage {
    bar: ProgressBar,
    started: Instant,
    shown: bool,
    enabled: bool,
    /// Steps done since the bar was last told.
    pending: u64,
}

impl Stage {
    /// A stage with `message`, and `total` steps if they are known. Hidden until
    /// [`SHOW_AFTER`] has passed at an update of [`tick`](Self::tick) (or, with no count,
    /// until the spinner's own ticks find it still running).
    #[must_use]
    pub fn start(message: &str, total: Option<u64>, enabled: bool) -> Self {
        let bar = match total {
            Some(n) => ProgressBar::with_draw_target(Some(n), ProgressDrawTarget::hidden()),
            None => ProgressBar::hidden(),
        };
        let template = if total.is_some() {
            "{msg} [{bar:40}] {pos}/{len} ({eta})"
        } else {
            "{spinner} {msg} ({elapsed})"
        };
        if let Ok(style) = ProgressStyle::with_template(template) {
            bar.set_style(style);
        }
        bar.set_message(message.to_owned());
        Self {
            bar,
            started: Instant::now(),
            shown: false,
            enabled,
            pending: 0,
        }
    }

    /// Runs `work` with a spinner that shows if it takes longer than [`SHOW_AFTER`].
    pub fn spin<T>(message: &str, enabled: bool, work: impl FnOnce() -> T) -> T {
        if !enabled {
            return work();
        }
        let (done, wait) = std::sync::mpsc::channel::<()>();
        let message = message.to_owned();
        let spinner = std::thread::spawn(move || {
            if wait.recv_timeout(SHOW_AFTER).is_ok() {
                return;
            }
            let bar = ProgressBar::new_spinner();
            bar.set_draw_target(ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
                bar.set_style(style);
            }
            bar.set_message(message);
            bar.enable_steady_tick(Duration::from_millis(100));
            let _ = wait.recv();
            bar.finish_and_clear();
        });
        let out = work();
        let _ = done.send(());
        let _ = spinner.join();
        out
    }

    /// One step done. The bar is told every [`TICKS_PER_UPDATE`] steps, and nothing at all
    /// when progress is off.
    #[inline]
    pub fn tick(&mut self) {
        if !self.enabled {
            return;
        }
        self.pending += 1;
        if self.pending < TICKS_PER_UPDATE {
            return;
        }
        self.bar.inc(self.pending);
        self.pending = 0;
        if !self.shown && self.started.elapsed() >= SHOW_AFTER {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
    }

    /// The stage is over: clears the display.
    pub fn finish(self) {
        self.bar.finish_and_clear();
    }
}
