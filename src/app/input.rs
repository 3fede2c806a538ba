//! Which game buttons are held, from key events.
//!
//! Terminals that speak the kitty keyboard protocol (or Windows consoles) report key
//! releases, so a button is held from its press to its release ([`InputMode::Exact`]).
//! Legacy terminals only repeat the press while a key is down, so a key counts as held
//! until no press has come for a while ([`InputMode::Heuristic`]): longer before the
//! first auto-repeat, shorter once repeats flow. There a jump key gives a full jump,
//! since its release cannot be seen in time to cut the jump short. And since such a
//! terminal repeats only the last key pressed, a key held when another is pressed is
//! carried: it stays held for as long as the keys pressed after it are.
//!
//! Time is passed in, so the tracker is deterministic under test.

use std::time::{Duration, Instant};

use ratatui::crossterm::event::{KeyCode, KeyEventKind};

use crate::engine::Buttons;

/// How key events become held buttons.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum InputMode {
    /// Presses and releases are reported: buttons follow them exactly.
    Exact,
    /// Only presses (and their auto-repeats) arrive: releases are guessed.
    Heuristic,
}

impl InputMode {
    /// How the HUD names it.
    pub fn describe(self) -> &'static str {
        match self {
            InputMode::Exact => "key releases (exact)",
            InputMode::Heuristic => "legacy (releases guessed)",
        }
    }
}

/// How long a key stays held after its press when no auto-repeat has come yet: a
/// little longer than the usual delay before a terminal starts repeating.
pub const FIRST_LINGER: Duration = Duration::from_millis(550);
/// How long a key stays held after an auto-repeat: a little longer than the usual gap
/// between repeats.
pub const REPEAT_LINGER: Duration = Duration::from_millis(90);
/// Ticks a legacy jump press holds JUMP: the whole rise (8 ticks) and a little slack
/// for a press that comes just before landing.
pub const FULL_JUMP_TICKS: u32 = 10;

/// The keys that drive Mario and the button each holds.
const KEYS: [(KeyCode, Buttons); 13] = [
    (KeyCode::Left, Buttons::LEFT),
    (KeyCode::Char('a'), Buttons::LEFT),
    (KeyCode::Right, Buttons::RIGHT),
    (KeyCode::Char('d'), Buttons::RIGHT),
    (KeyCode::Down, Buttons::DOWN),
    (KeyCode::Char('s'), Buttons::DOWN),
    (KeyCode::Up, Buttons::JUMP),
    (KeyCode::Char('w'), Buttons::JUMP),
    (KeyCode::Char(' '), Buttons::JUMP),
    (KeyCode::Char('z'), Buttons::JUMP),
    (KeyCode::Char('k'), Buttons::JUMP),
    (KeyCode::Char('x'), Buttons::SPEED),
    (KeyCode::Char('j'), Buttons::SPEED),
];

/// Heuristic mode: when a key's last press or repeat came, and whether repeats started.
#[derive(Copy, Clone, Debug, Default)]
struct Seen {
    at: Option<Instant>,
    repeating: bool,
}

impl Seen {
    /// Whether the key still counts as down at `now`.
    fn lingers(&self, now: Instant) -> bool {
        let linger = if self.repeating {
            REPEAT_LINGER
        } else {
            FIRST_LINGER
        };
        self.at
            .is_some_and(|t| now.saturating_duration_since(t) < linger)
    }
}

/// One key's state.
#[derive(Copy, Clone, Debug, Default)]
struct Key {
    down: bool,
    /// Pressed since the last sample, so that a tap between two ticks still counts.
    tapped: bool,
    seen: Seen,
    /// Heuristic mode: still down when another key was pressed, so its repeats stopped.
    carried: bool,
    /// Heuristic mode, jump keys: ticks of JUMP left to hold.
    jump_left: u32,
}

/// Tracks the keys that drive Mario and samples them once per tick.
#[derive(Clone, Debug)]
pub struct HeldKeys {
    mode: InputMode,
    keys: [Key; KEYS.len()],
    /// Heuristic mode: the last press or repeat of any key.
    last_any: Seen,
}

impl HeldKeys {
    pub fn new(mode: InputMode) -> HeldKeys {
        HeldKeys {
            mode,
            keys: [Key::default(); KEYS.len()],
            last_any: Seen::default(),
        }
    }

    pub fn mode(&self) -> InputMode {
        self.mode
    }

    /// Take a key event; returns whether the key drives Mario.
    pub fn key(&mut self, code: KeyCode, kind: KeyEventKind, now: Instant) -> bool {
        let Some(i) = KEYS.iter().position(|(k, _)| *k == code) else {
            return false;
        };
        let jump = KEYS[i].1 == Buttons::JUMP;
        if self.mode == InputMode::Heuristic {
            self.carry(i, now);
        }
        let key = &mut self.keys[i];
        match (self.mode, kind) {
            (InputMode::Exact, KeyEventKind::Press) => {
                key.down = true;
                key.tapped = true;
            }
            (InputMode::Exact, KeyEventKind::Release) => key.down = false,
            // Auto-repeat changes nothing when releases are reported.
            (InputMode::Exact, KeyEventKind::Repeat) => {}
            (InputMode::Heuristic, _) => {
                let repeat = key.seen.lingers(now);
                if !repeat {
                    key.tapped = true;
                    if jump {
                        key.jump_left = FULL_JUMP_TICKS;
                    }
                }
                key.seen = Seen {
                    at: Some(now),
                    repeating: repeat,
                };
                self.last_any = key.seen;
            }
        }
        true
    }

    /// Heuristic mode, before an event of key `i`: if it is a fresh press, the keys
    /// still down are carried by it; keys no longer carried by anything are let go.
    fn carry(&mut self, i: usize, now: Instant) {
        let others_active = self.last_any.lingers(now);
        let fresh = !self.keys[i].seen.lingers(now);
        for (j, key) in self.keys.iter_mut().enumerate() {
            if j == i {
                continue;
            }
            if !others_active {
                key.carried = false;
            } else if fresh && key.seen.lingers(now) {
                key.carried = true;
            }
        }
    }

    /// Heuristic mode: whether a key counts as down at `now`.
    fn held(&self, key: &Key, now: Instant) -> bool {
        key.seen.lingers(now) || (key.carried && self.last_any.lingers(now))
    }

    /// The buttons held for the tick about to be played at `now`. Call once per tick.
    pub fn sample(&mut self, now: Instant) -> Buttons {
        let mut held = Buttons::NONE;
        for (i, &(_, button)) in KEYS.iter().enumerate() {
            let down = self.held(&self.keys[i], now);
            let key = &mut self.keys[i];
            let on = match self.mode {
                InputMode::Exact => key.down || key.tapped,
                InputMode::Heuristic if button == Buttons::JUMP => {
                    let on = key.jump_left > 0;
                    key.jump_left = key.jump_left.saturating_sub(1);
                    on
                }
                InputMode::Heuristic => down || key.tapped,
            };
            key.tapped = false;
            if on {
                held = held | button;
            }
        }
        held
    }

    /// Let go of everything (the game was paused or left).
    pub fn release_all(&mut self) {
        self.keys = [Key::default(); KEYS.len()];
        self.last_any = Seen::default();
    }
}
