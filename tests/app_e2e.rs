//! The real binary in a pseudo-terminal: open Play, hold right, see Mario move, quit,
//! and find the terminal restored. Once as a legacy terminal (repeated presses), once
//! with the kitty keyboard protocol (a press, then a release a second later). And
//! training in the app, quit mid-session: the workers stop, the agent is saved, and the
//! terminal is restored before the app says where.

use std::io::{Read, Write};
use std::num::NonZeroU16;
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

use portable_pty::{CommandBuilder, PtySize, native_pty_system};

const ROWS: NonZeroU16 = NonZeroU16::new(32).unwrap();
const COLS: NonZeroU16 = NonZeroU16::new(100).unwrap();

/// The app running in a pseudo-terminal, its output read on a thread.
struct Running {
    child: Box<dyn portable_pty::Child + Send + Sync>,
    writer: Box<dyn Write + Send>,
    output: Receiver<Vec<u8>>,
    raw: Vec<u8>,
    screen: vt100::Parser,
    dir: tempfile::TempDir,
}

impl Running {
    fn start(args: &[&str]) -> Running {
        Running::start_with(args, &[])
    }

    /// [`Running::start`] with these environment variables set.
    fn start_with(args: &[&str], vars: &[(&str, &str)]) -> Running {
        let pty = native_pty_system()
            .openpty(PtySize {
                rows: ROWS.get(),
                cols: COLS.get(),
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
            screen: vt100::Parser::new(ROWS, COLS, 0),
            dir,
        }
    }

    /// Take what the app has drawn so far.
    fn pump(&mut self) {
        while let Ok(bytes) = self.output.try_recv() {
            self.screen.process(&bytes);
            self.raw.extend_from_slice(&bytes);
        }
    }

    fn send(&mut self, bytes: &[u8]) {
        self.writer.write_all(bytes).unwrap();
        self.writer.flush().unwrap();
    }

    /// Wait until the screen shows `what`.
    fn wait_for(&mut self, what: &str) {
        self.wait_until(what, |screen| screen.contains(what));
    }

    /// Wait until the screen's text satisfies `done`, `what` naming it for the failure.
    /// The deadline is generous: on a loaded machine the app may draw slowly, and a
    /// test must wait for what it needs to see, not for a fixed time.
    fn wait_until(&mut self, what: &str, mut done: impl FnMut(&str) -> bool) {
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
    fn wait_for_x(&mut self, what: &str, mut done: impl FnMut(i32) -> bool) -> i32 {
        self.wait_until(what, |screen| hud_x(screen).is_some_and(&mut done));
        self.mario_x()
    }

    /// Wait until Mario's x has not changed for `ticks` ticks of the game's clock (the
    /// count of recorded states), not of the wall's, which a loaded machine stretches;
    /// then his x.
    fn wait_until_still(&mut self, ticks: u64) -> i32 {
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
    fn mario_x(&mut self) -> i32 {
        self.pump();
        let contents = self.screen.screen().contents();
        hud_x(&contents).unwrap_or_else(|| panic!("no x in the HUD: {contents}"))
    }

    /// Quit with Ctrl-C and wait for the process to end; returns all it wrote.
    fn quit(self) -> Vec<u8> {
        self.quit_in_folder().0
    }

    /// [`Running::quit`], keeping the folder the app ran in.
    fn quit_in_folder(mut self) -> (Vec<u8>, tempfile::TempDir) {
        self.send(b"\x03");
        let (raw, dir, status) = self.wait_for_exit();
        assert!(status.success(), "the app exits cleanly: {status:?}");
        (raw, dir)
    }

    /// Wait for the process to end on its own; all it wrote, its folder, its status.
    fn wait_for_exit(mut self) -> (Vec<u8>, tempfile::TempDir, portable_pty::ExitStatus) {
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
const PATIENCE: Duration = Duration::from_secs(60);

/// Mario's x in the HUD, the screen's first line.
fn hud_x(screen: &str) -> Option<i32> {
    let hud = screen.lines().next()?;
    hud.split(" x ")
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// The game's tick as the HUD shows it: the number of states recorded so far.
fn hud_tick(screen: &str) -> Option<u64> {
    let hud = screen.lines().next()?;
    hud.split("REC ")
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).rposition(|w| w == needle)
}

/// The terminal was put back: the alternate screen left and the cursor shown, after
/// the last frame was drawn, with raw mode's keyboard flags popped if they were pushed.
fn assert_restored(raw: &[u8], flags_pushed: bool) {
    assert_restored_then_printed(raw, flags_pushed, "");
}

/// [`assert_restored`], and then the app printed `printed`.
fn assert_restored_then_printed(raw: &[u8], flags_pushed: bool, printed: &str) {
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

#[test]
fn legacy_terminal_repeated_presses_move_mario_and_quitting_restores_the_terminal() {
    let mut app = Running::start(&["play", "--seed", "1", "--input", "legacy"]);
    app.wait_for("REC");
    app.wait_for("legacy");
    // Let Mario land first.
    let before = app.wait_until_still(8);
    // A held key in a legacy terminal: one press, then auto-repeats at about 30 Hz,
    // for as long as it takes the app to walk him 48 pixels.
    let deadline = Instant::now() + PATIENCE;
    while app.mario_x() <= before + 48 {
        assert!(
            Instant::now() < deadline,
            "Mario never walked right while the key was held"
        );
        app.send(b"\x1b[C");
        std::thread::sleep(Duration::from_millis(33));
    }
    let raw = app.quit();
    assert_restored(&raw, false);
}

#[test]
fn kitty_protocol_press_and_release_hold_right_for_exactly_that_long() {
    let mut app = Running::start(&["play", "--seed", "1", "--input", "kitty"]);
    app.wait_for("REC");
    app.wait_for("key releases");
    let before = app.wait_until_still(8);
    // Right arrow pressed (event type 1), held with no repeats until he has walked
    // 48 pixels, released (3).
    app.send(b"\x1b[1;1:1C");
    app.wait_for_x("Mario walking right while the key is held", |x| {
        x > before + 48
    });
    app.send(b"\x1b[1;1:3C");
    // Released: he slides to a stop (speed × 0.89 a tick, about 20 ticks), and stays.
    let stopped = app.wait_until_still(12);
    app.wait_until_still(12);
    assert_eq!(
        app.mario_x(),
        stopped,
        "Mario stands still once the key is up"
    );
    let raw = app.quit();
    assert_restored(&raw, true);
}

#[test]
fn training_in_the_app_quit_mid_session_saves_the_agent_and_restores_the_terminal() {
    let mut app = Running::start(&[
        "train",
        "--k",
        "2",
        "--episodes",
        "1000000",
        "--input",
        "legacy",
    ]);
    app.wait_for("training");
    app.wait_for("k2 t0");
    app.wait_until("an episode done", |screen| {
        screen
            .split("/1000000 episodes")
            .next()
            .is_some_and(|before| {
                let done = before.rsplit(' ').next().unwrap_or_default();
                done.parse::<u64>().is_ok_and(|n| n > 0)
            })
    });
    let (raw, dir) = app.quit_in_folder();
    let agents = dir.path().join("saves/agents");
    let saved: Vec<String> = std::fs::read_dir(&agents)
        .expect("the agents folder")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(saved.len(), 1, "{saved:?}");
    assert!(
        saved[0].starts_with("k2-t0-") && saved[0].ends_with("ep-s1.agent"),
        "{saved:?}"
    );
    let episodes: usize = saved[0]["k2-t0-".len()..saved[0].len() - "ep-s1.agent".len()]
        .parse()
        .unwrap();
    assert!((1..1_000_000).contains(&episodes), "{episodes}");
    assert_restored_then_printed(&raw, false, &format!("saved saves/agents/{}\r\n", saved[0]));
}

#[test]
fn a_background_task_that_panics_ends_the_app_and_its_message_follows_the_restored_terminal() {
    let app = Running::start_with(
        &["play", "--seed", "1", "--input", "kitty"],
        &[("MARIO_PCA_TEST_PANIC", "1")],
    );
    let (raw, _dir, status) = app.wait_for_exit();
    assert!(!status.success(), "the app fails: {status:?}");
    let leave = find(&raw, b"\x1b[?1049l").expect("the alternate screen is left");
    assert!(leave > find(&raw, b"\x1b[?1049h").expect("the alternate screen was entered"));
    let pop = find(&raw, b"\x1b[<1u").expect("the keyboard flags are popped");
    assert!(find(&raw, b"\x1b[>").unwrap() < pop && pop < leave);
    let shown = find(&raw, b"\x1b[?25h").expect("the cursor is shown again");
    assert!(shown > find(&raw, b"\x1b[?25l").unwrap_or(0));
    // After the terminal is back: the panic's message (with its thread and place), and
    // the error that ended the app; nothing drawn.
    let tail = String::from_utf8_lossy(&raw[leave..]);
    let message = "a background task panicked, as MARIO_PCA_TEST_PANIC asks";
    let at = tail
        .find(message)
        .unwrap_or_else(|| panic!("{message:?} in {tail:?}"));
    assert!(
        tail[..at].contains("thread 'background' panicked at src/app/background.rs"),
        "{tail:?}"
    );
    let after = tail[at..].replace("\x1b[?25h", "");
    assert!(
        after.contains("error: a background task panicked"),
        "{tail:?}"
    );
    assert!(!after.contains('\x1b'), "drawn after the message: {tail:?}");
}

#[test]
fn without_a_terminal_the_app_says_it_needs_one_and_writes_nothing_to_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .arg("play")
        .current_dir(dir.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        out.stdout.is_empty(),
        "{:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("the app needs a terminal"), "{said}");
}
