//! The real binary in a pseudo-terminal: start it, send it bytes as a terminal would,
//! read its screen through a terminal emulator, and wait, with a deadline, for what a
//! person would look for.

use std::io::{Read, Write};
use std::num::NonZeroU16;
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

use portable_pty::{CommandBuilder, PtySize, native_pty_system};

/// The app running in a pseudo-terminal, its output read on a thread.
pub struct Running {
    child: Box<dyn portable_pty::Child + Send + Sync>,
    writer: Box<dyn Write + Send>,
    output: Receiver<Vec<u8>>,
    raw: Vec<u8>,
    screen: vt100::Parser,
    dir: tempfile::TempDir,
}

impl Running {
    /// The app at 100×32.
    pub fn start(args: &[&str]) -> Running {
        Running::start_with(args, &[])
    }

    /// [`Running::start`] with these environment variables set.
    pub fn start_with(args: &[&str], vars: &[(&str, &str)]) -> Running {
        Running::start_sized((100, 32), args, vars)
    }

    /// The app in a terminal of `cols`×`rows`.
    pub fn start_sized((cols, rows): (u16, u16), args: &[&str], vars: &[(&str, &str)]) -> Running {
        let pty = native_pty_system()
            .openpty(PtySize {
                rows,
                cols,
                pixel_width: 0,
                pixel_height: 0,
            })
            .expect("a pseudo-terminal");
        // Run in an empty folder, so that nothing the app writes lands in the project.
        let dir = tempfile::tempdir().unwrap();
        let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_mario-pca"));
        cmd.args(args);
        cmd.cwd(dir.path());
        cmd.env("TERM", "xterm-256color");
        for (name, value) in vars {
            cmd.env(name, value);
        }
        let child = pty.slave.spawn_command(cmd).expect("the app starts");
        drop(pty.slave);
        let mut reader = pty.master.try_clone_reader().unwrap();
        let writer = pty.master.take_writer().unwrap();
        let (tx, output) = channel();
        std::thread::spawn(move || {
            let mut buf = [0u8; 8192];
            while let Ok(n) = reader.read(&mut buf) {
                if n == 0 || tx.send(buf[..n].to_vec()).is_err() {
                    break;
                }
            }
        });
        // Keep the master open for as long as the child runs.
        std::mem::forget(pty.master);
        Running {
            child,
            writer,
            output,
            raw: Vec::new(),
            screen: vt100::Parser::new(
                NonZeroU16::new(rows).expect("some rows"),
                NonZeroU16::new(cols).expect("some columns"),
                0,
            ),
            dir,
        }
    }

    /// The screen's text now.
    pub fn contents(&mut self) -> String {
        self.pump();
        self.screen.screen().contents()
    }

    /// The folder the app runs in.
    pub fn folder(&self) -> &std::path::Path {
        self.dir.path()
    }

    /// Take what the app has drawn so far.
    pub fn pump(&mut self) {
        while let Ok(bytes) = self.output.try_recv() {
            self.screen.process(&bytes);
            self.raw.extend_from_slice(&bytes);
        }
    }

    pub fn send(&mut self, bytes: &[u8]) {
        self.writer.write_all(bytes).unwrap();
        self.writer.flush().unwrap();
    }

    /// Wait until the screen shows `what`.
    pub fn wait_for(&mut self, what: &str) {
        self.wait_until(what, |screen| screen.contains(what));
    }

    /// Wait until the screen's text satisfies `done`, `what` naming it for the failure.
    /// The deadline is generous: on a loaded machine the app may draw slowly, and a
    /// test must wait for what it needs to see, not for a fixed time.
    pub fn wait_until(&mut self, what: &str, mut done: impl FnMut(&str) -> bool) {
        let deadline = Instant::now() + PATIENCE;
        loop {
            self.pump();
            if done(&self.screen.screen().contents()) {
                return;
            }
            assert!(
                Instant::now() < deadline,
                "{what} never showed; the screen:\n{}",
                self.screen.screen().contents()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Wait until Mario's x (as the HUD shows it) satisfies `done`; then his x.
    pub fn wait_for_x(&mut self, what: &str, mut done: impl FnMut(i32) -> bool) -> i32 {
        self.wait_until(what, |screen| hud_x(screen).is_some_and(&mut done));
        self.mario_x()
    }

    /// Wait until Mario's x has not changed for `ticks` ticks of the game's clock (the
    /// count of recorded states), not of the wall's, which a loaded machine stretches;
    /// then his x.
    pub fn wait_until_still(&mut self, ticks: u64) -> i32 {
        let mut last = None;
        self.wait_until("Mario standing still", |screen| {
            let (Some(x), Some(tick)) = (hud_x(screen), hud_tick(screen)) else {
                return false;
            };
            match last {
                Some((x0, tick0)) if x0 == x => tick >= tick0 + ticks,
                _ => {
                    last = Some((x, tick));
                    false
                }
            }
        });
        self.mario_x()
    }

    /// Mario's x as the HUD shows it.
    pub fn mario_x(&mut self) -> i32 {
        self.pump();
        let contents = self.screen.screen().contents();
        hud_x(&contents).unwrap_or_else(|| panic!("no x in the HUD: {contents}"))
    }

    /// Quit with Ctrl-C and wait for the process to end; returns all it wrote.
    pub fn quit(self) -> Vec<u8> {
        self.quit_in_folder().0
    }

    /// [`Running::quit`], keeping the folder the app ran in.
    pub fn quit_in_folder(mut self) -> (Vec<u8>, tempfile::TempDir) {
        self.send(b"\x03");
        let (raw, dir, status) = self.wait_for_exit();
        assert!(status.success(), "the app exits cleanly: {status:?}");
        (raw, dir)
    }

    /// Wait for the process to end on its own; all it wrote, its folder, its status.
    pub fn wait_for_exit(mut self) -> (Vec<u8>, tempfile::TempDir, portable_pty::ExitStatus) {
        let deadline = Instant::now() + PATIENCE;
        let status = loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                break status;
            }
            assert!(Instant::now() < deadline, "the app did not end");
            std::thread::sleep(Duration::from_millis(20));
        };
        // The reader thread ends when the terminal closes; take the rest.
        let until = Instant::now() + Duration::from_secs(2);
        while Instant::now() < until {
            match self.output.recv_timeout(Duration::from_millis(200)) {
                Ok(bytes) => self.raw.extend_from_slice(&bytes),
                Err(_) => break,
            }
        }
        (self.raw, self.dir, status)
    }
}

/// How long a test waits for something it expects before it fails: far more than it
/// takes on an idle machine.
pub const PATIENCE: Duration = Duration::from_secs(60);

/// Mario's x in the HUD, the screen's first line.
pub fn hud_x(screen: &str) -> Option<i32> {
    hud_number(screen, "x")
}

/// The game's tick as the HUD shows it: the number of states recorded so far.
pub fn hud_tick(screen: &str) -> Option<u64> {
    hud_number(screen, "REC")
}

/// The number after `label` in the HUD, the screen's first line.
pub fn hud_number<T: std::str::FromStr>(screen: &str, label: &str) -> Option<T> {
    let hud = screen.lines().next()?;
    hud.split(&format!(" {label} "))
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

pub fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).rposition(|w| w == needle)
}

/// The terminal was put back: the alternate screen left and the cursor shown, after
/// the last frame was drawn, with raw mode's keyboard flags popped if they were pushed.
pub fn assert_restored(raw: &[u8], flags_pushed: bool) {
    assert_restored_then_printed(raw, flags_pushed, "");
}

/// [`assert_restored`], and then the app printed `printed`.
pub fn assert_restored_then_printed(raw: &[u8], flags_pushed: bool, printed: &str) {
    let leave = find(raw, b"\x1b[?1049l").expect("the alternate screen is left");
    let enter = find(raw, b"\x1b[?1049h").expect("the alternate screen was entered");
    assert!(leave > enter);
    let shown = find(raw, b"\x1b[?25h").expect("the cursor is shown again");
    let hidden = find(raw, b"\x1b[?25l").unwrap_or(0);
    assert!(
        shown > hidden,
        "the cursor is shown after it was last hidden"
    );
    if flags_pushed {
        let pop = find(raw, b"\x1b[<1u").expect("the keyboard flags are popped");
        assert!(find(raw, b"\x1b[>").unwrap() < pop);
    }
    // Nothing is drawn after the leave: what follows is only the cursor being shown,
    // and what the app prints.
    let tail = String::from_utf8_lossy(&raw[leave..]);
    assert!(tail.contains(printed), "{printed:?} in {tail:?}");
    let rest = tail.replacen(printed, "", 1);
    assert!(rest.len() < 32, "output after leaving: {tail:?}");
}
