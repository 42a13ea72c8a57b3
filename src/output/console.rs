//! The screen and log streams of a run, as LIGGGHTS's `-screen`, `-log`, `-echo`, `log` and
//! `echo` set them up. Every line is flushed when written, so a run that stops on an error
//! leaves complete, readable output behind.

use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::Path;

/// Where deck lines are echoed (`-echo`, `echo`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Echo {
    /// Echo to the screen.
    pub screen: bool,
    /// Echo to the log file.
    pub log: bool,
}

impl Echo {
    /// Parses `none|screen|log|both`.
    pub fn parse(style: &str) -> Option<Echo> {
        let (screen, log) = match style {
            "none" => (false, false),
            "screen" => (true, false),
            "log" => (false, true),
            "both" => (true, true),
            _ => return None,
        };
        Some(Echo { screen, log })
    }
}

/// The screen and log of a run.
pub struct Console {
    screen: Option<Box<dyn Write>>,
    errors: Option<Box<dyn Write>>,
    log: Option<File>,
    /// Where deck lines are echoed.
    pub echo: Echo,
}

impl Console {
    /// A console writing to the given screen stream (None: `-screen none`), diagnostics to
    /// standard error, and no log.
    pub fn new(screen: Option<Box<dyn Write>>) -> Self {
        Console {
            screen,
            errors: Some(Box::new(io::stderr())),
            log: None,
            echo: Echo {
                screen: false,
                log: true,
            },
        }
    }

    /// Opens (or with `append`, appends to) the log file; replaces any previous log.
    pub fn open_log(&mut self, path: &Path, append: bool) -> io::Result<()> {
        let file = OpenOptions::new()
            .create(true)
            .write(true)
            .append(append)
            .truncate(!append)
            .open(path)?;
        self.log = Some(file);
        Ok(())
    }

    /// Stops writing a log (`-log none`).
    pub fn close_log(&mut self) {
        self.log = None;
    }

    /// Writes a line to the screen and the log.
    pub fn line(&mut self, text: &str) {
        self.screen_line(text);
        self.log_line(text);
    }

    /// Writes a line to the screen only.
    pub fn screen_line(&mut self, text: &str) {
        if let Some(s) = self.screen.as_mut() {
            let _ = writeln!(s, "{text}");
            let _ = s.flush();
        }
    }

    /// Writes a line to the log only.
    pub fn log_line(&mut self, text: &str) {
        if let Some(l) = self.log.as_mut() {
            let _ = writeln!(l, "{text}");
        }
    }

    /// Writes text without a newline to the screen and the log.
    pub fn text(&mut self, text: &str) {
        if let Some(s) = self.screen.as_mut() {
            let _ = write!(s, "{text}");
            let _ = s.flush();
        }
        if let Some(l) = self.log.as_mut() {
            let _ = write!(l, "{text}");
        }
    }

    /// Echoes a deck line where `echo` says.
    pub fn echo_line(&mut self, text: &str) {
        if self.echo.screen {
            self.screen_line(text);
        }
        if self.echo.log {
            self.log_line(text);
        }
    }

    /// A console that writes nothing anywhere (for tests and fuzzing).
    pub fn silent() -> Self {
        Console {
            errors: None,
            ..Console::new(None)
        }
    }

    /// Writes a rendered diagnostic to standard error and the log.
    pub fn diagnostic(&mut self, rendered: &str) {
        if let Some(err) = self.errors.as_mut() {
            let _ = err.write_all(rendered.as_bytes());
            let _ = err.flush();
        }
        if let Some(l) = self.log.as_mut() {
            let _ = l.write_all(rendered.as_bytes());
        }
    }
}
